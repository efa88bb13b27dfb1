<library path="lib/libwildos_planner_nodelet">
  <class name="wildos_planner/PlannerNodelet" type="wildos_planner::PlannerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>WildOS stage 5: plans over the (scored) navigation graph with a
      GlobalPlanner plugin and publishes the global path and the local goal.</description>
  </class>
</library>
