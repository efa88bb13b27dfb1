<library path="lib/libwildos_navgraph_nodelet">
  <class name="wildos_navgraph/NavGraphNodelet" type="wildos_navgraph::NavGraphNodelet"
         base_class_type="nodelet::Nodelet">
    <description>WildOS stage 1: builds the sparse navigation graph (Algorithms 1-5) from a
      local traversability OccupancyGrid and publishes it with rviz markers.</description>
  </class>
</library>
