#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/planning/goal_supervisor.h"

using namespace wildos;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const Eigen::Vector2d kG0(30.0, 0.0);
}  // namespace

TEST(GoalSupervisor, AnEstimateReplacesG0AndItsWithdrawalBringsG0Back) {
  GoalSupervisor s;
  EXPECT_EQ(s.goal().kind, GoalKind::kNone);
  s.setPrior(kG0);
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  EXPECT_EQ(s.goal().source, "g0");
  ASSERT_TRUE(s.setEstimate({20.0, 5.0}, "triangulation"));
  EXPECT_EQ(s.goal().kind, GoalKind::kEstimate);
  EXPECT_EQ(s.goal().source, "triangulation");
  EXPECT_EQ(s.goal().mode, GoalMode::kReach);
  s.withdrawEstimate();
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  EXPECT_TRUE(s.goal().position.isApprox(kG0));
}

TEST(GoalSupervisor, GivesUpAnEstimateWithoutProgressAndIgnoresItsRegionAfterwards) {
  GoalSupervisorParams p;
  p.progress_timeout = 30.0;
  GoalSupervisor s(p);
  s.setPrior(kG0);
  s.setEstimate({20.0, 5.0}, "triangulation");
  const Eigen::Vector2d stuck(5.0, 0.0);
  // The robot stands still and the plan's cost stays: given up after 30 s, once.
  for (double t = 0.0; t < 29.5; t += 1.0)
    EXPECT_EQ(s.update(stuck, t, PlanStatus::kApproximateSolution, 100.0), "") << t;
  const std::string why = s.update(stuck, 30.0, PlanStatus::kApproximateSolution, 100.0);
  EXPECT_NE(why.find("no progress"), std::string::npos) << why;
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  ASSERT_EQ(s.rejected().size(), 1u);
  // The triangulation publishes it again (or nearly): ignored; elsewhere: taken.
  EXPECT_FALSE(s.setEstimate({21.0, 6.0}, "triangulation"));
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  EXPECT_TRUE(s.setEstimate({40.0, 20.0}, "lidar"));
  EXPECT_EQ(s.goal().source, "lidar");
}

TEST(GoalSupervisor, ADetourWhoseCostFallsIsProgressThoughTheDistanceGrows) {
  GoalSupervisor s;
  s.setEstimate({0.0, 20.0}, "triangulation");
  // Driving away from the estimate (round a fence) while the plan's cost falls.
  for (int k = 0; k <= 90; ++k) {
    const Eigen::Vector2d robot(0.5 * k, 0.0);
    EXPECT_EQ(s.update(robot, k, PlanStatus::kExactSolution, 200.0 - 2.0 * k), "") << k;
  }
  EXPECT_EQ(s.goal().kind, GoalKind::kEstimate);
}

TEST(GoalSupervisor, GivesUpAnEstimateTheRobotStandsAtWithoutSuccess) {
  GoalSupervisorParams p;
  p.dwell_timeout = 15.0;
  GoalSupervisor s(p);
  s.setPrior(kG0);
  const Eigen::Vector2d car(10.0, 0.0);
  s.setEstimate(car, "lidar");
  EXPECT_EQ(s.update({8.5, 0.0}, 0.0, PlanStatus::kExactSolution, 1.5), "");
  EXPECT_EQ(s.update({9.6, 0.0}, 1.0, PlanStatus::kGoalReached, 0.0), "");
  EXPECT_EQ(s.update({9.6, 0.0}, 14.0, PlanStatus::kGoalReached, 0.0), "");
  const std::string why = s.update({9.6, 0.0}, 16.5, PlanStatus::kGoalReached, 0.0);
  EXPECT_NE(why.find("stood at it"), std::string::npos) << why;
  EXPECT_TRUE(s.isRejected(car));
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
}

TEST(GoalSupervisor, G0ReachedWithoutTheObjectStartsTheSearchAroundIt) {
  GoalSupervisor s;
  s.setPrior(kG0);
  EXPECT_EQ(s.update({0.0, 0.0}, 0.0, PlanStatus::kApproximateSolution, 80.0), "");
  const std::string why = s.update(kG0, 60.0, PlanStatus::kGoalReached, 0.0);
  EXPECT_NE(why.find("exploring the frontiers around it"), std::string::npos) << why;
  EXPECT_EQ(s.goal().kind, GoalKind::kPriorSearch);
  EXPECT_EQ(s.goal().mode, GoalMode::kSearchAround);
  EXPECT_TRUE(s.goal().position.isApprox(kG0));
  // No frontier left: the search ends, g0 again.
  EXPECT_NE(s.update(kG0, 200.0, PlanStatus::kExhausted, kInf).find("exhausted"), std::string::npos);
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  // An estimate still wins over the search.
  s.setPrior({-30.0, 0.0});  // a new g0 ends it
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
}

TEST(GoalSupervisor, G0OutOfReachStartsTheSearchOnlyFromNearIt) {
  GoalSupervisor s;
  s.setPrior(kG0);
  EXPECT_EQ(s.update({-40.0, 0.0}, 0.0, PlanStatus::kNoSolution, kInf), "");
  EXPECT_EQ(s.goal().kind, GoalKind::kPrior);
  EXPECT_NE(s.update({20.0, 0.0}, 1.0, PlanStatus::kNoSolution, kInf), "");
  EXPECT_EQ(s.goal().kind, GoalKind::kPriorSearch);
}

TEST(GoalSupervisor, RefusesNonFiniteInputAndParameters) {
  GoalSupervisor s;
  EXPECT_THROW(s.setPrior({NAN, 0.0}), std::invalid_argument);
  EXPECT_THROW(s.setEstimate({0.0, INFINITY}, "triangulation"), std::invalid_argument);
  EXPECT_EQ(s.goal().kind, GoalKind::kNone);
  EXPECT_EQ(s.update({NAN, 0.0}, 0.0, PlanStatus::kNoStart, kInf), "");
  GoalSupervisorParams bad;
  bad.dwell_timeout = -1.0;
  EXPECT_THROW(GoalSupervisor{bad}, std::invalid_argument);
}
