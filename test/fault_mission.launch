<!-- One fault injected by the simulator (its ~fault) into a closed-loop WildOS mission with
     oracle vision on fence_corridor; test_fault_mission checks that the mission succeeds, the
     graph and the local goals come back within max_recovery of the fault's end, the graph
     keeps growing, and the stages said so (expect_logs) without a flood. The fault_*.test
     files give one fault each. -->
<launch>
  <arg name="fault_name"/>
  <arg name="fault" doc="the simulator's ~fault spec"/>
  <arg name="fault_start" doc="[s] mission time"/>
  <arg name="fault_end" default="$(arg fault_start)"/>
  <arg name="clock_back_by" default="0.0"/>
  <arg name="expect_logs" doc="YAML list: text each expected stage line contains"/>
  <arg name="max_recovery" default="3.0" doc="[s] simulated, fault end to the first graph and local goal"/>
  <arg name="max_stack_warnings" default="20"/>
  <include file="$(find wildos)/launch/mission.launch">
    <arg name="world" value="fence_corridor"/>
    <arg name="planner" value="scored_graph"/>
    <arg name="exit_when_done" value="false"/>
    <arg name="camera_width" value="240"/>
    <arg name="camera_height" value="135"/>
    <arg name="stuck_timeout" value="30.0"/>
    <arg name="fault" value="$(arg fault)"/>
  </include>
  <test test-name="fault_$(arg fault_name)" pkg="wildos" type="test_fault_mission" time-limit="300.0">
    <param name="fault_name" value="$(arg fault_name)"/>
    <param name="fault_start" value="$(arg fault_start)"/>
    <param name="fault_end" value="$(arg fault_end)"/>
    <param name="clock_back_by" value="$(arg clock_back_by)"/>
    <rosparam param="expect_logs" subst_value="true">$(arg expect_logs)</rosparam>
    <param name="max_recovery" value="$(arg max_recovery)"/>
    <param name="max_stack_warnings" value="$(arg max_stack_warnings)"/>
  </test>
</launch>
