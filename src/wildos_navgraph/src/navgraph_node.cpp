// Runs NavGraphNodelet as a standalone node (same parameters, topics, services).
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "navgraph");
  nodelet::Loader loader(false);
  const nodelet::M_string remappings(ros::names::getRemappings());
  const nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "wildos_navgraph/NavGraphNodelet", remappings,
                   args)) {
    ROS_FATAL("could not load wildos_navgraph/NavGraphNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
