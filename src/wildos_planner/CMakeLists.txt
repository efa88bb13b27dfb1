cmake_minimum_required(VERSION 3.16)
project(wildos_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib geometry_msgs nav_msgs std_msgs std_srvs tf2 tf2_ros tf2_eigen visualization_msgs wildos_msgs
  wildos_core wildos_navgraph wildos_scoring dynamic_reconfigure actionlib actionlib_msgs)
find_package(Eigen3 REQUIRED)

# Live tuning (rqt_reconfigure, dynparam): PlannerConfig.h
generate_dynamic_reconfigure_options(cfg/Planner.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_planner_interface
  CATKIN_DEPENDS roscpp nodelet pluginlib geometry_msgs nav_msgs std_msgs std_srvs tf2 tf2_ros tf2_eigen
                 visualization_msgs wildos_msgs wildos_core wildos_navgraph wildos_scoring dynamic_reconfigure
                 actionlib actionlib_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# The interface users implement; plugins are loaded by pluginlib only, never
# linked (class_loader refuses a factory from a library linked directly).
add_library(wildos_planner_interface src/global_planner.cpp)
target_link_libraries(wildos_planner_interface ${catkin_LIBRARIES})

add_library(wildos_planner_plugins src/scored_graph_planner_plugin.cpp src/lrn_planner_plugin.cpp)
target_link_libraries(wildos_planner_plugins wildos_planner_interface ${catkin_LIBRARIES})
add_dependencies(wildos_planner_plugins ${catkin_EXPORTED_TARGETS})

add_library(wildos_planner_nodelet src/planner_nodelet.cpp)
target_link_libraries(wildos_planner_nodelet wildos_planner_interface ${catkin_LIBRARIES})
add_dependencies(wildos_planner_nodelet ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)

# The FindObject action server (its own nodelet, in the planner's manager).
add_library(wildos_find_object_server src/find_object_server.cpp)
target_link_libraries(wildos_find_object_server ${catkin_LIBRARIES})
add_dependencies(wildos_find_object_server ${catkin_EXPORTED_TARGETS})

install(TARGETS wildos_planner_interface wildos_planner_plugins wildos_planner_nodelet wildos_find_object_server
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES planner_plugins.xml nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/explain.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_planner_plugins test/planner_plugins.test test/test_planner_plugins.cpp)
  target_link_libraries(test_planner_plugins wildos_planner_interface ${catkin_LIBRARIES})
  add_dependencies(test_planner_plugins wildos_planner_plugins)
endif()
