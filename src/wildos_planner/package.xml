<?xml version="1.0"?>
<package format="2">
  <name>wildos_planner</name>
  <version>0.1.0</version>
  <description>Stage 5 of WildOS: global planner plugins behind one OMPL-shaped interface (the scored-graph Dijkstra of Algorithm 9, Vanilla GraphNav), the PlannerNodelet that runs them, and the FindObject action server.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>wildos_msgs</depend>
  <depend>wildos_core</depend>
  <depend>wildos_navgraph</depend>
  <depend>wildos_scoring</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2_eigen</depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <wildos_planner plugin="${prefix}/planner_plugins.xml"/>
  </export>
</package>
