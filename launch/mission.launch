<!-- A headless closed-loop mission: wildos_sim (world, sensors, robot, local
     planner, lockstep /clock) + the WildOS stack + a global planner.
     roslaunch wildos mission.launch world:=fence_corridor planner:=straight_to_goal out_dir:=/tmp/m
     roslaunch wildos mission.launch world:=object_search query:="golf cart" out_dir:=/tmp/m -->
<launch>
  <arg name="world" default="open_field" doc="a name in wildos_sim/worlds, a path to a .yaml world, or procedural_off_road / procedural_urban (generated from seed)"/>
  <arg name="procedural_size" default="200.0" doc="[m] side of a procedural world"/>
  <arg name="procedural_width" default="0.0" doc="[m] across a procedural world: a strip procedural_size long (0: a square)"/>
  <arg name="procedural_goal_distance" default="100.0" doc="[m] start to goal in a procedural world"/>
  <arg name="procedural_time_limit" default="900.0" doc="[s] of simulated time in a procedural world"/>
  <arg name="planner" default="scored_graph" doc="scored_graph (WildOS) | vanilla_graphnav | lrn | straight_to_goal | octomap_frontier (dense baseline)"/>
  <arg name="planner_params" default="{}" doc="YAML overriding the planner config, e.g. '{commitment: true}'"/>
  <arg name="seed" default="0"     doc="the simulator's seeds (local planner, oracle noise, procedural worlds, g0 for a query)"/>
  <arg name="query" default=""     doc="the object to find, named as in the world (empty: the world's goal object); g0 moves with it"/>
  <arg name="publish_query" default="true" doc="false: someone else publishes the query on 'query' (a test, an operator)"/>
  <arg name="via_action" default="false" doc="true: a client sends the mission's goal object and g0 as a FindObject goal (the simulator publishes no query)"/>
  <arg name="out_dir" default="" doc="where results.json and mission.png go (empty: nowhere)"/>
  <arg name="lockstep" default="true" doc="false: real time"/>
  <arg name="realtime_factor" default="1.0"/>
  <arg name="cameras" default="true"/>
  <arg name="vision" default="oracle" doc="oracle: vision maps from the simulator's truth | explorfm: the model on the rendered cameras"/>
  <arg name="oracle_vision" default="none" doc="the oracle's degradation: none | mild | strong (pixel noise, new every frame) | correlated (a model's kind of errors, fixed in the world for seconds)"/>
  <arg name="explorfm_model" default="$(find wildos_explorfm)/models/explorfm_lite.pt"/>
  <arg name="explorfm_input_width" default="256" doc="[px] model input (the default model's training size); 0: the camera's"/>
  <arg name="explorfm_input_height" default="144"/>
  <arg name="camera_width" default="480"  doc="the paper's cameras are 960 x 540"/>
  <arg name="camera_height" default="270"/>
  <arg name="lidar" default="true"/>
  <arg name="stuck_timeout" default="120.0" doc="[s] abort when the robot has not moved 1 m for this long"/>
  <arg name="collision_guard" default="true" doc="brake commands after which the robot could not stop short of a mapped obstacle"/>
  <arg name="rviz" default="false"/>
  <arg name="exit_when_done" default="true" doc="false: the simulator stays up after the mission (tests)"/>
  <arg name="respawn" default="false" doc="true: the manager respawns when it dies and the stages are loaded into it again (bonded loaders; false: --no-bond, a dead manager ends the mission)"/>
  <arg name="manager_prefix" default="" doc="launch-prefix of the nodelet manager"/>
  <arg name="vision_manager" default="wildos_manager" doc="the manager ExploRFM loads into (another name: a second manager process, as on a GPU companion computer)"/>
  <arg name="graph_file" default="" doc="the navigation graph's file: autosaved every 30 s and at shutdown (empty: none), read at start with load_graph"/>
  <arg name="load_graph" default="false"/>
  <arg name="fault" default="none" doc="faults the simulator injects, in mission seconds, ';'-separated: camera_silent:camera_front:at=40:for=30 | tf_missing:at=40:for=5 | clock_back:at=40:by=20 | malformed:at=40:for=5"/>

  <!-- ExploRFM runs only when a stage reads the vision maps: the scoring and triangulation
       (scored_graph), LRN, or the planner's visual layer (planner_params); the other baselines
       would only pay for its inference. -->
  <arg name="explorfm_runs" value="$(eval vision == 'explorfm' and (planner in ('scored_graph', 'lrn') or 'visual_layer' in planner_params))"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find wildos)/launch/wildos.launch">
    <arg name="loader_args" value="$(eval '' if arg('respawn') else '--no-bond')"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="manager_prefix" value="$(arg manager_prefix)"/>
    <arg name="vision_manager" value="$(arg vision_manager)"/>
    <arg name="graph_file" value="$(arg graph_file)"/>
    <arg name="load_graph" value="$(arg load_graph)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="planner_params" value="$(arg planner_params)"/>
    <arg name="decision_log" value="$(eval arg('out_dir') + '/decisions.jsonl' if arg('out_dir') else '')"/>
    <arg name="visual_snapshot" value="$(eval arg('out_dir') + '/visual_layer.pgm' if arg('out_dir') else '')"/>
    <arg name="explorfm" value="$(arg explorfm_runs)"/>
    <arg name="explorfm_model" value="$(arg explorfm_model)"/>
    <!-- One inference per rendered camera set (the simulator renders at the paper's 1.4 Hz),
         so that lockstep missions do not depend on the machine's speed. -->
    <arg name="explorfm_rate" value="0"/>
    <arg name="explorfm_slop" value="0"/>  <!-- the simulator stamps the three cameras alike -->
    <!-- ExploRFM-Lite was trained on 256 x 144 renders; the maps come back at camera size. -->
    <arg name="explorfm_input_width" value="$(arg explorfm_input_width)"/>
    <arg name="explorfm_input_height" value="$(arg explorfm_input_height)"/>
    <arg name="planner" value="$(eval 'none' if arg('planner') == 'straight_to_goal' else arg('planner'))"/>
  </include>

  <node pkg="wildos_sim" type="sim_node" name="wildos_sim" output="screen" required="$(arg exit_when_done)">
    <param name="linger" value="$(eval not arg('exit_when_done'))"/>
    <!-- A path (a / or a .yaml/.yml ending) is a world file; else a name in wildos_sim/worlds. -->
    <param name="world" value="$(eval arg('world') if '/' in arg('world') or arg('world').endswith(('.yaml', '.yml')) or arg('world').startswith('procedural_') else find('wildos_sim') + '/worlds/' + arg('world') + '.yaml')"/>
    <param name="procedural_size" value="$(arg procedural_size)"/>
    <param name="procedural_width" value="$(arg procedural_width)"/>
    <param name="procedural_goal_distance" value="$(arg procedural_goal_distance)"/>
    <param name="procedural_time_limit" value="$(arg procedural_time_limit)"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="goal_object" type="str" value="$(arg query)"/>
    <param name="publish_query" value="$(eval publish_query and not via_action)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="realtime_factor" value="$(arg realtime_factor)"/>
    <param name="cameras" value="$(arg cameras)"/>
    <param name="oracle_vision" value="$(eval 'off' if vision == 'explorfm' else arg('oracle_vision'))"/>
    <!-- For results.json: which vision ran (none: the planner reads no vision, so ExploRFM did not start). -->
    <param name="vision" value="$(eval ('explorfm' if str(explorfm_runs) == 'True' else 'none') if vision == 'explorfm' else 'oracle')"/>
    <param name="explorfm_model" value="$(eval arg('explorfm_model') if str(explorfm_runs) == 'True' else '')"/>
    <param name="camera_width" value="$(arg camera_width)"/>
    <param name="camera_height" value="$(arg camera_height)"/>
    <param name="lidar" value="$(arg lidar)"/>
    <param name="stuck_timeout" value="$(arg stuck_timeout)"/>
    <param name="collision_guard" value="$(arg collision_guard)"/>
    <param name="fault" type="str" value="$(arg fault)"/>
  </node>

  <node if="$(arg via_action)" pkg="wildos_sim" type="find_object_mission.py" name="find_object_mission" output="screen">
    <param name="out_dir" value="$(arg out_dir)"/>
    <!-- From the object's centre: nearer than the robot's body allows, so the simulator's success
         (d_reach from the surface) ends the mission before the action would hold the robot. -->
    <param name="reach_distance" value="1.0"/>
  </node>

  <node if="$(eval planner == 'straight_to_goal')" pkg="wildos_sim" type="straight_to_goal_node"
        name="straight_to_goal" output="screen"/>

</launch>
