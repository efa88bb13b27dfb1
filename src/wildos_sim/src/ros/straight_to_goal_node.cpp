// straight_to_goal: the simplest goal-directed global planner, for checking the
// simulator and the mission runner before the graph planners exist: on every
// local map it sends, as the local goal, the point d_local metres along the
// straight line from the robot to the prior goal g0. It knows nothing of
// obstacles, so a fence between the robot and g0 stops it: that is the point.
// The robot is at the centre of its robot-centric local map: no TF wait, which
// under a lockstep clock would stall until simulated time moves.
#include <cmath>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "straight_to_goal");
  ros::NodeHandle nh, pnh("~");
  double d_local = 5.0;
  pnh.param("d_local", d_local, d_local);
  geometry_msgs::PoseStamped::ConstPtr g0;
  auto goal_pub = nh.advertise<geometry_msgs::PoseStamped>("local_goal", 1);
  auto g0_sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "prior_goal", 1, [&](const geometry_msgs::PoseStamped::ConstPtr& g) { g0 = g; });
  auto map_sub = nh.subscribe<nav_msgs::OccupancyGrid>(
      "local_map", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr& map) {
        if (!g0) {
          ROS_WARN_THROTTLE(5.0, "straight_to_goal: no prior goal on %s yet",
                            g0_sub.getTopic().c_str());
          return;
        }
        if (map->header.frame_id != g0->header.frame_id && g0->header.frame_id != "map") {
          ROS_ERROR_THROTTLE(5.0, "straight_to_goal: local map in '%s' but g0 in '%s'",
                             map->header.frame_id.c_str(), g0->header.frame_id.c_str());
          return;
        }
        const double half = 0.5 * map->info.resolution;
        const double rx = map->info.origin.position.x + half * map->info.width;
        const double ry = map->info.origin.position.y + half * map->info.height;
        const double dx = g0->pose.position.x - rx, dy = g0->pose.position.y - ry;
        const double dist = std::hypot(dx, dy);
        const double step = dist > 1e-9 ? std::min(d_local, dist) / dist : 0.0;
        geometry_msgs::PoseStamped goal;
        goal.header.stamp = map->header.stamp;  // pairs the answer with its input (lockstep)
        goal.header.frame_id = g0->header.frame_id;
        goal.pose.position.x = rx + step * dx;
        goal.pose.position.y = ry + step * dy;
        const double yaw = std::atan2(dy, dx);
        goal.pose.orientation.z = std::sin(0.5 * yaw);
        goal.pose.orientation.w = std::cos(0.5 * yaw);
        goal_pub.publish(goal);
      });
  ros::spin();
  return 0;
}
