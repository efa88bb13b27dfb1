// The FindObject action (wildos_planner/FindObjectServer) on the short simulated object
// search (test/worlds/short_object_search.yaml: a golf cart 70 m north, an orange flag at
// (26, 20)), as a robot integrator's client drives it. The simulator does not publish the
// query: only the action does.
//  - action_reached.test (FindObjectAction.ReachesTheObject): one goal runs to REACHED,
//    near the cart, with feedback at >= 1 Hz through the phases, and the planner holds after.
//  - action_preempt_cancel.test (FindObjectAction.ASecondGoalPreemptsAndCancelHolds): a second
//    goal (g0 given in base_link: TF) preempts the first and the planner's goal changes to it
//    without a stop in between; cancelling it makes the planner hold within one planning
//    cycle (local goal = the robot's pose, empty path, status "holding") and the robot stops.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <wildos_msgs/FindObjectAction.h>
#include <wildos_msgs/PlannerStatus.h>

#include "spin_until.h"

namespace {

using Client = actionlib::SimpleActionClient<wildos_msgs::FindObjectAction>;
using wildos_msgs::FindObjectFeedback;
using wildos_msgs::FindObjectResult;

double dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

// What the stack says, keyed by the stamp of the graph it planned on.
struct Watch {
  std::vector<wildos_msgs::PlannerStatus> statuses;
  std::map<uint64_t, geometry_msgs::PoseStamped> local_goals;
  std::map<uint64_t, size_t> path_sizes;
  std::map<uint64_t, nav_msgs::Odometry> odom;
  nav_msgs::Odometry last_odom;
  ros::NodeHandle nh;
  ros::Subscriber s1 = nh.subscribe("planner_status", 100, &Watch::onStatus, this);
  ros::Subscriber s2 = nh.subscribe("local_goal", 100, &Watch::onLocalGoal, this);
  ros::Subscriber s3 = nh.subscribe("global_path", 100, &Watch::onPath, this);
  ros::Subscriber s4 = nh.subscribe("odom", 1000, &Watch::onOdom, this);

  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& m) { statuses.push_back(*m); }
  void onLocalGoal(const geometry_msgs::PoseStamped::ConstPtr& m) { local_goals[m->header.stamp.toNSec()] = *m; }
  void onPath(const nav_msgs::Path::ConstPtr& m) { path_sizes[m->header.stamp.toNSec()] = m->poses.size(); }
  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    odom[m->header.stamp.toNSec()] = *m;
    last_odom = *m;
  }
};

struct FeedbackLog {
  std::vector<FindObjectFeedback> all;
  std::set<uint8_t> phases;
  void add(const wildos_msgs::FindObjectFeedbackConstPtr& f) {
    all.push_back(*f);
    phases.insert(f->phase);
  }
};

wildos_msgs::FindObjectGoal goal(const std::string& query, const std::string& frame, double x, double y) {
  wildos_msgs::FindObjectGoal g;
  g.query = query;
  g.prior_goal.header.frame_id = frame;
  g.prior_goal.pose.position.x = x;
  g.prior_goal.pose.position.y = y;
  g.prior_goal.pose.orientation.w = 1.0;
  g.reach_distance = 3.0;
  g.time_limit = 300.0;
  return g;
}

bool connect(Client& c) { return spinUntil([&] { return c.isServerConnected(); }, 90.0); }
bool done(Client& c) { return c.getState().isDone(); }

}  // namespace

