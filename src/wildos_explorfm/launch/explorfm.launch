<!-- ExploRFM (stage 2): the three cameras in, wildos_msgs/VisionMaps out. Load into the
     stack's manager (start_manager:=false manager:=wildos_manager) for zero copy. -->
<launch>
  <arg name="manager" default="explorfm_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="loader_args" default=""       doc="e.g. --no-bond"/>
  <arg name="model" default="$(find wildos_explorfm)/models/explorfm_lite.pt"/>
  <arg name="text_encoder" default="table" doc="table | minilm"/>
  <arg name="text_encoder_path" default="$(find wildos_explorfm)/models/explorfm_lite_table.json"/>
  <arg name="query" default=""/>
  <arg name="fixed_frame" default="map"/>
  <arg name="vision_maps_topic" default="vision_maps"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="explorfm" output="screen"
        args="load wildos_explorfm/ExploRFMNodelet $(arg manager) $(arg loader_args)">
    <rosparam command="load" file="$(find wildos_explorfm)/config/explorfm.yaml"/>
    <param name="model_path" value="$(arg model)"/>
    <param name="text_encoder" value="$(arg text_encoder)"/>
    <param name="text_encoder_path" value="$(arg text_encoder_path)"/>
    <param name="query" value="$(arg query)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <remap from="vision_maps" to="$(arg vision_maps_topic)"/>
  </node>
</launch>
