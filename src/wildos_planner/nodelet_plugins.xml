<class_libraries>
  <library path="lib/libwildos_planner_nodelet">
    <class name="wildos_planner/PlannerNodelet" type="wildos_planner::PlannerNodelet"
           base_class_type="nodelet::Nodelet">
      <description>WildOS stage 5: plans over the (scored) navigation graph with a
        GlobalPlanner plugin and publishes the global path and the local goal.</description>
    </class>
  </library>
  <library path="lib/libwildos_find_object_server">
    <class name="wildos_planner/FindObjectServer" type="wildos_planner::FindObjectServer"
           base_class_type="nodelet::Nodelet">
      <description>The FindObject action (wildos_msgs/FindObject.action) on find_object: a
        query and g0 in, feedback while the stack searches, the outcome out; cancel holds the planner.</description>
    </class>
  </library>
</class_libraries>
