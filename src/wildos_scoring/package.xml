<?xml version="1.0"?>
<package format="2">
  <name>wildos_scoring</name>
  <version>0.1.0</version>
  <description>Stage 4 of WildOS: cross-modal frontier scoring (paper Sec. IV-E, Algorithm 8) as a
    nodelet over wildos_core::FrontierScorer and FrontierScoreMemory.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <depend>dynamic_reconfigure</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
