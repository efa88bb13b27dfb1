cmake_minimum_required(VERSION 3.16)
project(wildos_octomap)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp pluginlib sensor_msgs std_msgs std_srvs visualization_msgs geometry_msgs tf2_ros
  pcl_conversions wildos_core wildos_planner wildos_sim)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(PCL REQUIRED COMPONENTS common)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(benchmark QUIET)

# The Python package wildos_octomap (src/wildos_octomap); catkin requires this before catkin_package().
catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_octomap_core
  CATKIN_DEPENDS roscpp geometry_msgs sensor_msgs std_msgs std_srvs visualization_msgs wildos_planner wildos_core
  DEPENDS EIGEN3 OCTOMAP
)

# OctoMap's and PCL's headers warn under -Wpedantic: system headers.
include_directories(include ${EIGEN3_INCLUDE_DIRS})
include_directories(SYSTEM ${OCTOMAP_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS})

# The ROS-free core: OcTree, frontier voxels, clusters, 2D projection and planning.
add_library(wildos_octomap_core
  src/core/occupancy_octree.cpp
  src/core/column_state.cpp
  src/core/frontier_voxels.cpp
  src/core/frontier_voxels_naive.cpp
  src/core/frontier_clusters.cpp
  src/core/frontier_clusters_naive.cpp
  src/core/projected_grid_2d.cpp
  src/core/projected_grid_2d_naive.cpp
  src/core/grid_planner.cpp
  src/core/frontier_cluster_selector.cpp
)
# wildos_core: its atomic file replace for the .bt (ROS-free like this library).
target_link_libraries(wildos_octomap_core ${OCTOMAP_LIBRARIES} ${wildos_core_LIBRARIES})

# The GlobalPlanner plugin: loaded by pluginlib only, never linked.
add_library(wildos_octomap_planner_plugin
  src/ros/octomap_frontier_planner.cpp
  src/ros/cloud_input.cpp
  src/ros/octomap_markers.cpp
)
target_link_libraries(wildos_octomap_planner_plugin wildos_octomap_core ${catkin_LIBRARIES} ${PCL_LIBRARIES})
add_dependencies(wildos_octomap_planner_plugin ${catkin_EXPORTED_TARGETS})

# The comparison's plot: memory against distance driven.
add_executable(memory_plot tools/memory_plot.cpp)
target_include_directories(memory_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(memory_plot ${OpenCV_LIBS})

if(benchmark_FOUND)
  add_executable(octomap_benchmark bench/octomap_benchmark.cpp)
  target_link_libraries(octomap_benchmark wildos_octomap_core ${catkin_LIBRARIES} benchmark::benchmark)
  install(TARGETS octomap_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS wildos_octomap_core wildos_octomap_planner_plugin memory_plot
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/mission_recorder.py scripts/dense_vs_sparse.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES octomap_planner_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest per class of the core.
  foreach(name occupancy_octree frontier_voxels frontier_clusters projected_grid_2d grid_planner
               frontier_cluster_selector)
    catkin_add_gtest(octomap_test_${name} test/test_${name}.cpp)
    target_include_directories(octomap_test_${name} PRIVATE test)
    target_link_libraries(octomap_test_${name} wildos_octomap_core gtest_main)
  endforeach()
  # The cloud conversion of the plugin (never linked: its source goes into the test).
  catkin_add_gtest(octomap_test_cloud_input test/test_cloud_input.cpp src/ros/cloud_input.cpp)
  target_link_libraries(octomap_test_cloud_input ${catkin_LIBRARIES} ${PCL_LIBRARIES} gtest_main)
  find_package(rostest REQUIRED)
  add_rostest_gtest(octomap_test_plugin test/octomap_plugin.test test/test_octomap_plugin.cpp)
  target_include_directories(octomap_test_plugin PRIVATE test)
  target_link_libraries(octomap_test_plugin wildos_octomap_core ${catkin_LIBRARIES})
  add_dependencies(octomap_test_plugin wildos_octomap_planner_plugin)
  # A short closed-loop mission through the simulator (the wildos package's test node).
  add_rostest(test/octomap_mission_open_field.test DEPENDENCIES test_sim_mission wildos_octomap_planner_plugin)
  # dense_vs_sparse.py's runner (Python unittest); rosunit writes the JUnit file ctest's wrapper reads.
  set(xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-test_dense_vs_sparse.xml)
  catkin_run_tests_target("python" "test_dense_vs_sparse" "rosunit-test_dense_vs_sparse.xml" COMMAND
    "env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/src:$PYTHONPATH /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_dense_vs_sparse.py --gtest_output=xml:${xml}")
endif()
