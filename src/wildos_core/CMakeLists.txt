cmake_minimum_required(VERSION 3.16)
project(wildos_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(benchmark QUIET)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_core
  DEPENDS EIGEN3
)

include_directories(include ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

add_library(wildos_core
  src/grid/local_map.cpp
  src/grid/signed_distance_field.cpp
  src/graph/spatial_index.cpp
  src/graph/nav_graph.cpp
  src/graph/nav_graph_io.cpp
  src/synthetic/synthetic_scene.cpp
  src/synthetic/rolling_map.cpp
  src/planning/planning_graph.cpp
  src/planning/coarse_grid.cpp
  src/planning/visual_cost_layer.cpp
  src/planning/scored_graph_planner.cpp
  src/planning/goal_supervisor.cpp
  src/planning/search_supervisor.cpp
  src/planning/decision_trace.cpp
  src/lrn/lrn_heading_selector.cpp
  src/triangulation/triangulation_params.cpp
  src/triangulation/triangulation_view.cpp
  src/triangulation/robust_ray_intersection.cpp
  src/triangulation/lidar_localisation.cpp
  src/triangulation/goal_triangulator.cpp
  src/triangulation/reference_goal_triangulator.cpp
  src/triangulation/estimate_confirmation.cpp
  src/triangulation/estimate_gate.cpp
  src/scoring/pinhole_camera.cpp
  src/scoring/scoring_types.cpp
  src/scoring/min_cost_image_path.cpp
  src/scoring/frontier_scorer.cpp
  src/scoring/reference_frontier_scorer.cpp
  src/scoring/frontier_score_memory.cpp
  src/scoring/score_frame.cpp
  src/util/atomic_file.cpp
  src/util/stamp_order.cpp
  src/util/silence_watch.cpp
  src/util/compute_timer.cpp
  src/util/reconfigure_changes.cpp
  src/planning/planner_reconfigure.cpp
  src/scoring/scoring_reconfigure.cpp
  src/triangulation/triangulation_reconfigure.cpp
  src/memory/visual_memory.cpp
  src/memory/retrospective_query.cpp
)
target_include_directories(wildos_core PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(wildos_core ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

# Offline tool: drive through a synthetic forest, build the graph, draw it.
add_executable(navgraph_demo tools/navgraph_demo.cpp tools/graph_drawing.cpp)
target_include_directories(navgraph_demo PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(navgraph_demo wildos_core ${OpenCV_LIBS})

# Offline tool: triangulate the object from a JSON list of views and mask PNGs.
add_executable(triangulate tools/triangulate.cpp)
target_include_directories(triangulate PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(triangulate wildos_core ${OpenCV_LIBS})

# Offline tool: score the frontier nodes of one camera frame (16-bit PNG maps + JSON).
add_executable(score_frame tools/score_frame.cpp)
target_include_directories(score_frame PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(score_frame wildos_core ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

if(benchmark_FOUND)
  add_executable(navgraph_benchmark bench/navgraph_benchmark.cpp)
  target_link_libraries(navgraph_benchmark wildos_core benchmark::benchmark)
  add_executable(planner_benchmark bench/planner_benchmark.cpp)
  target_include_directories(planner_benchmark PRIVATE ${OpenCV_INCLUDE_DIRS} test)  # the rig
  target_link_libraries(planner_benchmark wildos_core ${OpenCV_LIBS} benchmark::benchmark)
  add_executable(triangulation_benchmark bench/triangulation_benchmark.cpp)
  target_include_directories(triangulation_benchmark PRIVATE test)  # the synthetic views
  target_link_libraries(triangulation_benchmark wildos_core benchmark::benchmark)
  add_executable(scoring_benchmark bench/scoring_benchmark.cpp)
  target_include_directories(scoring_benchmark PRIVATE ${OpenCV_INCLUDE_DIRS} test)
  target_link_libraries(scoring_benchmark wildos_core ${OpenCV_LIBS} benchmark::benchmark)
  add_executable(visual_cost_layer_benchmark bench/visual_cost_layer_benchmark.cpp)
  target_include_directories(visual_cost_layer_benchmark PRIVATE ${OpenCV_INCLUDE_DIRS} test)
  target_link_libraries(visual_cost_layer_benchmark wildos_core ${OpenCV_LIBS} benchmark::benchmark)
  add_executable(visual_memory_benchmark bench/visual_memory_benchmark.cpp)
  target_link_libraries(visual_memory_benchmark wildos_core benchmark::benchmark)
  install(TARGETS navgraph_benchmark planner_benchmark triangulation_benchmark scoring_benchmark
                  visual_cost_layer_benchmark visual_memory_benchmark
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS wildos_core navgraph_demo triangulate score_frame
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name local_map signed_distance_field spatial_index nav_graph nav_graph_io synthetic_scene rolling_map
                planning_graph coarse_grid scored_graph_planner scored_graph_planner_lazy goal_supervisor decision_trace lrn_heading_selector
                triangulation_view robust_ray_intersection lidar_localisation goal_triangulator
                reference_goal_triangulator estimate_confirmation estimate_gate
                pinhole_camera min_cost_image_path frontier_scorer reference_frontier_scorer
                frontier_score_memory visual_cost_layer atomic_file cloud_layout log_throttle stamp_range stamp_order silence_watch
                reconfigure_changes planner_reconfigure scoring_reconfigure triangulation_reconfigure
                visual_memory retrospective_query)
    catkin_add_gtest(test_${name} test/test_${name}.cpp)
    target_include_directories(test_${name} PRIVATE test ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(test_${name} wildos_core gtest_main ${OpenCV_LIBS})
  endforeach()
  # The FindObject action's core: "action" in the ctest name (./wildos test -R action).
  catkin_add_gtest(test_action_search_supervisor test/test_search_supervisor.cpp)
  target_link_libraries(test_action_search_supervisor wildos_core gtest_main)
  catkin_add_gtest(test_compute_timer test/test_compute_timer.cpp)
  target_link_libraries(test_compute_timer wildos_core gtest_main)
  # Runs the built tool on a generated example (views, mask PNGs, JSON).
  catkin_add_gtest(test_triangulate_tool test/test_triangulate_tool.cpp)
  target_include_directories(test_triangulate_tool PRIVATE test ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(test_triangulate_tool wildos_core ${OpenCV_LIBS} gtest_main)
  target_compile_definitions(test_triangulate_tool PRIVATE TRIANGULATE_TOOL="$<TARGET_FILE:triangulate>")
  add_dependencies(test_triangulate_tool triangulate)
  # The offline tool, run as a program on a generated frame.
  catkin_add_gtest(test_score_frame test/test_score_frame.cpp)
  target_include_directories(test_score_frame PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(test_score_frame PRIVATE SCORE_FRAME_TOOL="$<TARGET_FILE:score_frame>")
  target_link_libraries(test_score_frame gtest_main ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  add_dependencies(test_score_frame score_frame)
endif()
