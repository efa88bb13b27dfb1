<?xml version="1.0"?>
<package format="2">
  <name>wildos_core</name>
  <version>0.1.0</version>
  <description>ROS-free WildOS algorithms: local map, signed distance fields, navigation graph (Algorithms 1-5), synthetic scenes.</description>
  <maintainer email="dev@wildos.invalid">WildOS developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>opencv</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <test_depend>gtest</test_depend>
</package>
