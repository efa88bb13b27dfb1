#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/planning/search_supervisor.h"

using namespace wildos;

namespace {

PlannerReport report(double stamp, const std::string& status, const std::string& source, Eigen::Vector2d goal) {
  PlannerReport r;
  r.stamp = stamp;
  r.status = status;
  r.goal_source = source;
  r.goal = goal;
  return r;
}

// A search started at t = 100 s with the robot at the origin.
SearchSupervisor started(const SearchSupervisorParams& p = {}, double reach = 0.0, double limit = 0.0) {
  SearchSupervisor s(p);
  s.onRobot(99.0, {0.0, 0.0});
  s.start(100.0, reach, limit);
  return s;
}

}  // namespace

TEST(SearchSupervisor, PhaseFollowsThePlannersGoalSourceAndTheEstimatesSource) {
  SearchSupervisor s = started();
  EXPECT_EQ(s.phase(), SearchPhase::kExploring);  // no plan yet
  s.onPlanner(report(101.0, "exact_solution", "g0", {0.0, 80.0}));
  EXPECT_EQ(s.phase(), SearchPhase::kExploring);
  s.onEstimateSource("triangulation");
  s.onPlanner(report(102.0, "exact_solution", "estimate", {10.0, 70.0}));
  EXPECT_EQ(s.phase(), SearchPhase::kApproachingEstimate);
  s.onEstimateSource("lidar");
  EXPECT_EQ(s.phase(), SearchPhase::kApproachingLidarFix);
  s.onEstimateSource("none");  // withdrawn: the planner goes back to g0, then searches around it
  s.onPlanner(report(103.0, "exact_solution", "g0_search", {0.0, 80.0}));
  EXPECT_EQ(s.phase(), SearchPhase::kSearchingAroundG0);
  EXPECT_STREQ(toString(s.phase()), "searching_around_g0");
}

TEST(SearchSupervisor, ReachedOnlyNearAnEstimateTheRobotPlansTo) {
  SearchSupervisor s = started({}, 2.5);
  EXPECT_DOUBLE_EQ(s.reachDistance(), 2.5);
  // Standing at g0 is not reaching the object.
  s.onPlanner(report(101.0, "goal_reached", "g0", {0.0, 1.0}));
  EXPECT_EQ(s.update(101.0), SearchOutcome::kRunning);
  // An estimate 3 m away: not yet; 2 m away: reached, and the verdict stays.
  s.onPlanner(report(102.0, "exact_solution", "estimate", {0.0, 3.0}));
  EXPECT_EQ(s.update(102.0), SearchOutcome::kRunning);
  s.onRobot(103.0, {0.0, 1.0});
  EXPECT_EQ(s.update(103.0), SearchOutcome::kReached);
  EXPECT_FALSE(s.active());
  EXPECT_NE(s.reason().find("2.0 m"), std::string::npos) << s.reason();
  s.onRobot(104.0, {0.0, 50.0});
  EXPECT_EQ(s.update(200.0), SearchOutcome::kReached);
  EXPECT_DOUBLE_EQ(s.distanceTravelled(), 1.0);  // counted while active only
}

TEST(SearchSupervisor, ReportsOfTheGoalBeforeAreIgnored) {
  SearchSupervisor s = started();
  // The last goal's estimate, planned on a graph stamped before this goal began.
  s.onPlanner(report(99.5, "exact_solution", "estimate", {0.0, 0.5}));
  EXPECT_FALSE(s.planner().has_value());
  EXPECT_EQ(s.update(100.5), SearchOutcome::kRunning);
}

TEST(SearchSupervisor, TimeLimit) {
  SearchSupervisor s = started({}, 0.0, 30.0);
  for (double t = 100.0; t < 130.0; t += 1.0) {
    s.onRobot(t, {t - 100.0, 0.0});  // moving: never stuck
    s.onPlanner(report(t, "exact_solution", "g0", {100.0, 0.0}));
    ASSERT_EQ(s.update(t), SearchOutcome::kRunning) << t;
  }
  EXPECT_EQ(s.update(130.0), SearchOutcome::kTimeLimit);
  EXPECT_NEAR(s.distanceTravelled(), 29.0, 1e-9);
  EXPECT_NEAR(s.elapsed(130.0), 30.0, 1e-9);
}

