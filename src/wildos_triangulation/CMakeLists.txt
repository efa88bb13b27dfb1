cmake_minimum_required(VERSION 3.16)
project(wildos_triangulation)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib geometry_msgs sensor_msgs std_msgs std_srvs visualization_msgs
  tf2_ros tf2_eigen wildos_msgs wildos_core dynamic_reconfigure)
find_package(Eigen3 REQUIRED)

# Live tuning (rqt_reconfigure, dynparam): TriangulationConfig.h
generate_dynamic_reconfigure_options(cfg/Triangulation.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_triangulation_ros
  CATKIN_DEPENDS roscpp nodelet geometry_msgs sensor_msgs std_msgs std_srvs visualization_msgs
                 tf2_ros wildos_msgs wildos_core dynamic_reconfigure
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# Message <-> core conversions and the LiDAR consensus, shared by the nodelet and its tests.
add_library(wildos_triangulation_ros src/view_conversion.cpp src/cloud_conversion.cpp
            src/estimate_messages.cpp src/lidar_fix_consensus.cpp)
target_link_libraries(wildos_triangulation_ros ${catkin_LIBRARIES})
add_dependencies(wildos_triangulation_ros ${catkin_EXPORTED_TARGETS})

add_library(wildos_triangulation_nodelet src/triangulation_nodelet.cpp src/triangulation_memory.cpp)
target_link_libraries(wildos_triangulation_nodelet wildos_triangulation_ros ${catkin_LIBRARIES})
add_dependencies(wildos_triangulation_nodelet ${PROJECT_NAME}_gencfg)

install(TARGETS wildos_triangulation_ros wildos_triangulation_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_triangulation_conversion test/test_view_conversion.cpp
                   test/test_estimate_messages.cpp test/test_lidar_fix_consensus.cpp)
  target_link_libraries(test_triangulation_conversion wildos_triangulation_ros gtest_main)
  # The nodelet alone, fed bad and then good synthetic views (no simulator).
  add_rostest_gtest(test_triangulation_bad_input test/triangulation_bad_input.test
                    test/test_triangulation_bad_input.cpp)
  target_link_libraries(test_triangulation_bad_input ${catkin_LIBRARIES})
  # min_inlier_views tuned live (dynamic_reconfigure) decides the next goal.
  add_rostest_gtest(test_reconfigure_triangulation test/reconfigure_triangulation.test
                    test/test_reconfigure_triangulation.cpp)
  target_link_libraries(test_reconfigure_triangulation ${catkin_LIBRARIES})
  # A short object search in the simulator: the goal switches from g0 to the estimate.
  add_rostest_gtest(test_triangulation_mission test/triangulation_mission.test
                    test/test_triangulation_mission.cpp)
  target_link_libraries(test_triangulation_mission ${catkin_LIBRARIES})
  foreach(t test_triangulation_bad_input test_triangulation_mission test_reconfigure_triangulation)
    add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
