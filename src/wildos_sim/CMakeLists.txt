cmake_minimum_required(VERSION 3.16)
project(wildos_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp rosgraph_msgs std_msgs geometry_msgs nav_msgs sensor_msgs tf2_ros tf2_eigen wildos_msgs wildos_core)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(benchmark QUIET)

# The Python package wildos_sim (src/wildos_sim); catkin requires this before catkin_package().
catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_sim_core
  CATKIN_DEPENDS roscpp rosgraph_msgs geometry_msgs nav_msgs sensor_msgs std_msgs wildos_msgs wildos_core
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
# OMPL's own headers warn under -Wpedantic: include them as system headers.
include_directories(SYSTEM ${OMPL_INCLUDE_DIRS})

# The ROS-free simulator: world, sensors, robot, local planner, missions.
add_library(wildos_sim_core
  src/world/world.cpp
  src/world/world_raster.cpp
  src/world/world_loader.cpp
  src/world/procedural.cpp
  src/world/mission_seed.cpp
  src/sensors/obstacle_index.cpp
  src/sensors/camera_rig.cpp
  src/sensors/camera_renderer.cpp
  src/sensors/lidar.cpp
  src/sensors/local_map_sensor.cpp
  src/sensors/oracle_vision.cpp
  src/sensors/correlated_vision_errors.cpp
  src/robot/unicycle.cpp
  src/planning/collision_guard.cpp
  src/planning/local_planner.cpp
  src/planning/path_follower.cpp
  src/planning/geodesic.cpp
  src/mission/mission_metrics.cpp
  src/mission/goal_reversals.cpp
  src/mission/goal_estimate_track.cpp
  src/mission/mission_picture.cpp
  src/mission/simulation.cpp
  src/mission/fault_schedule.cpp
)
target_link_libraries(wildos_sim_core ${catkin_LIBRARIES} ${OMPL_LIBRARIES} yaml-cpp ${OpenCV_LIBS})
target_compile_definitions(wildos_sim_core PUBLIC
  WILDOS_SIM_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds")

# results.json on its own, ROS-free, for sim_node and its test.
add_library(${PROJECT_NAME}_results STATIC src/ros/results_json.cpp)
target_link_libraries(${PROJECT_NAME}_results wildos_sim_core nlohmann_json::nlohmann_json)

add_executable(sim_node src/ros/sim_node.cpp src/ros/oracle_vision_publisher.cpp src/ros/lockstep.cpp
  src/ros/mission_output.cpp src/ros/world_from_params.cpp src/ros/malformed_messages.cpp)
target_link_libraries(sim_node wildos_sim_core ${PROJECT_NAME}_results ${catkin_LIBRARIES})
add_dependencies(sim_node ${catkin_EXPORTED_TARGETS})

add_executable(straight_to_goal_node src/ros/straight_to_goal_node.cpp)
target_link_libraries(straight_to_goal_node ${catkin_LIBRARIES})

add_executable(guard_stress tools/guard_stress.cpp)
target_link_libraries(guard_stress wildos_sim_core)

if(benchmark_FOUND)
  add_executable(sim_benchmark bench/sim_benchmark.cpp)
  target_link_libraries(sim_benchmark wildos_sim_core benchmark::benchmark)
  install(TARGETS sim_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS wildos_sim_core sim_node straight_to_goal_node guard_stress
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/mission_batch.py scripts/forgotten_goals.py scripts/find_object_mission.py scripts/soak_recorder.py scripts/soak_report.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  file(GLOB sim_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/test test/test_*.cpp)
  foreach(test_file ${sim_tests})
    get_filename_component(name ${test_file} NAME_WE)
    catkin_add_gtest(sim_${name} test/${test_file})
    target_link_libraries(sim_${name} wildos_sim_core gtest_main)
  endforeach()
  catkin_add_gtest(sim_test_results_json test/ros/test_results_json.cpp)
  target_include_directories(sim_test_results_json PRIVATE src/ros)
  target_link_libraries(sim_test_results_json ${PROJECT_NAME}_results gtest_main)
  # Python unit tests of the scripts; rosunit writes the JUnit file that ctest's wrapper reads.
  set(xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-test_mission_batch.xml)
  catkin_run_tests_target("python" "test_mission_batch" "rosunit-test_mission_batch.xml" COMMAND
    "env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/src:$PYTHONPATH /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_mission_batch.py --gtest_output=xml:${xml}")
  # soak_report.py's figures and picture on a synthetic soak.csv.
  set(soak_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-test_soak_report.xml)
  catkin_run_tests_target("python" "test_soak_report" "rosunit-test_soak_report.xml" COMMAND
    "env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/src:$PYTHONPATH /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_soak_report.py --gtest_output=xml:${soak_xml}")
endif()
