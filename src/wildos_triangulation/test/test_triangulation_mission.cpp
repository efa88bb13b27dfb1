// Watches a short object search: the planner's goal source (g0 first, then the
// estimate, never back), the goal estimates against the true object position (the
// first one relative to the robot's distance to the object, the last one in metres)
// and the mission's outcome.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/PlannerStatus.h>

namespace {

struct Watch {
  double object_x = 0.0, object_y = 0.0;
  std::string outcome;
  size_t g0_statuses = 0, estimate_statuses = 0, back_to_g0 = 0, estimates = 0;
  std::vector<std::string> sources;
  double first_error = NAN, first_range = NAN, last_error = NAN, at50_error = NAN, at50_range = NAN;
  std::string trace;  // error / range / largest planar sigma of each spread, for the log
  double robot_x = NAN, robot_y = NAN;

  double error(const geometry_msgs::Point& p) const { return std::hypot(p.x - object_x, p.y - object_y); }
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onOdom(const nav_msgs::Odometry::ConstPtr& o) {
    robot_x = o->pose.pose.position.x;
    robot_y = o->pose.pose.position.y;
  }
  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& s) {
    if (s->goal_source == "g0") {
      ++g0_statuses;
      back_to_g0 += estimate_statuses > 0;
    } else if (s->goal_source == "estimate") {
      ++estimate_statuses;
    }
  }
  void onEstimate(const geometry_msgs::PoseStamped::ConstPtr& g) {
    const double range = std::hypot(robot_x - object_x, robot_y - object_y);
    last_error = error(g->pose.position);
    if (estimates++ == 0) {
      first_error = last_error;
      first_range = range;
    }
    if (std::isnan(at50_range) && range <= 50.0) {
      at50_error = last_error;
      at50_range = range;
    }
  }
  void onSpread(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& s) {
    const double a = s->pose.covariance[0], b = s->pose.covariance[1], d = s->pose.covariance[7];
    const double sigma = std::sqrt(std::max(0.0, 0.5 * (a + d) + std::hypot(0.5 * (a - d), b)));
    char line[96];
    std::snprintf(line, sizeof(line), " %.1f/%.0f/%.1f", error(s->pose.pose.position),
                  std::hypot(robot_x - object_x, robot_y - object_y), sigma);
    trace += line;
  }
  void onSource(const std_msgs::String::ConstPtr& s) { sources.push_back(s->data); }
};

TEST(TriangulationMission, SwitchesFromG0ToTheEstimateAndReachesTheObject) {
  ros::NodeHandle nh, pnh("~");
  Watch watch;
  double max_final_error = 2.0, max_first_error_fraction = 0.2;
  pnh.getParam("object_x", watch.object_x);
  pnh.getParam("object_y", watch.object_y);
  pnh.getParam("max_final_error", max_final_error);
  pnh.getParam("max_first_error_fraction", max_first_error_fraction);
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("planner_status", 100, &Watch::onStatus, &watch);
  auto c = nh.subscribe("goal_estimate", 100, &Watch::onEstimate, &watch);
  auto d = nh.subscribe("goal_estimate/source", 10, &Watch::onSource, &watch);
  auto e = nh.subscribe("odom", 10, &Watch::onOdom, &watch);
  auto f = nh.subscribe("goal_estimate/spread", 100, &Watch::onSpread, &watch);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(380.0);
  while (ros::ok() && watch.outcome.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  std::string sources;
  for (const std::string& s : watch.sources) sources += s + " ";
  ROS_INFO("triangulation mission: %s; %zu estimates (sources: %s), first %.1f m off at %.1f m "
           "range, %.1f m off at %.1f m range, last %.1f m off; planner statuses: %zu on g0, %zu "
           "on the estimate", watch.outcome.c_str(), watch.estimates, sources.c_str(),
           watch.first_error, watch.first_range, watch.at50_error, watch.at50_range, watch.last_error,
           watch.g0_statuses, watch.estimate_statuses);
  ROS_INFO("estimates (error / range / largest sigma, m):%s", watch.trace.c_str());
  EXPECT_EQ(watch.outcome, "success");
  EXPECT_GT(watch.g0_statuses, 0u) << "the planner never planned on g0";
  EXPECT_GT(watch.estimate_statuses, 0u) << "the planner never switched to the estimate";
  EXPECT_EQ(watch.back_to_g0, 0u) << "the planner went back to g0";
  ASSERT_GT(watch.estimates, 0u);
  // The first goal comes from the cameras, far beyond LiDAR range (50 m) ...
  EXPECT_GT(watch.first_range, 50.0) << "the first estimate came late";
  EXPECT_EQ(watch.sources.empty() ? "" : watch.sources.front(), "triangulation");
  EXPECT_LT(watch.first_error, max_first_error_fraction * watch.first_range);
  // ... and the last one, from LiDAR near the object, lies on it.
  EXPECT_LT(watch.last_error, max_final_error);
  EXPECT_EQ(watch.sources.empty() ? "" : watch.sources.back(), "lidar");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_triangulation_mission");
  return RUN_ALL_TESTS();
}
