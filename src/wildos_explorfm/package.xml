<?xml version="1.0"?>
<package format="2">
  <name>wildos_explorfm</name>
  <version>0.1.0</version>
  <description>Stage 2 of WildOS: ExploRFM (paper Sec. IV-C), a TorchScript vision-language model
    run with libtorch on the three cameras, publishing the vision maps (T_vis, F_vis, S_vis).</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>message_filters</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>  <!-- LogThrottle, ReconfigureChanges -->
  <depend>dynamic_reconfigure</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>wildos_sim</build_depend>  <!-- render_dataset only: the nodelet does not need the simulator -->
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>wildos_triangulation</test_depend>  <!-- test/visual_memory_retrospective.test -->
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
