<?xml version="1.0"?>
<package format="2">
  <name>wildos_navgraph</name>
  <version>0.1.0</version>
  <description>Stage 1 of WildOS: the navigation graph nodelet (paper Sec. IV-B) over wildos_core::NavGraph.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
