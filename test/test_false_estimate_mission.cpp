// Publishes a false goal estimate (nothing there) and watches the planner give it up:
// its goal source goes to the estimate and back to g0, one decision names the rejected
// goal, the triangulation is told (goal_given_up), and the mission still succeeds.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/PlanningDecision.h>

#include "spin_until.h"

namespace {

constexpr double kFalseX = 12.0, kFalseY = 20.0;

struct Watch {
  std::string outcome;
  std::vector<std::string> sources;
  int rejected_decisions = 0, given_up = 0;
  double rejected_error = INFINITY;
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& s) {
    if (sources.empty() || sources.back() != s->goal_source) sources.push_back(s->goal_source);
  }
  void onDecision(const wildos_msgs::PlanningDecision::ConstPtr& d) {
    for (const auto& g : d->rejected_goals) {
      ++rejected_decisions;
      rejected_error = std::hypot(g.x - kFalseX, g.y - kFalseY);
    }
  }
  void onGivenUp(const geometry_msgs::PointStamped::ConstPtr&) { ++given_up; }
};

TEST(FalseEstimateMission, GivesUpAGoalItStandsAtWithoutSuccessAndStillFindsTheFlag) {
  ros::NodeHandle nh;
  Watch watch;
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("planner_status", 100, &Watch::onStatus, &watch);
  auto c = nh.subscribe("planning_decision", 100, &Watch::onDecision, &watch);
  auto d = nh.subscribe("goal_given_up", 10, &Watch::onGivenUp, &watch);
  auto source = nh.advertise<std_msgs::String>("goal_estimate/source", 1, true);
  auto estimate = nh.advertise<geometry_msgs::PoseStamped>("goal_estimate", 1, true);
  std_msgs::String s;
  s.data = "triangulation";
  source.publish(s);
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "map";
  p.pose.position.x = kFalseX;
  p.pose.position.y = kFalseY;
  p.pose.orientation.w = 1.0;
  estimate.publish(p);
  spinUntil([&] { return !watch.outcome.empty(); }, 280.0);
  std::string sources;
  for (const std::string& x : watch.sources) sources += x + " ";
  ROS_INFO("false estimate mission: %s; goal sources: %s", watch.outcome.c_str(), sources.c_str());
  EXPECT_EQ(watch.outcome, "success");
  ASSERT_GE(watch.sources.size(), 2u) << sources;
  EXPECT_NE(std::find(watch.sources.begin(), watch.sources.end(), "estimate"), watch.sources.end()) << sources;
  EXPECT_EQ(watch.sources.back(), "g0") << sources;
  EXPECT_EQ(watch.rejected_decisions, 1);  // given up once, and ignored afterwards
  EXPECT_LT(watch.rejected_error, 0.1);
  EXPECT_EQ(watch.given_up, 1);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_false_estimate_mission");
  return RUN_ALL_TESTS();
}
