<!-- The navigation-graph stage on a synthetic robot driving through a scene
     (no robot needed): roslaunch wildos navgraph_synthetic.launch rviz:=true -->
<launch>
  <arg name="scene" default="corridor" doc="corridor | forest"/>
  <arg name="route_length" default="40.0"/>
  <arg name="lockstep" default="true"/>
  <arg name="rviz" default="false"/>
  <arg name="loader_args" default=""/>

  <include file="$(find wildos)/launch/wildos.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="loader_args" value="$(arg loader_args)"/>
    <arg name="explorfm" value="false"/>  <!-- no cameras -->
  </include>

  <node pkg="wildos" type="synthetic_drive" name="synthetic_drive" output="screen">
    <param name="scene" value="$(arg scene)"/>
    <param name="route_length" value="$(arg route_length)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
</launch>
