<!-- One fault injected by the simulator (its ~fault) into a closed-loop WildOS mission with
     oracle vision on fence_corridor; test_fault_mission checks that the mission succeeds, the
     graph and the local goals come back within max_recovery of the fault's end, the first graph
     after the fault keeps the nodes of the last before it, the graph keeps growing, and the
     stages said so: each expect_logs line at least once and at most expect_max times (one clear
     line per fault kind), and no more than max_stack_warnings lines in all. The fault_*.test
     files give one fault each. -->
<launch>
  <arg name="fault_name"/>
  <arg name="fault" doc="the simulator's ~fault spec"/>
  <arg name="fault_start" doc="[s] mission time"/>
  <arg name="fault_end" default="$(arg fault_start)"/>
  <arg name="clock_back_by" default="0.0"/>
  <arg name="expect_logs" doc="YAML list: text each expected stage line contains"/>
  <arg name="graph_file" default="/tmp/wildos_fault_$(arg fault_name)_$(anon graph).graph"
       doc="autosaved during the mission: what it holds at the end must include the graph before the fault"/>
  <arg name="max_recovery" default="3.0" doc="[s] simulated, fault end to the first graph and local goal"/>
  <arg name="max_stack_warnings" default="8"/>
  <arg name="expect_max" default="[]" doc="YAML list: times each expected line may be said (default 1: one clear line per fault kind and stage)"/>
  <include file="$(find wildos)/launch/mission.launch">
    <arg name="world" value="fence_corridor"/>
    <arg name="planner" value="scored_graph"/>
    <arg name="exit_when_done" value="false"/>
    <arg name="camera_width" value="240"/>
    <arg name="camera_height" value="135"/>
    <arg name="stuck_timeout" value="30.0"/>
    <arg name="fault" value="$(arg fault)"/>
    <arg name="graph_file" value="$(arg graph_file)"/>
  </include>
  <!-- [s] wall; 30 s on a robot. An idle machine runs this mission in ~20 s of wall time:
       with 30 s the test would read the file before the first autosave. -->
  <param name="/navgraph/autosave_period" value="2.0"/>
  <test test-name="fault_$(arg fault_name)" pkg="wildos" type="test_fault_mission" time-limit="180.0">
    <param name="fault_name" value="$(arg fault_name)"/>
    <param name="fault_start" value="$(arg fault_start)"/>
    <param name="fault_end" value="$(arg fault_end)"/>
    <param name="clock_back_by" value="$(arg clock_back_by)"/>
    <rosparam param="expect_logs" subst_value="true">$(arg expect_logs)</rosparam>
    <param name="max_recovery" value="$(arg max_recovery)"/>
    <param name="graph_file" value="$(arg graph_file)"/>
    <param name="max_stack_warnings" value="$(arg max_stack_warnings)"/>
    <rosparam param="expect_max" subst_value="true">$(arg expect_max)</rosparam>
  </test>
</launch>
