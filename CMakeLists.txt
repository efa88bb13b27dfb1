# The top-level `wildos` package: launch/, rviz/ and the rostest integration
# tests of the wired pipeline (test/). The stages live in src/.
cmake_minimum_required(VERSION 3.16)
project(wildos)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib geometry_msgs nav_msgs sensor_msgs std_msgs std_srvs rosgraph_msgs tf2_msgs tf2_ros
  wildos_msgs wildos_core)
find_package(Eigen3 REQUIRED)
catkin_package()
include_directories(${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# A synthetic robot driving through a scene: local maps and TF, for trying the
# stack without a robot and for the integration tests.
add_executable(synthetic_drive test/synthetic_drive.cpp)
target_link_libraries(synthetic_drive ${catkin_LIBRARIES})
add_dependencies(synthetic_drive ${catkin_EXPORTED_TARGETS})
install(TARGETS synthetic_drive RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# catkin_ws/src/wildos links to this folder's files: install what the links point at (catkin_package()
# installs package.xml as the link itself, which dangles in the install space; this copy replaces it).
get_filename_component(WILDOS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/package.xml REALPATH)
get_filename_component(WILDOS_ROOT ${WILDOS_ROOT} DIRECTORY)
install(FILES ${WILDOS_ROOT}/package.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY ${WILDOS_ROOT}/launch ${WILDOS_ROOT}/rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_navgraph_pipeline test/navgraph_pipeline.test test/test_navgraph_pipeline.cpp)
  target_link_libraries(test_navgraph_pipeline ${catkin_LIBRARIES})
  add_rostest_gtest(test_navgraph_bad_input test/navgraph_bad_input.test test/test_navgraph_bad_input.cpp)
  target_link_libraries(test_navgraph_bad_input ${catkin_LIBRARIES})
  add_rostest_gtest(test_navgraph_persistence test/navgraph_persistence.test
                    test/test_navgraph_persistence.cpp)
  target_link_libraries(test_navgraph_persistence ${catkin_LIBRARIES})
  add_rostest_gtest(test_sim_mission test/sim_mission.test test/test_sim_mission.cpp)
  target_link_libraries(test_sim_mission ${catkin_LIBRARIES})
  add_rostest(test/sim_mission_fence.test DEPENDENCIES test_sim_mission)
  add_rostest(test/planner_mission_fence.test DEPENDENCIES test_sim_mission)
  add_rostest(test/prior_goal_no_search_mission.test DEPENDENCIES test_sim_mission)
  # dynamic_reconfigure of the planner, triangulation and scoring while they plan (a Python test:
  # rostest finds it in the devel space, the source test/ folder is a link it does not follow).
  configure_file(test/test_reconfigure_planner.py
                 ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/test_reconfigure_planner.py COPYONLY)
  add_rostest(test/reconfigure_planner.test)
  # The stack over two managers (two processes): ExploRFM in the second, the search succeeds.
  configure_file(test/test_two_managers.py
                 ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/test_two_managers.py COPYONLY)
  add_rostest(test/two_managers_mission.test)
  add_rostest_gtest(test_prior_goal_search_mission test/prior_goal_search_mission.test
                    test/test_prior_goal_search_mission.cpp)
  target_link_libraries(test_prior_goal_search_mission ${catkin_LIBRARIES})
  add_rostest_gtest(test_false_estimate_mission test/false_estimate_mission.test
                    test/test_false_estimate_mission.cpp)
  target_link_libraries(test_false_estimate_mission ${catkin_LIBRARIES})
  add_rostest_gtest(test_planner_bad_input test/planner_bad_input.test test/test_planner_bad_input.cpp)
  target_link_libraries(test_planner_bad_input ${catkin_LIBRARIES})
  add_rostest_gtest(test_scored_mission test/scored_mission_fence.test test/test_scored_mission.cpp)
  target_link_libraries(test_scored_mission ${catkin_LIBRARIES})
  # Faults the simulator injects (~fault) into a closed-loop mission, one rostest each.
  add_rostest_gtest(test_fault_mission test/fault_camera_silent.test test/test_fault_mission.cpp)
  target_link_libraries(test_fault_mission ${catkin_LIBRARIES})
  add_dependencies(test_fault_mission ${catkin_EXPORTED_TARGETS})
  foreach(f tf_missing clock_back malformed)
    add_rostest(test/fault_${f}.test DEPENDENCIES test_fault_mission)
  endforeach()
  # The whole stack in one manager on a short object search, and the zero-copy checks: its
  # probe nodelet (test/zero_copy_probe_plugins.xml, exported in package.xml) is test-only.
  add_library(wildos_zero_copy_probe EXCLUDE_FROM_ALL test/zero_copy_probe.cpp)
  target_link_libraries(wildos_zero_copy_probe ${catkin_LIBRARIES})
  add_dependencies(tests wildos_zero_copy_probe)
  # The FindObject action on the short object search: reached; preempted by a second goal, cancelled.
  find_package(actionlib REQUIRED)
  add_rostest_gtest(test_action_find_object test/action_reached.test test/test_action_find_object.cpp)
  target_include_directories(test_action_find_object PRIVATE ${actionlib_INCLUDE_DIRS})
  target_link_libraries(test_action_find_object ${catkin_LIBRARIES} ${actionlib_LIBRARIES})
  add_rostest(test/action_preempt_cancel.test DEPENDENCIES test_action_find_object)
  add_rostest_gtest(test_stack_object_search test/stack_object_search.test test/test_stack_object_search.cpp)
  target_link_libraries(test_stack_object_search ${catkin_LIBRARIES})
  # Fault injection in closed loop: the manager killed and respawned; the graph folder
  # read-only, then full, at save time (the manager under test/unprivileged_writer).
  add_rostest_gtest(test_fault_manager_respawn test/fault_manager_respawn.test
                    test/test_fault_manager_respawn.cpp)
  target_link_libraries(test_fault_manager_respawn ${catkin_LIBRARIES})
  add_rostest_gtest(test_fault_graph_folder test/fault_graph_folder.test test/test_fault_graph_folder.cpp)
  target_link_libraries(test_fault_graph_folder ${catkin_LIBRARIES})
  # The fuzzer: every input type of the stack in one manager, seeded (test/fuzz_messages.h).
  add_rostest_gtest(test_stack_fuzz test/stack_fuzz.test test/test_stack_fuzz.cpp)
  target_link_libraries(test_stack_fuzz ${catkin_LIBRARIES})
  # Python unit tests with Debian's /usr/bin/python3: the launch files, the ./wildos script and its
  # package list. rosunit writes the JUnit file that ctest's wrapper reads.
  # Extra arguments are VAR=value settings of the test's environment.
  function(wildos_python_test name)
    set(xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-${name}.xml)
    string(REPLACE ";" " " env "${ARGN}")
    catkin_run_tests_target("python" "${name}" "rosunit-${name}.xml" COMMAND
      "env ${env} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/${name}.py --gtest_output=xml:${xml}")
  endfunction()
  wildos_python_test(test_mission_launch)     # ExploRFM only for planners that read vision; world paths
  wildos_python_test(test_wildos_script PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/../wildos_sim/src:$PYTHONPATH)  # ./wildos: jobs, paths, worlds, model files
  wildos_python_test(test_setup_packages)     # ./wildos setup's list is exactly what is used
  wildos_python_test(test_install_space WILDOS_BUILD_DIR=${CMAKE_BINARY_DIR})  # runs from an install prefix
  foreach(t test_navgraph_pipeline test_navgraph_bad_input test_navgraph_persistence test_sim_mission
            test_planner_bad_input
            test_scored_mission test_stack_object_search test_false_estimate_mission wildos_zero_copy_probe
            test_action_find_object
            test_fault_manager_respawn test_fault_graph_folder test_stack_fuzz)
    add_dependencies(${t} ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
