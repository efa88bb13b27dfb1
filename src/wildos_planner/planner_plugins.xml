<library path="lib/libwildos_planner_plugins">
  <class name="wildos_planner/ScoredGraphPlanner" type="wildos_planner::ScoredGraphPlannerPlugin"
         base_class_type="wildos_planner::GlobalPlanner">
    <description>WildOS scored-graph Dijkstra (Algorithm 9): frontier cost z(s) * d~ with
      z(s) = 1 - alpha log(s + eps). With constant_z: 2.0 it is Vanilla GraphNav.</description>
  </class>
</library>
