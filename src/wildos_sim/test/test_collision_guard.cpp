#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_sim/planning/collision_guard.h"

using wildos::CellState;
using wildos::LocalMap;
using wildos::Pose2D;
using wildos_sim::CollisionGuard;
using wildos_sim::Footprint;
using wildos_sim::Unicycle;
using wildos_sim::VelocityCommand;

namespace {

constexpr double kDt = 0.05;

// A 20 m x 20 m map at 0.1 m centred on the origin; fill(x, y) gives the
// traversability at each cell centre (0: obstacle, negative: unknown).
LocalMap makeMap(const std::function<float(double, double)>& fill) {
  const int n = 200;
  const Pose2D origin{-10.0, -10.0, 0.0};
  std::vector<float> t(static_cast<size_t>(n) * n);
  const LocalMap frame(n, n, 0.1, origin, std::vector<float>(t.size(), 1.0f), 0.5f);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const Eigen::Vector2d c = frame.cellCenter(ix, iy);
      t[static_cast<size_t>(iy) * n + ix] = fill(c.x(), c.y());
    }
  return LocalMap(n, n, 0.1, origin, std::move(t), 0.5f);
}

// The naive reference: dense points over the footprint, shrunk or grown by pad;
// true when any of them falls in an obstacle cell.
bool pointsOnObstacle(const LocalMap& map, const Pose2D& p, const Footprint& fp, double pad) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double hl = 0.5 * fp.length + pad, hw = 0.5 * fp.width + pad;
  for (double u = -hl; u <= hl + 1e-9; u += 0.01) {
    for (double v = -hw; v <= hw + 1e-9; v += 0.01) {
      int ix, iy;
      if (map.worldToCell({p.x + c * u - s * v, p.y + s * u + c * v}, ix, iy) &&
          map.state(ix, iy) == CellState::kObstacle)
        return true;
    }
  }
  return false;
}

Unicycle robotAt(const Pose2D& pose) {
  Unicycle robot;
  robot.reset(pose);
  return robot;
}

// Drives robot for `steps` steps, wishing `wish` through the guard; returns how many
// commands the guard refused. Fails the test at the first contact with an obstacle.
int driveGuarded(Unicycle& robot, const VelocityCommand& wish, const LocalMap& map, int steps) {
  const CollisionGuard guard(kDt);
  int refused = 0;
  for (int k = 0; k < steps; ++k) {
    const VelocityCommand cmd = guard.admit(robot, wish, map);
    refused += cmd.v != wish.v || cmd.omega != wish.omega;
    robot.step(cmd.v, cmd.omega, kDt);
    if (pointsOnObstacle(map, robot.pose(), robot.footprint(), 0.0)) {
      ADD_FAILURE() << "contact at step " << k << ", pose " << robot.pose().x << " "
                    << robot.pose().y << " " << robot.pose().yaw;
      break;
    }
  }
  return refused;
}

}  // namespace

TEST(CollisionGuard, FindsTheObstacleCellsTheNaiveReferenceFinds) {
  const LocalMap map = makeMap([](double x, double y) {
    return std::hypot(x - 1.0, y) < 0.6 || std::abs(y - 2.0) < 0.1 ? 0.0f : 1.0f;
  });
  const Footprint fp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1.0, 3.0), uy(-1.5, 3.0), uyaw(-M_PI, M_PI);
  int touching = 0, compared = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose2D p{ux(rng), uy(rng), uyaw(rng)};
    // Poses whose answer hangs on a sliver of overlap are left out: the dense
    // points cannot resolve it.
    const bool inner = pointsOnObstacle(map, p, fp, -0.015);
    const bool outer = pointsOnObstacle(map, p, fp, 0.015);
    if (inner != outer) continue;
    ++compared;
    touching += inner;
    EXPECT_EQ(wildos_sim::touchesObstacle(map, fp, p), inner) << p.x << " " << p.y << " " << p.yaw;
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(touching, 300);
  EXPECT_LT(touching, compared - 300);
}

TEST(CollisionGuard, PassesCommandsInTheOpenAndIgnoresUnknownCells) {
  const CollisionGuard guard(kDt);
  const VelocityCommand cmd{1.0, 0.5};
  for (float fill : {1.0f, -1.0f}) {
    const LocalMap map = makeMap([fill](double, double) { return fill; });
    const VelocityCommand admitted = guard.admit(robotAt({0, 0, 0}), cmd, map);
    EXPECT_EQ(admitted.v, cmd.v);
    EXPECT_EQ(admitted.omega, cmd.omega);
  }
}

