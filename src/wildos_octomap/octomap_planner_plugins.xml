<library path="lib/libwildos_octomap_planner_plugin">
  <class name="wildos_octomap/OctomapFrontierPlanner" type="wildos_octomap::OctomapFrontierPlanner"
         base_class_type="wildos_planner::GlobalPlanner">
    <description>Dense baseline: an OctoMap OcTree from the LiDAR, frontier voxels on the ground
      layer, clusters chosen by travel distance on the projected 2D free space plus distance
      to the goal (goal-biased frontier exploration).</description>
  </class>
</library>
