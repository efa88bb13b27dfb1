<library path="lib/libwildos_triangulation_nodelet">
  <class name="wildos_triangulation/TriangulationNodelet" type="wildos_triangulation::TriangulationNodelet"
         base_class_type="nodelet::Nodelet">
    <description>WildOS goal triangulation: the queried object's position from its masks in the vision
      maps (Algorithms 6-7) or from LiDAR inside its range; publishes goal_estimate for the planner.</description>
  </class>
</library>
