<?xml version="1.0"?>
<package format="2">
  <name>wildos</name>
  <version>0.1.0</version>
  <description>WildOS for ROS 1: open-vocabulary object search in large outdoor spaces. Launch files, rviz config and integration tests of the whole stack.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_msgs</depend>
  <exec_depend>wildos_navgraph</exec_depend>
  <exec_depend>wildos_sim</exec_depend>
  <exec_depend>wildos_planner</exec_depend>
  <exec_depend>wildos_scoring</exec_depend>
  <exec_depend>wildos_triangulation</exec_depend>
  <exec_depend>wildos_explorfm</exec_depend>
  <exec_depend>wildos_octomap</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>dynamic_reconfigure</test_depend>  <!-- test/test_reconfigure_planner.py: its Client -->
  <test_depend>actionlib</test_depend>
  <export>
    <!-- The zero-copy probe of test/stack_object_search.test (its library is built with the tests). -->
    <nodelet plugin="${prefix}/test/zero_copy_probe_plugins.xml"/>
  </export>
</package>
