<?xml version="1.0"?>
<package format="2">
  <name>wildos_octomap</name>
  <version>0.1.0</version>
  <description>The OctoMap option: an OcTree from the LiDAR, frontier voxels on the ground layer, frontier clusters, goal-biased frontier exploration on the projected 2D free space, as a GlobalPlanner plugin (the dense baseline the paper compares the sparse graph against).</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>pcl_conversions</depend>
  <depend>wildos_core</depend>
  <depend>wildos_planner</depend>
  <depend>octomap</depend>
  <depend>libpcl-all-dev</depend>
  <exec_depend>wildos_msgs</exec_depend>  <!-- scripts/mission_recorder.py -->
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>wildos</exec_depend>
  <test_depend>rostest</test_depend>
  <build_depend>wildos_sim</build_depend>
  <exec_depend>wildos_sim</exec_depend>
  <test_depend>gtest</test_depend>
  <export>
    <wildos_planner plugin="${prefix}/octomap_planner_plugins.xml"/>
  </export>
</package>
