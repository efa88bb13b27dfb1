cmake_minimum_required(VERSION 3.16)
project(wildos_scoring)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib sensor_msgs std_msgs visualization_msgs wildos_msgs wildos_core dynamic_reconfigure)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

# Live tuning (rqt_reconfigure, dynparam): ScoringConfig.h
generate_dynamic_reconfigure_options(cfg/Scoring.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_scoring_ros
  CATKIN_DEPENDS roscpp nodelet sensor_msgs std_msgs visualization_msgs wildos_msgs wildos_core dynamic_reconfigure
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# Message -> core conversions, the visualisation and the stamp gate, shared by the nodelet and its tests.
add_library(wildos_scoring_ros src/vision_maps_conversion.cpp src/score_visualisation.cpp src/vision_stamp_gate.cpp)
target_link_libraries(wildos_scoring_ros ${catkin_LIBRARIES} ${OpenCV_LIBS})
add_dependencies(wildos_scoring_ros ${catkin_EXPORTED_TARGETS})

add_library(wildos_scoring_nodelet src/scoring_nodelet.cpp)
target_link_libraries(wildos_scoring_nodelet wildos_scoring_ros ${catkin_LIBRARIES})
add_dependencies(wildos_scoring_nodelet ${PROJECT_NAME}_gencfg)

install(TARGETS wildos_scoring_ros wildos_scoring_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_vision_maps_conversion test/test_vision_maps_conversion.cpp)
  target_link_libraries(test_vision_maps_conversion wildos_scoring_ros gtest_main)
  catkin_add_gtest(test_vision_stamp_gate test/test_vision_stamp_gate.cpp)
  target_link_libraries(test_vision_stamp_gate wildos_scoring_ros gtest_main)
  # The nodelet in a manager: new maps, a clock that jumps back, unusable openings.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_scoring_nodelet test/scoring_nodelet.test test/test_scoring_nodelet.cpp)
  target_link_libraries(test_scoring_nodelet ${catkin_LIBRARIES})
  add_dependencies(test_scoring_nodelet wildos_scoring_nodelet ${catkin_EXPORTED_TARGETS})
endif()
