# The top-level `wildos` package: launch/, rviz/ and the rostest integration
# tests of the wired pipeline (test/). The stages live in src/.
cmake_minimum_required(VERSION 3.16)
project(wildos)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS roscpp nav_msgs tf2_msgs rosgraph_msgs wildos_msgs wildos_core)
catkin_package()

install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(GTest REQUIRED)
  include_directories(${catkin_INCLUDE_DIRS})
  # Drives a synthetic robot through a scene, publishing its local maps and TF.
  add_executable(synthetic_drive test/synthetic_drive.cpp)
  target_link_libraries(synthetic_drive ${catkin_LIBRARIES})
  add_dependencies(synthetic_drive ${catkin_EXPORTED_TARGETS})

  add_rostest_gtest(test_navgraph_pipeline test/navgraph_pipeline.test test/test_navgraph_pipeline.cpp)
  target_link_libraries(test_navgraph_pipeline ${catkin_LIBRARIES})
  add_rostest_gtest(test_navgraph_bad_input test/navgraph_bad_input.test test/test_navgraph_bad_input.cpp)
  target_link_libraries(test_navgraph_bad_input ${catkin_LIBRARIES})
endif()
