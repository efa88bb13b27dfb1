<!-- A soak: a long procedural off-road mission (a strip, so that a 2 km goal fits the
     simulator's raster) with soak_recorder writing $(arg out_dir)/soak.csv: the nodelet
     manager's RSS, the graph's bytes and every stage's compute per step of distance.
     ./wildos soak runs it and draws the CSV (soak_report.py). -->
<launch>
  <arg name="out_dir"/>
  <arg name="world" default="procedural_off_road" doc="procedural_off_road | procedural_urban"/>
  <arg name="distance" default="2000.0" doc="[m] start to goal"/>
  <arg name="length" default="$(eval float(arg('distance')) + 200.0)" doc="[m] the strip's length"/>
  <arg name="width" default="200.0" doc="[m] the strip's width"/>
  <arg name="time_limit" default="$(eval 2.5 * float(arg('distance')) + 600.0)" doc="[s] simulated: ~1 m/s with margin"/>
  <arg name="seed" default="1"/>
  <arg name="vision" default="explorfm"/>
  <arg name="oracle_vision" default="none"/>
  <arg name="planner" default="scored_graph"/>
  <arg name="sample_distance" default="10.0" doc="[m] driven between two rows"/>
  <arg name="stuck_timeout" default="120.0"/>
  <include file="$(find wildos)/launch/mission.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="procedural_size" value="$(arg length)"/>
    <arg name="procedural_width" value="$(arg width)"/>
    <arg name="procedural_goal_distance" value="$(arg distance)"/>
    <arg name="procedural_time_limit" value="$(arg time_limit)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="out_dir" value="$(arg out_dir)"/>
    <arg name="vision" value="$(arg vision)"/>
    <arg name="oracle_vision" value="$(arg oracle_vision)"/>
    <arg name="stuck_timeout" value="$(arg stuck_timeout)"/>
  </include>
  <node pkg="wildos_sim" type="soak_recorder.py" name="soak_recorder" output="screen">
    <param name="out_file" value="$(arg out_dir)/soak.csv"/>
    <param name="sample_distance" value="$(arg sample_distance)"/>
  </node>
</launch>
