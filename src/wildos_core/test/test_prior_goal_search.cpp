// PriorGoalSearch: the rings cover the disc around g0; a robot that drives to each
// waypoint given visits them all, nearest first, and the search then ends; waypoints
// it cannot approach are given up after the timeout or at once when told; passing
// near a pending waypoint visits it; a new g0 starts afresh; bad parameters throw.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "wildos_core/planning/prior_goal_search.h"

using namespace wildos;

namespace {

const Eigen::Vector2d kG0(100.0, -40.0);

double nearestDistance(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : points) best = std::min(best, (q - p).norm());
  return best;
}

// Drives the robot straight at each waypoint the search gives, 1 m per second.
// Returns the waypoints in the order they were given.
std::vector<Eigen::Vector2d> driveThrough(PriorGoalSearch& search, Eigen::Vector2d robot) {
  std::vector<Eigen::Vector2d> order;
  double t = 0.0;
  for (int step = 0; step < 100000; ++step, t += 1.0) {
    const auto w = search.update(robot, t);
    if (!w) break;
    if (order.empty() || !order.back().isApprox(*w)) order.push_back(*w);
    const Eigen::Vector2d to = *w - robot;
    robot += to.norm() <= 1.0 ? to : to.normalized();
  }
  return order;
}

}  // namespace

TEST(PriorGoalSearch, RingsCoverTheDiscAroundG0) {
  for (const double spacing : {5.0, 10.0, 12.0}) {
    PriorGoalSearchParams p;
    p.spacing = spacing;
    const std::vector<Eigen::Vector2d> w = searchRings(kG0, p);
    EXPECT_TRUE(w.front().isApprox(kG0));
    double worst = 0.0;
    for (double x = -p.search_radius; x <= p.search_radius; x += 0.5) {
      for (double y = -p.search_radius; y <= p.search_radius; y += 0.5) {
        if (std::hypot(x, y) > p.search_radius) continue;
        worst = std::max(worst, nearestDistance(w, kG0 + Eigen::Vector2d(x, y)));
      }
    }
    EXPECT_LE(worst, 0.72 * spacing) << "spacing " << spacing;
    for (const Eigen::Vector2d& q : w) EXPECT_LE((q - kG0).norm(), p.search_radius + 1e-9);
    // Not wastefully dense: neighbours on the outer ring are close to `spacing` apart.
    EXPECT_GE((w[w.size() - 1] - w[w.size() - 2]).norm(), 0.8 * spacing);
  }
  PriorGoalSearchParams defaults;  // 25 m, 10 m: g0, rings of 6, 11 and 16
  EXPECT_EQ(searchRings(kG0, defaults).size(), 1u + 6u + 11u + 16u);
}

TEST(PriorGoalSearch, ARobotDrivingToEachWaypointVisitsAllNearestFirstThenTheSearchEnds) {
  PriorGoalSearch search;
  EXPECT_FALSE(search.update(kG0, 0.0));  // not started
  search.start(kG0);
  const size_t n = search.pending().size();
  const Eigen::Vector2d robot = kG0 + Eigen::Vector2d(0.3, 0.0);  // at g0: g0 is visited at once
  const auto first = search.update(robot, 0.0);
  ASSERT_TRUE(first);
  EXPECT_EQ(search.visited(), 1u);
  EXPECT_NEAR(nearestDistance(search.pending(), robot), (*first - robot).norm(), 1e-9);

  const std::vector<Eigen::Vector2d> order = driveThrough(search, robot);
  EXPECT_TRUE(search.pending().empty());
  EXPECT_EQ(search.visited(), n);
  EXPECT_EQ(search.givenUp(), 0u);
  EXPECT_LE(order.size(), n - 1);  // some are visited in passing
  EXPECT_FALSE(search.update(robot, 1e6));
}

