cmake_minimum_required(VERSION 3.16)
project(wildos_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs actionlib_msgs)

add_message_files(FILES NavGraphNode.msg NavGraphEdge.msg NavGraph.msg PlannerStatus.msg
  CameraVisionMaps.msg VisionMaps.msg FrontierNodeScores.msg ScoredNavGraph.msg
  FrontierChoice.msg PlanningDecision.msg ComputeTime.msg MemoryViews.msg)
add_service_files(FILES SaveNavGraph.srv)
add_action_files(FILES FindObject.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs actionlib_msgs)
