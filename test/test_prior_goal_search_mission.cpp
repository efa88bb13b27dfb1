// Watches the search around g0 on test/worlds/hidden_object.yaml: the planner's goal
// source goes g0 -> g0_search -> estimate (the object is seen only during
// the search, which explores the frontiers around g0), and the mission succeeds.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/PlannerStatus.h>

#include "spin_until.h"

namespace {

struct Watch {
  std::string outcome;
  std::vector<std::string> sources;  // each change of the planner's goal source
  double farthest_goal = 0.0;        // from g0, while searching around it
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& s) {
    if (sources.empty() || sources.back() != s->goal_source) sources.push_back(s->goal_source);
    if (s->goal_source == "g0_search")
      farthest_goal = std::max(farthest_goal, std::hypot(s->goal.x - 0.0, s->goal.y - 40.0));
  }
};

TEST(PriorGoalSearchMission, SearchesAroundG0UntilTheHiddenObjectIsSeenThenReachesIt) {
  ros::NodeHandle nh;
  Watch watch;
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("planner_status", 100, &Watch::onStatus, &watch);
  spinUntil([&] { return !watch.outcome.empty(); }, 380.0);
  std::string sources;
  for (const std::string& s : watch.sources) sources += s + " ";
  ROS_INFO("search mission: %s; goal sources: %s", watch.outcome.c_str(), sources.c_str());
  EXPECT_EQ(watch.outcome, "success");
  ASSERT_GE(watch.sources.size(), 3u) << sources;
  EXPECT_EQ(watch.sources[0], "g0");
  EXPECT_EQ(watch.sources[1], "g0_search") << "the object was seen before the search: " << sources;
  EXPECT_EQ(watch.sources.back(), "estimate");
  EXPECT_LE(watch.farthest_goal, 1e-3);  // the search explores around g0 itself
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_prior_goal_search_mission");
  return RUN_ALL_TESTS();
}
