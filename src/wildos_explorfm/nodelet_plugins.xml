<library path="lib/libwildos_explorfm_nodelet">
  <class name="wildos_explorfm/ExploRFMNodelet" type="wildos_explorfm::ExploRFMNodelet"
         base_class_type="nodelet::Nodelet">
    <description>WildOS stage 2: ExploRFM on the three synchronised cameras (libtorch, TorchScript
      model); publishes wildos_msgs/VisionMaps (T_vis, F_vis, S_vis) and overlays.</description>
  </class>
</library>