TEST(PriorGoalSearch, AWaypointTheRobotCannotApproachIsGivenUpAfterTheTimeout) {
  PriorGoalSearchParams p;
  p.waypoint_timeout = 30.0;
  PriorGoalSearch search(p);
  search.start(kG0);
  const Eigen::Vector2d robot = kG0 + Eigen::Vector2d(0.0, 5.0);
  const auto w0 = search.update(robot, 0.0);
  ASSERT_TRUE(w0);
  EXPECT_TRUE(search.update(robot, 29.0)->isApprox(*w0));  // no progress yet, not timed out
  const auto w1 = search.update(robot, 31.0);
  ASSERT_TRUE(w1);
  EXPECT_FALSE(w1->isApprox(*w0));
  EXPECT_EQ(search.givenUp(), 1u);
  // Progress restarts the clock: 0.5 m closer is not enough, 1.5 m is.
  const Eigen::Vector2d toward = (*w1 - robot).normalized();
  EXPECT_TRUE(search.update(robot + 0.5 * toward, 60.0)->isApprox(*w1));
  EXPECT_TRUE(search.update(robot + 1.5 * toward, 61.0)->isApprox(*w1));
  EXPECT_TRUE(search.update(robot + 1.5 * toward, 90.0)->isApprox(*w1));
  EXPECT_FALSE(search.update(robot + 1.5 * toward, 92.0)->isApprox(*w1));
}

TEST(PriorGoalSearch, GivingUpAtOnceMovesOnAndEmptiesTheSearch) {
  PriorGoalSearch search;
  search.start(kG0);
  const size_t n = search.pending().size();
  const Eigen::Vector2d robot = kG0 + Eigen::Vector2d(50.0, 0.0);  // outside every ring
  for (size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(search.update(robot, 0.0)) << i;
    search.giveUpCurrent();
  }
  EXPECT_EQ(search.givenUp(), n);
  EXPECT_FALSE(search.update(robot, 0.0));
  search.giveUpCurrent();  // nothing current: no effect
  EXPECT_EQ(search.givenUp(), n);
}

TEST(PriorGoalSearch, PassingNearAPendingWaypointVisitsIt) {
  PriorGoalSearch search;
  search.start(kG0);
  const auto w = search.update(kG0, 0.0);
  ASSERT_TRUE(w);
  const Eigen::Vector2d other = search.pending().back();
  ASSERT_FALSE(other.isApprox(*w));
  const size_t before = search.pending().size();
  EXPECT_TRUE(search.update(other + Eigen::Vector2d(1.0, 1.0), 1.0)->isApprox(*w));  // still current
  EXPECT_EQ(search.pending().size(), before - 1);
  EXPECT_GT(nearestDistance(search.pending(), other), 1.0);
}

TEST(PriorGoalSearch, StartingAgainLaysNewRingsAndStopEndsIt) {
  PriorGoalSearch search;
  search.start(kG0);
  search.update(kG0, 0.0);
  ASSERT_GT(search.visited(), 0u);
  const Eigen::Vector2d g1(-20.0, 7.0);
  search.start(g1);
  EXPECT_EQ(search.visited(), 0u);
  EXPECT_TRUE(search.centre().isApprox(g1));
  EXPECT_LE(nearestDistance(search.pending(), g1), 1e-9);
  search.stop();
  EXPECT_FALSE(search.active());
  EXPECT_FALSE(search.update(g1, 0.0));
}

TEST(PriorGoalSearch, RejectsBadParameters) {
  auto with = [](auto set) {
    PriorGoalSearchParams p;
    set(p);
    return p;
  };
  EXPECT_THROW(PriorGoalSearch(with([](auto& p) { p.search_radius = 0.0; })), std::invalid_argument);
  EXPECT_THROW(PriorGoalSearch(with([](auto& p) { p.spacing = -1.0; })), std::invalid_argument);
  EXPECT_THROW(PriorGoalSearch(with([](auto& p) { p.spacing = NAN; })), std::invalid_argument);
  EXPECT_THROW(PriorGoalSearch(with([](auto& p) { p.reach_radius = -1.0; })), std::invalid_argument);
  EXPECT_THROW(PriorGoalSearch(with([](auto& p) { p.waypoint_timeout = INFINITY; })), std::invalid_argument);
  EXPECT_NO_THROW(PriorGoalSearch(with([](auto& p) { p.reach_radius = 0.0; })));
}
