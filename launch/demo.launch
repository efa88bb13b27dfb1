<!-- The WildOS demo: an object search you can watch. The simulator (object_search, the
     paper's Q1: a robot in an alley between buildings, four objects around a road; by
     default it looks for the garbage container behind the first building, the object the
     default model finds best; query:="red sign with a logo" is the world's own goal,
     ~150 m up the road), the whole stack in one
     nodelet manager (navigation graph, ExploRFM, frontier scoring, goal triangulation,
     scored-graph planner) and, with rviz:=true, rviz. Real time by default.
       roslaunch wildos demo.launch rviz:=true
       roslaunch wildos demo.launch query:="golf cart" vision:=oracle rviz:=true
     ExploRFM needs its trained model (./wildos train-model); vision:=oracle uses the
     simulator's exact vision maps instead. It is mission.launch with other defaults. -->
<launch>
  <arg name="world" default="object_search" doc="a name in wildos_sim/worlds or a path to a .yaml world"/>
  <arg name="query" default="garbage container" doc="the object to find, named as in the world (empty: the world's goal object, the sign)"/>
  <arg name="seed" default="1"             doc="the simulator's seed (g0's direction for a query, the local planner)"/>
  <arg name="vision" default="explorfm"    doc="explorfm: the model on the rendered cameras | oracle: the simulator's truth"/>
  <arg name="lockstep" default="false"     doc="false: real time, to watch; true: time waits for the stack (reproducible)"/>
  <arg name="rviz" default="false"/>
  <arg name="planner" default="scored_graph" doc="scored_graph (WildOS) | vanilla_graphnav | lrn | octomap_frontier"/>
  <arg name="out_dir" default=""           doc="where results.json and mission.png go (empty: nowhere)"/>
  <arg name="exit_when_done" default="$(eval not arg('rviz'))"
       doc="true: everything stops when the mission ends; by default it stays up while rviz shows it"/>

  <include file="$(find wildos)/launch/mission.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="query" value="$(arg query)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="vision" value="$(arg vision)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="out_dir" value="$(arg out_dir)"/>
    <arg name="exit_when_done" value="$(arg exit_when_done)"/>
  </include>
</launch>