TEST(FindObjectAction, ReachesTheObject) {
  ros::NodeHandle pnh("~");
  const double object_x = pnh.param("object_x", 10.0), object_y = pnh.param("object_y", 70.0);
  Watch watch;
  Client client("find_object", false);
  ASSERT_TRUE(connect(client)) << "no FindObject server on find_object";
  FeedbackLog fb;
  // g0 (the world's) in odom: the server transforms it into map.
  const ros::WallTime start = ros::WallTime::now();
  client.sendGoal(goal("golf cart", "odom", -3.0, 77.5), Client::SimpleDoneCallback(),
                  Client::SimpleActiveCallback(),
                  [&](const wildos_msgs::FindObjectFeedbackConstPtr& f) { fb.add(f); });
  ASSERT_TRUE(spinUntil([&] { return done(client); }, 400.0)) << "no result in 400 s";
  const double wall = (ros::WallTime::now() - start).toSec();
  ASSERT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  const FindObjectResult r = *client.getResult();
  std::printf("result %u '%s': final (%.1f, %.1f), estimate (%.1f, %.1f) spread %.2f m, path %.1f m; %zu feedback "
              "messages in %.1f s of wall time\n", r.outcome, r.reason.c_str(), r.final_pose.pose.position.x,
              r.final_pose.pose.position.y, r.estimate.pose.position.x, r.estimate.pose.position.y,
              r.estimate_spread, r.path_length, fb.all.size(), wall);
  EXPECT_EQ(r.outcome, FindObjectResult::REACHED) << r.reason;
  // The estimate is the cart's and the robot stands by it.
  ASSERT_TRUE(r.has_estimate);
  EXPECT_LT(dist(r.estimate.pose.position.x, r.estimate.pose.position.y, object_x, object_y), 2.5);
  EXPECT_LE(dist(r.final_pose.pose.position.x, r.final_pose.pose.position.y, r.estimate.pose.position.x,
                 r.estimate.pose.position.y),
            3.0 + 0.5);  // reach distance, plus a TF tick of driving
  EXPECT_EQ(r.final_pose.header.frame_id, "map");
  EXPECT_GT(r.path_length, 55.0);  // 70 m to the cart, less the reach distance and the start
  EXPECT_LT(r.path_length, 200.0);
  EXPECT_GE(r.estimate_spread, 0.0);
  // Feedback: at least 1 Hz of wall time, through the phases, its clocks running forward.
  ASSERT_FALSE(fb.all.empty());
  EXPECT_GE(static_cast<double>(fb.all.size()), wall * 1.0 - 2.0) << fb.all.size() << " in " << wall << " s";
  EXPECT_TRUE(fb.phases.count(FindObjectFeedback::EXPLORING)) << "never explored toward g0";
  EXPECT_TRUE(fb.phases.count(FindObjectFeedback::APPROACHING_ESTIMATE) ||
              fb.phases.count(FindObjectFeedback::APPROACHING_LIDAR_FIX))
      << "never approached an estimate";
  EXPECT_GT(fb.all.back().elapsed, fb.all.front().elapsed);
  EXPECT_GT(fb.all.back().distance_travelled, fb.all.front().distance_travelled);
  bool some_frontier = false, some_estimate = false;
  for (const FindObjectFeedback& f : fb.all) {
    some_frontier |= f.has_frontier;
    some_estimate |= f.has_estimate;
  }
  EXPECT_TRUE(some_frontier);
  EXPECT_TRUE(some_estimate);
  // Reached: the robot stops there (the planner holds).
  const size_t n = watch.statuses.size();
  ASSERT_TRUE(spinUntil([&] { return watch.statuses.size() >= n + 3; }, 60.0));
  EXPECT_EQ(watch.statuses.back().status, "holding");
}

