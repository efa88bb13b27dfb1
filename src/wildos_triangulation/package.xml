<?xml version="1.0"?>
<package format="2">
  <name>wildos_triangulation</name>
  <version>0.1.0</version>
  <description>Goal triangulation of WildOS (paper Sec. IV-D, Algorithms 6-7): the queried object's
    position from its masks in many camera views, or from LiDAR inside its range, as a nodelet over
    wildos_core::GoalTriangulator; publishes the goal estimate the planner drives to.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <depend>dynamic_reconfigure</depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>wildos_planner</test_depend>
  <test_depend>gtest</test_depend>
  <!-- The mission rostest also runs wildos/launch/mission.launch (not declared: wildos runs this package). -->
  <test_depend>wildos_sim</test_depend>
  <test_depend>wildos_planner</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
