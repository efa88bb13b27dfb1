<?xml version="1.0"?>
<package format="2">
  <name>wildos_msgs</name>
  <version>0.1.0</version>
  <description>WildOS messages and services: the navigation graph (and, in later stages, the scored graph, vision maps and goal estimate) and the FindObject action.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