TEST(FindObjectAction, ASecondGoalPreemptsAndCancelHolds) {
  Watch watch;
  Client first("find_object", false), second("find_object", false);
  ASSERT_TRUE(connect(first) && connect(second));
  ASSERT_TRUE(spinUntil([&] { return !watch.odom.empty(); }, 60.0));
  first.sendGoal(goal("golf cart", "map", -3.0, 77.5));
  auto planning_to = [&](double x, double y, size_t from) {
    for (size_t k = from; k < watch.statuses.size(); ++k)
      if (watch.statuses[k].goal_source == "g0" && dist(watch.statuses[k].goal.x, watch.statuses[k].goal.y, x, y) < 3.0)
        return true;
    return false;
  };
  ASSERT_TRUE(spinUntil([&] { return first.getState() == actionlib::SimpleClientGoalState::ACTIVE; }, 60.0));
  ASSERT_TRUE(spinUntil([&] { return planning_to(-3.0, 77.5, 0); }, 120.0)) << "the planner never planned to g0";
  // Drive a little, then replace the goal: the orange flag, its g0 (24, 22) given in base_link.
  const double t0 = ros::Time::now().toSec();
  ASSERT_TRUE(spinUntil([&] { return ros::Time::now().toSec() > t0 + 10.0; }, 120.0));
  const nav_msgs::Odometry o = watch.last_odom;
  const double yaw = 2.0 * std::atan2(o.pose.pose.orientation.z, o.pose.pose.orientation.w);
  const double dx = 24.0 - o.pose.pose.position.x, dy = 22.0 - o.pose.pose.position.y;
  const size_t before = watch.statuses.size();
  wildos_msgs::FindObjectGoal flag = goal("orange flag", "base_link", std::cos(yaw) * dx + std::sin(yaw) * dy,
                                         -std::sin(yaw) * dx + std::cos(yaw) * dy);
  flag.prior_goal.header.stamp = o.header.stamp;  // base_link where the robot was then: TF at that stamp
  second.sendGoal(flag);
  ASSERT_TRUE(spinUntil([&] { return done(first); }, 60.0));
  EXPECT_EQ(first.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  ASSERT_TRUE(first.getResult());
  EXPECT_EQ(first.getResult()->outcome, FindObjectResult::PREEMPTED);
  EXPECT_EQ(first.getResult()->reason, "replaced by a new goal");
  // Within 3 m: the planner's goal is g0 itself (the planner's goal_radius joins nearby nodes).
  ASSERT_TRUE(spinUntil([&] { return planning_to(24.0, 22.0, before); }, 120.0))
      << "the planner's goal never changed to the second goal's g0";
  EXPECT_EQ(second.getState(), actionlib::SimpleClientGoalState::ACTIVE);
  for (size_t k = before; k < watch.statuses.size(); ++k)
    EXPECT_NE(watch.statuses[k].status, "holding") << "a replaced goal stops the robot in between";
  // The robot heads for the new target: it closes in on (24, 22) over 8 s of mission time
  // (the flag is ~25 m away: not yet reached).
  const double d0 = dist(watch.last_odom.pose.pose.position.x, watch.last_odom.pose.pose.position.y, 24.0, 22.0);
  const double t1 = ros::Time::now().toSec();
  ASSERT_TRUE(spinUntil([&] { return ros::Time::now().toSec() > t1 + 8.0; }, 120.0));
  EXPECT_LT(dist(watch.last_odom.pose.pose.position.x, watch.last_odom.pose.pose.position.y, 24.0, 22.0), d0 - 2.0);
  ASSERT_EQ(second.getState(), actionlib::SimpleClientGoalState::ACTIVE) << second.getState().getText();

  // Cancel: the result says so, and from the next planning cycle on the planner holds.
  second.cancelGoal();
  ASSERT_TRUE(spinUntil([&] { return done(second); }, 60.0));
  EXPECT_EQ(second.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  ASSERT_TRUE(second.getResult());
  EXPECT_EQ(second.getResult()->outcome, FindObjectResult::PREEMPTED);
  EXPECT_EQ(second.getResult()->reason, "cancelled");
  const size_t at_cancel = watch.statuses.size();
  // One status may have been planned before the hold arrived (in flight): the second must hold.
  ASSERT_TRUE(spinUntil([&] { return watch.statuses.size() >= at_cancel + 12; }, 120.0));
  for (size_t k = at_cancel + 1; k < watch.statuses.size(); ++k) {
    const wildos_msgs::PlannerStatus& s = watch.statuses[k];
    ASSERT_EQ(s.status, "holding") << "status " << k - at_cancel << " after the cancel";
    const uint64_t stamp = s.header.stamp.toNSec();
    spinUntil([&] { return watch.local_goals.count(stamp) && watch.path_sizes.count(stamp); }, 5.0);
    ASSERT_TRUE(watch.local_goals.count(stamp) && watch.path_sizes.count(stamp));
    EXPECT_EQ(watch.path_sizes[stamp], 0u);
    // The local goal is where the robot stands (its odometry at the graph's stamp).
    auto at = watch.odom.lower_bound(stamp);
    ASSERT_NE(at, watch.odom.end());
    const geometry_msgs::PoseStamped& lg = watch.local_goals[stamp];
    EXPECT_LT(dist(lg.pose.position.x, lg.pose.position.y, at->second.pose.pose.position.x,
                   at->second.pose.pose.position.y),
              0.3)
        << "status " << k - at_cancel << " after the cancel";
  }
  // And the robot stops: at most a braking distance more.
  const nav_msgs::Odometry stopped = watch.last_odom;
  const double t2 = ros::Time::now().toSec();
  ASSERT_TRUE(spinUntil([&] { return ros::Time::now().toSec() > t2 + 5.0; }, 60.0));
  EXPECT_LT(dist(watch.last_odom.pose.pose.position.x, watch.last_odom.pose.pose.position.y,
                 stopped.pose.pose.position.x, stopped.pose.pose.position.y),
            0.5);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_action_find_object");
  ros::NodeHandle nh;  // the node lives through the tests (their clients come and go)
  return RUN_ALL_TESTS();
}
