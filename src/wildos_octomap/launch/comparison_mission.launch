<!-- One mission of the dense-versus-sparse comparison: wildos mission.launch plus
     a recorder of map memory and compute per metre driven ($(arg out_dir)/memory.csv). -->
<launch>
  <arg name="world" default="fence_corridor"/>
  <arg name="planner" default="octomap_frontier" doc="octomap_frontier | vanilla_graphnav | scored_graph"/>
  <arg name="seed" default="1"/>
  <arg name="out_dir"/>
  <arg name="procedural_size" default="500.0"/>
  <arg name="procedural_goal_distance" default="300.0"/>
  <arg name="procedural_time_limit" default="1500.0" doc="[s] enough for a 1 km drive at 1 m/s"/>
  <arg name="stuck_timeout" default="120.0"/>
  <include file="$(find wildos)/launch/mission.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="out_dir" value="$(arg out_dir)"/>
    <arg name="procedural_size" value="$(arg procedural_size)"/>
    <arg name="procedural_goal_distance" value="$(arg procedural_goal_distance)"/>
    <arg name="procedural_time_limit" value="$(arg procedural_time_limit)"/>
    <arg name="stuck_timeout" value="$(arg stuck_timeout)"/>
    <!-- Only scored_graph reads the (oracle) vision maps; the others need no images. -->
    <arg name="cameras" value="$(eval planner == 'scored_graph')"/>
  </include>
  <node pkg="wildos_octomap" type="mission_recorder.py" name="mission_recorder" output="screen">
    <param name="out_file" value="$(arg out_dir)/memory.csv"/>
  </node>
</launch>
