cmake_minimum_required(VERSION 3.16)
project(wildos_navgraph)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2_ros nav_msgs std_msgs std_srvs geometry_msgs visualization_msgs
  wildos_msgs wildos_core)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_navgraph_ros
  CATKIN_DEPENDS roscpp nodelet tf2_ros geometry_msgs nav_msgs std_msgs std_srvs visualization_msgs wildos_msgs
    wildos_core
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# Message <-> core conversions, markers, where graphs may be saved and which save
# failures are logged: shared by the nodelet and its tests.
add_library(wildos_navgraph_ros src/conversions.cpp src/graph_markers.cpp src/graph_file_policy.cpp
  src/save_failure_log.cpp)
target_link_libraries(wildos_navgraph_ros ${catkin_LIBRARIES})
add_dependencies(wildos_navgraph_ros ${catkin_EXPORTED_TARGETS})

add_library(wildos_navgraph_nodelet src/navgraph_nodelet.cpp)
target_link_libraries(wildos_navgraph_nodelet wildos_navgraph_ros ${catkin_LIBRARIES})

# The same nodelet as a plain node, for robots that run no manager.
add_executable(navgraph_node src/navgraph_node.cpp)
target_link_libraries(navgraph_node ${catkin_LIBRARIES})

install(TARGETS wildos_navgraph_ros wildos_navgraph_nodelet navgraph_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_conversions test/test_conversions.cpp)
  target_link_libraries(test_conversions wildos_navgraph_ros gtest_main)
  catkin_add_gtest(test_graph_file_policy test/test_graph_file_policy.cpp)
  target_link_libraries(test_graph_file_policy wildos_navgraph_ros gtest_main)
  catkin_add_gtest(test_save_failure_log test/test_save_failure_log.cpp)
  target_link_libraries(test_save_failure_log wildos_navgraph_ros gtest_main)
endif()
