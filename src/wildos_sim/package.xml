<?xml version="1.0"?>
<package format="2">
  <name>wildos_sim</name>
  <version>0.1.0</version>
  <description>Simulated outdoor worlds, sensors (three cameras, LiDAR, local traversability map), a unicycle robot and an OMPL local planner that stand in for the paper's Spot, elevation mapping and Nav2; lockstep missions and their metrics.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <depend>eigen</depend>
  <depend>opencv</depend>
  <depend>ompl</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <exec_depend>actionlib</exec_depend>  <!-- scripts/find_object_mission.py -->
  <exec_depend>rospy</exec_depend>  <!-- scripts/soak_recorder.py -->
  <test_depend>gtest</test_depend>
</package>