TEST(SearchSupervisor, StuckWhenTheRobotDoesNotMoveForTheTimeout) {
  SearchSupervisorParams p;
  p.stuck_timeout = 20.0;
  p.stuck_distance = 1.0;
  SearchSupervisor s = started(p);
  // Jitter of 0.4 m is no progress; 1 m is.
  for (double t = 100.0; t < 110.0; t += 1.0) {
    s.onRobot(t, {std::fmod(t, 2.0) * 0.4, 0.0});
    s.onPlanner(report(t, "approximate_solution", "g0", {100.0, 0.0}));
    ASSERT_EQ(s.update(t), SearchOutcome::kRunning);
  }
  s.onRobot(110.0, {1.5, 0.0});  // progress at 110 s: the watch restarts
  for (double t = 111.0; t < 130.0; t += 1.0) {
    s.onRobot(t, {1.5, 0.3});
    s.onPlanner(report(t, "approximate_solution", "g0", {100.0, 0.0}));
    ASSERT_EQ(s.update(t), SearchOutcome::kRunning) << t;
  }
  s.onPlanner(report(130.0, "approximate_solution", "g0", {100.0, 0.0}));
  EXPECT_EQ(s.update(130.0), SearchOutcome::kStuck);
  EXPECT_NE(s.reason().find("not moved"), std::string::npos);
}

TEST(SearchSupervisor, NotFoundWhenThePlannerStaysExhaustedWithoutAnEstimate) {
  SearchSupervisorParams p;
  p.not_found_timeout = 5.0;
  SearchSupervisor s = started(p);
  // A cycle of "exhausted" while the graph grows is not the end.
  s.onPlanner(report(101.0, "exhausted", "g0_search", {0.0, 80.0}));
  s.onPlanner(report(102.0, "exact_solution", "g0_search", {0.0, 80.0}));
  for (double t = 103.0; t < 108.0; t += 1.0) {
    s.onRobot(t, {0.0, t});
    s.onPlanner(report(t, "exhausted", "g0_search", {0.0, 80.0}));
    ASSERT_EQ(s.update(t), SearchOutcome::kRunning) << t;
  }
  s.onPlanner(report(108.0, "exhausted", "g0_search", {0.0, 80.0}));
  EXPECT_EQ(s.update(108.0), SearchOutcome::kNotFound);
}

TEST(SearchSupervisor, AbortedWithoutPlannerOrRobotPose) {
  SearchSupervisorParams p;
  p.planner_timeout = 10.0;
  SearchSupervisor quiet = started(p);
  quiet.onRobot(105.0, {2.0, 0.0});
  EXPECT_EQ(quiet.update(109.0), SearchOutcome::kRunning);
  EXPECT_EQ(quiet.update(110.0), SearchOutcome::kAborted);
  EXPECT_NE(quiet.reason().find("planner"), std::string::npos);

  SearchSupervisor blind(p);  // no pose ever
  blind.start(0.0, 0.0, 0.0);
  blind.onPlanner(report(10.0, "exact_solution", "g0", {5.0, 0.0}));
  EXPECT_EQ(blind.update(10.0), SearchOutcome::kAborted);
  EXPECT_NE(blind.reason().find("robot pose"), std::string::npos);
}

TEST(SearchSupervisor, ANewStartForgetsTheLastSearch) {
  SearchSupervisor s = started({}, 2.0, 50.0);
  s.onRobot(110.0, {0.0, 10.0});
  EXPECT_EQ(s.update(150.0), SearchOutcome::kTimeLimit);
  s.start(160.0, 0.0, 0.0);
  EXPECT_TRUE(s.active());
  EXPECT_EQ(s.update(161.0), SearchOutcome::kRunning);
  EXPECT_DOUBLE_EQ(s.distanceTravelled(), 0.0);
  EXPECT_DOUBLE_EQ(s.reachDistance(), SearchSupervisorParams{}.reach_distance);
  EXPECT_TRUE(s.reason().empty());
  // Stopped (cancelled): no verdict, whatever happens.
  s.stop();
  EXPECT_EQ(s.update(10000.0), SearchOutcome::kRunning);
}

TEST(SearchSupervisor, RefusesBadParametersAndIgnoresNonFiniteInput) {
  SearchSupervisorParams p;
  p.stuck_timeout = 0.0;
  EXPECT_THROW(SearchSupervisor{p}, std::invalid_argument);
  p = {};
  p.reach_distance = NAN;
  EXPECT_THROW(SearchSupervisor{p}, std::invalid_argument);
  SearchSupervisor s;
  EXPECT_THROW(s.start(0.0, NAN, 0.0), std::invalid_argument);
  s.start(0.0, 0.0, 0.0);
  EXPECT_FALSE(s.onRobot(1.0, {NAN, 0.0}));
  EXPECT_FALSE(s.robot().has_value());
  s.onPlanner(report(1.0, "exact_solution", "estimate", {INFINITY, 0.0}));
  EXPECT_FALSE(s.planner().has_value());
}