// Full speed at a wall: the robot stops short of it, and close to it (the guard
// brakes at the last step that still allows a stop, not long before).
TEST(CollisionGuard, StopsAtFullSpeedShortOfAWallAhead) {
  const LocalMap map = makeMap([](double x, double) { return x > 4.0 && x < 4.3 ? 0.0f : 1.0f; });
  Unicycle robot = robotAt({0, 0, 0});
  EXPECT_GT(driveGuarded(robot, {1.0, 0.0}, map, 400), 0);
  EXPECT_NEAR(robot.linearVelocity(), 0.0, 1e-9);
  const double front = robot.pose().x + 0.5 * robot.footprint().length;
  EXPECT_GT(front, 4.0 - 0.1);  // within a cell and a step of the wall
  EXPECT_LE(front, 4.0);
}

// The golf-cart collision of 2026-12-20: moving at speed beside a corner, the
// follower asked for a turn in place that swung the body into the wall.
TEST(CollisionGuard, RefusesATurnThatSwingsTheBodyIntoAWallBeside) {
  // The body's side is 0.25 m from base_link; its corners swing out to 0.60 m.
  const LocalMap map = makeMap([](double, double y) { return y > 0.45 && y < 0.75 ? 0.0f : 1.0f; });
  Unicycle robot = robotAt({0, 0, 0});
  for (int k = 0; k < 20; ++k) robot.step(0.8, 0.0, kDt);  // up to speed along the wall
  EXPECT_GT(driveGuarded(robot, {0.0, 1.0}, map, 200), 0);
  EXPECT_NEAR(robot.angularVelocity(), 0.0, 1e-9);
  EXPECT_LT(std::abs(robot.pose().yaw), M_PI / 2);  // it could not have turned across
}

// A map that shows an obstacle under the robot (a bush's edge it grazed): every
// command used to be refused, and the robot stood there until the mission ended.
// Backing out, which lessens the overlap, passes; driving deeper in does not.
TEST(CollisionGuard, LetsARobotAlreadyOverAnObstacleBackOutButNotGoDeeper) {
  const LocalMap map = makeMap([](double x, double) { return x > 0.3 ? 0.0f : 1.0f; });
  const Unicycle robot = robotAt({0, 0, 0});
  ASSERT_GT(obstacleCellsUnder(map, robot.footprint(), robot.pose()), 0);
  const CollisionGuard guard(kDt);
  const int start = obstacleCellsUnder(map, robot.footprint(), robot.pose());
  Unicycle forward = robot;
  int refused = 0;
  for (int k = 0; k < 100; ++k) {
    const VelocityCommand cmd = guard.admit(forward, {1.0, 0.0}, map);
    refused += cmd.v != 1.0;
    forward.step(cmd.v, cmd.omega, kDt);
    ASSERT_LE(obstacleCellsUnder(map, forward.footprint(), forward.pose()), start) << "step " << k;
  }
  EXPECT_GT(refused, 90);
  Unicycle backing = robot;
  int overlap = start;
  for (int k = 0; k < 100; ++k) {
    const VelocityCommand cmd = guard.admit(backing, {-0.3, 0.0}, map);
    ASSERT_EQ(cmd.v, -0.3) << "refused at step " << k;
    backing.step(cmd.v, cmd.omega, kDt);
    const int now = obstacleCellsUnder(map, backing.footprint(), backing.pose());
    ASSERT_LE(now, overlap);
    overlap = now;
  }
  EXPECT_FALSE(touchesObstacle(map, backing.footprint(), backing.pose()));
}

// Whatever the commands, a guarded robot never touches what the map shows:
// random commands among random rocks.
TEST(CollisionGuard, KeepsARobotUnderRandomCommandsOffEveryObstacle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), v(-0.3, 1.0), w(-1.0, 1.0);
  std::vector<Eigen::Vector2d> rocks;
  while (rocks.size() < 40) {
    const Eigen::Vector2d r(pos(rng), pos(rng));
    if (r.norm() > 1.5) rocks.push_back(r);
  }
  const LocalMap map = makeMap([&](double x, double y) {
    for (const Eigen::Vector2d& r : rocks)
      if ((r - Eigen::Vector2d(x, y)).norm() < 0.4) return 0.0f;
    return std::abs(x) > 7.0 || std::abs(y) > 7.0 ? 0.0f : 1.0f;
  });
  Unicycle robot = robotAt({0, 0, 0});
  int refused = 0;
  for (int k = 0; k < 300 && !HasFailure(); ++k)
    refused += driveGuarded(robot, {v(rng), w(rng)}, map, 20);  // a new wish every second
  EXPECT_GT(refused, 100);                   // the rocks were in the way
  EXPECT_GT(robot.distanceTravelled(), 20.0);  // and the robot still moved among them
}
