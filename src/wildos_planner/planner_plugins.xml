<library path="lib/libwildos_planner_plugins">
  <class name="wildos_planner/ScoredGraphPlanner" type="wildos_planner::ScoredGraphPlannerPlugin"
         base_class_type="wildos_planner::GlobalPlanner">
    <description>WildOS scored-graph Dijkstra (Algorithm 9): frontier cost z(s) * d~ with
      z(s) = 1 - alpha log(s + eps). With constant_z: 2.0 it is Vanilla GraphNav.</description>
  </class>
  <class name="wildos_planner/LrnPlanner" type="wildos_planner::LrnPlannerPlugin"
         base_class_type="wildos_planner::GlobalPlanner">
    <description>The LRN baseline: memoryless heading choice from the visual frontier maps
      (72 yaw bins, EMA, goal and previous-heading Gaussians), a goal d_local ahead.</description>
  </class>
</library>
