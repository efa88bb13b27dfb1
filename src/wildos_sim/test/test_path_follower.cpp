#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_sim/planning/path_follower.h"

using wildos::Pose2D;
using wildos_sim::PathFollower;
using wildos_sim::PathFollowerConfig;
using wildos_sim::Unicycle;
using wildos_sim::UnicycleLimits;
using wildos_sim::VelocityCommand;

namespace {

// Poses every 0.1 m along the polyline, heading along each leg.
std::vector<Pose2D> polyline(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<Pose2D> path;
  for (size_t k = 1; k < corners.size(); ++k) {
    const Eigen::Vector2d d = corners[k] - corners[k - 1];
    const double yaw = std::atan2(d.y(), d.x());
    const int n = static_cast<int>(std::ceil(d.norm() / 0.1));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = corners[k - 1] + d * (static_cast<double>(i) / n);
      path.push_back({p.x(), p.y(), yaw});
    }
  }
  const Eigen::Vector2d d = corners.back() - corners[corners.size() - 2];
  path.push_back({corners.back().x(), corners.back().y(), std::atan2(d.y(), d.x())});
  return path;
}

double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& corners) {
  double best = 1e18;
  for (size_t k = 1; k < corners.size(); ++k) {
    const Eigen::Vector2d ab = corners[k] - corners[k - 1];
    const double t = std::clamp((p - corners[k - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (corners[k - 1] + t * ab)).norm());
  }
  return best;
}

struct Drive {
  bool done = false;
  double time = 0.0;
  std::vector<Pose2D> poses;
  std::vector<VelocityCommand> commands;
};

// Closed loop: follower -> unicycle at 20 Hz.
Drive follow(PathFollower& follower, Unicycle& robot, double max_time) {
  Drive run;
  const double dt = 0.05;
  for (; run.time < max_time; run.time += dt) {
    const VelocityCommand cmd = follower.compute(robot.pose());
    if (follower.done()) {
      run.done = true;
      break;
    }
    run.commands.push_back(cmd);
    robot.step(cmd.v, cmd.omega, dt);
    run.poses.push_back(robot.pose());
  }
  return run;
}

void expectWithinLimits(const Drive& run, const UnicycleLimits& limits) {
  for (const VelocityCommand& c : run.commands) {
    EXPECT_LE(c.v, limits.max_forward_speed + 1e-12);
    EXPECT_GE(c.v, -limits.max_reverse_speed - 1e-12);
    EXPECT_LE(std::abs(c.omega), limits.max_angular_speed + 1e-12);
  }
}

}  // namespace

TEST(PathFollower, FollowsAStraightPathToItsEnd) {
  const UnicycleLimits limits;
  const PathFollowerConfig config;
  PathFollower follower(limits, config);
  Unicycle robot(limits);
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  follower.setPath({{0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}});
  ASSERT_FALSE(follower.done());
  const Drive run = follow(follower, robot, 30.0);
  ASSERT_TRUE(run.done);
  expectWithinLimits(run, limits);
  EXPECT_LT(std::hypot(robot.pose().x - 10.0, robot.pose().y), config.goal_tolerance);
  double top = 0.0;
  for (const Pose2D& p : run.poses) EXPECT_LT(std::abs(p.y), 1e-9);
  for (const VelocityCommand& c : run.commands) top = std::max(top, c.v);
  EXPECT_NEAR(top, limits.max_forward_speed, 1e-9);
  // 10 m at up to 1 m/s with ramps at both ends.
  EXPECT_LT(run.time, 13.0);
  // Stopped: the follower returns zero once done.
  const VelocityCommand after = follower.compute(robot.pose());
  EXPECT_EQ(after.v, 0.0);
  EXPECT_EQ(after.omega, 0.0);
}

