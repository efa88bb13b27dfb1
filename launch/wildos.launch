<!-- WildOS on a robot: one nodelet manager with the navigation-graph stage, ExploRFM
     (the vision model on the three cameras), frontier scoring, goal triangulation and
     the global planner (its local goal goes to the robot's local planner).
     The query is a std_msgs/String on 'query', e.g.
       rostopic pub -l /query std_msgs/String "data: 'orange flag'"
     or a goal of the FindObject action on 'find_object' (feedback, outcome, cancel)
     Point local_map_topic at the robot's traversability OccupancyGrid
     (0 safe ... 100 lethal, -1 unknown), e.g. from elevation mapping. -->
<launch>
  <arg name="manager" default="wildos_manager"/>
  <arg name="start_manager" default="true"  doc="false: load into an existing manager named $(arg manager)"/>
  <arg name="loader_args" default=""       doc="extra nodelet loader arguments, e.g. --no-bond"/>
  <arg name="respawn" default="false"      doc="true: a manager that dies is started again and every stage is loaded into it again (bonded loaders that respawn: keep --no-bond out of loader_args); with graph_file and load_graph the graph goes on from its last autosave"/>
  <arg name="manager_prefix" default=""    doc="launch-prefix of the manager (a debugger, a test's wrapper)"/>
  <!-- Two machines: the vision stage in a second manager, e.g. on a GPU companion computer. -->
  <arg name="vision_manager" default="$(arg manager)" doc="the manager ExploRFM loads into; another name starts a second manager (on vision_machine_address if set)"/>
  <arg name="scoring_with_vision" default="false" doc="true: scoring loads into vision_manager too (vision_maps then stays on that machine; nav_graph and scored_nav_graph cross instead)"/>
  <arg name="vision_machine_address" default="" doc="host of the second manager (empty: this one); needs vision_env_loader"/>
  <arg name="vision_env_loader" default="" doc="on that host, a script that sources the workspace and runs its arguments (roslaunch machine env-loader)"/>
  <arg name="vision_machine_user" default="$(optenv USER root)"/>
  <arg name="scoring_manager" value="$(eval vision_manager if scoring_with_vision else manager)"/>
  <arg name="local_map_topic" default="local_map"/>
  <arg name="nav_graph_topic" default="nav_graph"/>
  <arg name="fixed_frame" default="map"     doc="REP 105: map, or odom on a robot without global localisation"/>
  <arg name="robot_frame" default="base_link"/>
  <arg name="graph_file" default=""         doc="the graph's file: what load_graph reads, where autosave and ~save_graph write"/>
  <arg name="load_graph" default="false"/>
  <arg name="graph_dir" default=""          doc="the only folder ~save_graph may write into (empty: graph_file's folder)"/>
  <arg name="navgraph_config" default="$(find wildos_navgraph)/config/navgraph.yaml"/>
  <arg name="planner" default="scored_graph" doc="planner config in wildos_planner/config: scored_graph | vanilla_graphnav | lrn | none; or octomap_frontier (wildos_octomap)"/>
  <arg name="planner_config" default="$(eval find('wildos_octomap') + '/config/octomap_frontier.yaml' if arg('planner') == 'octomap_frontier' else find('wildos_planner') + '/config/' + arg('planner') + '.yaml')"/>
  <arg name="vision_maps_topic" default="vision_maps" doc="wildos_msgs/VisionMaps from ExploRFM or the simulator's oracle"/>
  <arg name="explorfm" default="true"      doc="false: another source publishes the vision maps (the simulator's oracle)"/>
  <arg name="explorfm_model" default="$(find wildos_explorfm)/models/explorfm_lite.pt" doc="TorchScript file of the ExploRFM contract"/>
  <arg name="text_encoder" default="table" doc="table | minilm"/>
  <arg name="text_encoder_path" default="$(find wildos_explorfm)/models/explorfm_lite_table.json"/>
  <arg name="query" default=""             doc="initial text query; later ones on the 'query' topic"/>
  <arg name="cameras" default="[camera_left, camera_front, camera_right]" doc="namespaces of image_raw + camera_info"/>
  <arg name="explorfm_rate" default="1.4"  doc="[Hz] inference rate (paper 1.4 Hz); 0: every synchronised camera set"/>
  <arg name="explorfm_slop" default="0.1"  doc="[s] max spread of the three cameras' stamps in a set; 0: identical stamps (ExactTime)"/>
  <arg name="explorfm_input_width" default="0"  doc="[px] model input; 0: the camera's"/>
  <arg name="explorfm_input_height" default="0"/>
  <arg name="scoring_config" default="$(find wildos_scoring)/config/scoring.yaml"/>
  <arg name="triangulation" default="$(eval arg('planner') == 'scored_graph')"
       doc="goal triangulation (goal_estimate for the planner); by default with WildOS's planner only, so the baselines plan on g0"/>
  <arg name="triangulation_config" default="$(find wildos_triangulation)/config/triangulation.yaml"/>
  <arg name="lidar_points_topic" default="lidar/points" doc="sensor_msgs/PointCloud2 with TF to fixed_frame at its stamp"/>
  <arg name="goal_estimate_topic" default="goal_estimate" doc="the triangulated goal (PoseStamped) the planner uses instead of g0"/>
  <arg name="planner_params" default="{}"  doc="YAML overriding the planner config, e.g. '{commitment: true}'"/>
  <arg name="decision_log" default=""       doc="file the planner appends one JSON line per planning decision to (empty: none)"/>
  <arg name="visual_snapshot" default=""    doc="PGM file the planner writes its visual cost layer to every 5 s (empty: none)"/>
  <arg name="find_object" default="true"    doc="the FindObject action server on 'find_object' (with a planner); the 'query' topic works either way"/>
  <arg name="find_object_config" default="{}" doc="YAML of its parameters, e.g. '{reach_distance: 2.0, stuck_timeout: 90}'"/>
  <arg name="rviz" default="false"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
        output="screen" required="$(eval not arg('respawn'))" respawn="$(arg respawn)"
        launch-prefix="$(arg manager_prefix)">
    <param name="num_worker_threads" value="4"/>
  </node>

  <!-- The second manager: only when vision_manager names one. -->
  <machine if="$(eval vision_machine_address != '')" name="wildos_vision_machine" address="$(arg vision_machine_address)"
           env-loader="$(arg vision_env_loader)" user="$(arg vision_machine_user)" default="never"/>
  <group if="$(eval start_manager and vision_manager != manager)">
    <node if="$(eval vision_machine_address == '')" pkg="nodelet" type="nodelet" name="$(arg vision_manager)"
          args="manager" output="screen" required="$(eval not arg('respawn'))" respawn="$(arg respawn)">
      <param name="num_worker_threads" value="2"/>
    </node>
    <node unless="$(eval vision_machine_address == '')" machine="wildos_vision_machine" pkg="nodelet" type="nodelet"
          name="$(arg vision_manager)" args="manager" output="screen" required="$(eval not arg('respawn'))"
          respawn="$(arg respawn)">
      <param name="num_worker_threads" value="2"/>
    </node>
  </group>

  <node pkg="nodelet" type="nodelet" name="navgraph" output="screen" respawn="$(arg respawn)"
        args="load wildos_navgraph/NavGraphNodelet $(arg manager) $(arg loader_args)">
    <rosparam command="load" file="$(arg navgraph_config)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="robot_frame" value="$(arg robot_frame)"/>
    <param name="graph_file" value="$(arg graph_file)"/>
    <param name="load_graph" value="$(arg load_graph)"/>
    <param name="graph_dir" value="$(arg graph_dir)"/>
    <remap from="local_map" to="$(arg local_map_topic)"/>
    <remap from="nav_graph" to="$(arg nav_graph_topic)"/>
  </node>

  <!-- Stage 2: ExploRFM, T_vis / F_vis / S_vis for each camera. -->
  <node if="$(arg explorfm)" pkg="nodelet" type="nodelet" name="explorfm" output="screen"
        respawn="$(arg respawn)"
        args="load wildos_explorfm/ExploRFMNodelet $(arg vision_manager) $(arg loader_args)">
    <rosparam command="load" file="$(find wildos_explorfm)/config/explorfm.yaml"/>
    <rosparam subst_value="true">cameras: $(arg cameras)</rosparam>
    <param name="model_path" value="$(arg explorfm_model)"/>
    <param name="text_encoder" value="$(arg text_encoder)"/>
    <param name="text_encoder_path" value="$(arg text_encoder_path)"/>
    <param name="query" value="$(arg query)"/>
    <param name="rate" value="$(arg explorfm_rate)"/>
    <param name="slop" value="$(arg explorfm_slop)"/>
    <param name="input_width" value="$(arg explorfm_input_width)"/>
    <param name="input_height" value="$(arg explorfm_input_height)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <remap from="vision_maps" to="$(arg vision_maps_topic)"/>
  </node>

  <!-- Stage 4: frontier scoring, for the planners that plan on the scored graph. -->
  <node if="$(eval planner == 'scored_graph')" pkg="nodelet" type="nodelet" name="scoring" output="screen"
        respawn="$(arg respawn)"
        args="load wildos_scoring/ScoringNodelet $(arg scoring_manager) $(arg loader_args)">
    <rosparam command="load" file="$(arg scoring_config)"/>
    <remap from="nav_graph" to="$(arg nav_graph_topic)"/>
    <remap from="vision_maps" to="$(arg vision_maps_topic)"/>
  </node>

  <!-- Goal triangulation (Algorithms 6-7): the object's position from its masks, or LiDAR in range. -->
  <node if="$(arg triangulation)" pkg="nodelet" type="nodelet" name="triangulation" output="screen"
        respawn="$(arg respawn)"
        args="load wildos_triangulation/TriangulationNodelet $(arg manager) $(arg loader_args)">
    <rosparam command="load" file="$(arg triangulation_config)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <remap from="vision_maps" to="$(arg vision_maps_topic)"/>
    <remap from="lidar/points" to="$(arg lidar_points_topic)"/>
    <remap from="goal_estimate" to="$(arg goal_estimate_topic)"/>
    <remap from="goal_estimate/source" to="$(arg goal_estimate_topic)/source"/>
    <remap from="goal_estimate/evidence" to="$(arg goal_estimate_topic)/evidence"/>
  </node>

  <node unless="$(eval planner == 'none')" pkg="nodelet" type="nodelet" name="planner" output="screen"
        respawn="$(arg respawn)"
        args="load wildos_planner/PlannerNodelet $(arg manager) $(arg loader_args)">
    <rosparam command="load" file="$(arg planner_config)"/>
    <rosparam subst_value="true">$(arg planner_params)</rosparam>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="decision_log" value="$(arg decision_log)"/>
    <param name="visual_snapshot" value="$(arg visual_snapshot)"/>
    <remap from="nav_graph" to="$(arg nav_graph_topic)"/>
    <remap from="vision_maps" to="$(arg vision_maps_topic)"/>
    <remap from="goal_estimate" to="$(arg goal_estimate_topic)"/>
    <remap from="goal_estimate/source" to="$(arg goal_estimate_topic)/source"/>
    <remap from="goal_estimate/evidence" to="$(arg goal_estimate_topic)/evidence"/>
  </node>

  <!-- The FindObject action: publishes query and prior_goal, follows planner_status, holds the
       planner on cancel (planner/hold). -->
  <node if="$(eval find_object and planner != 'none')" pkg="nodelet" type="nodelet" name="find_object_server"
        output="screen" respawn="$(arg respawn)"
        args="load wildos_planner/FindObjectServer $(arg manager) $(arg loader_args)">
    <rosparam subst_value="true">$(arg find_object_config)</rosparam>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <param name="robot_frame" value="$(arg robot_frame)"/>
    <remap from="goal_estimate" to="$(arg goal_estimate_topic)"/>
    <remap from="goal_estimate/source" to="$(arg goal_estimate_topic)/source"/>
    <remap from="goal_estimate/spread" to="$(arg goal_estimate_topic)/spread"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find wildos)/rviz/wildos.rviz"/>
</launch>