TEST(PathFollower, FollowsAnLShapedPathToItsEnd) {
  const UnicycleLimits limits;
  const PathFollowerConfig config;
  PathFollower follower(limits, config);
  Unicycle robot(limits);
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  const std::vector<Eigen::Vector2d> corners{{0.0, 0.0}, {6.0, 0.0}, {6.0, 6.0}};
  follower.setPath(polyline(corners));
  const Drive run = follow(follower, robot, 40.0);
  ASSERT_TRUE(run.done);
  expectWithinLimits(run, limits);
  EXPECT_LT(std::hypot(robot.pose().x - 6.0, robot.pose().y - 6.0), config.goal_tolerance);
  double worst = 0.0;
  for (const Pose2D& p : run.poses)
    worst = std::max(worst, distanceToPolyline({p.x, p.y}, corners));
  // Pure pursuit cuts the corner, by well under the lookahead.
  EXPECT_LT(worst, 0.45);
  EXPECT_NEAR(robot.pose().yaw, M_PI / 2, 0.3);
}

TEST(PathFollower, TurnsInPlaceWhenThePathIsBehind) {
  const UnicycleLimits limits;
  PathFollower follower(limits);
  Unicycle robot(limits);
  robot.reset(Pose2D{0.0, 0.0, M_PI});
  follower.setPath(polyline({{0.0, 0.0}, {5.0, 0.0}}));
  const VelocityCommand first = follower.compute(robot.pose());
  EXPECT_TRUE(follower.rotating());
  EXPECT_EQ(first.v, 0.0);
  EXPECT_NEAR(std::abs(first.omega), limits.max_angular_speed, 1e-9);
  const Drive run = follow(follower, robot, 30.0);
  ASSERT_TRUE(run.done);
  // It turned on the spot before driving off.
  for (const Pose2D& p : run.poses) {
    if (std::abs(std::abs(p.yaw) - M_PI) < 2.0) {
      EXPECT_LT(std::hypot(p.x, p.y), 0.2);
    }
  }
  EXPECT_LT(std::hypot(robot.pose().x - 5.0, robot.pose().y), 0.15);
}

TEST(PathFollower, DrivesReverseStretchesBackwards) {
  const UnicycleLimits limits;
  PathFollower follower(limits);
  Unicycle robot(limits);
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  // Forward to x = 3, then back to x = 1 keeping the heading: a cusp at x = 3.
  std::vector<Pose2D> path;
  for (int i = 0; i <= 30; ++i) path.push_back({0.1 * i, 0.0, 0.0});
  for (int i = 29; i >= 10; --i) path.push_back({0.1 * i, 0.0, 0.0});
  follower.setPath(path);
  const Drive run = follow(follower, robot, 40.0);
  ASSERT_TRUE(run.done);
  expectWithinLimits(run, limits);
  double furthest = 0.0, slowest = 0.0;
  for (const Pose2D& p : run.poses) furthest = std::max(furthest, p.x);
  for (const VelocityCommand& c : run.commands) slowest = std::min(slowest, c.v);
  EXPECT_GT(furthest, 2.85);
  EXPECT_NEAR(slowest, -limits.max_reverse_speed, 1e-9);
  EXPECT_LT(std::abs(robot.pose().x - 1.0), 0.15);
  EXPECT_LT(std::abs(robot.pose().yaw), 0.05);  // it never turned around
}

TEST(PathFollower, SlowsDownTowardTheEnd) {
  const UnicycleLimits limits;
  const PathFollowerConfig config;
  PathFollower follower(limits, config);
  Unicycle robot(limits);
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  follower.setPath(polyline({{0.0, 0.0}, {6.0, 0.0}}));
  const Drive run = follow(follower, robot, 30.0);
  ASSERT_TRUE(run.done);
  for (size_t i = 0; i < run.commands.size(); ++i) {
    const double remaining = 6.0 - (i == 0 ? 0.0 : run.poses[i - 1].x);
    if (remaining < config.slowdown_distance) {
      EXPECT_LE(run.commands[i].v,
                std::max(config.min_speed, remaining / config.slowdown_distance) + 1e-9);
    }
  }
}

TEST(PathFollower, AnEmptyOrOnePosePathIsDone) {
  PathFollower follower;
  EXPECT_TRUE(follower.done());
  follower.setPath({{1.0, 2.0, 0.0}});
  EXPECT_TRUE(follower.done());
  EXPECT_FALSE(follower.hasPath());
  const VelocityCommand c = follower.compute(Pose2D{0.0, 0.0, 0.0});
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.omega, 0.0);
}
