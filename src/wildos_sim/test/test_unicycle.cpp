#include <cmath>
#include <random>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "wildos_sim/robot/unicycle.h"

using wildos::Pose2D;
using wildos_sim::Footprint;
using wildos_sim::GroundClass;
using wildos_sim::GroundRegion;
using wildos_sim::Obstacle;
using wildos_sim::Unicycle;
using wildos_sim::UnicycleLimits;
using wildos_sim::Vec2;
using wildos_sim::World;
using wildos_sim::WorldRaster;

namespace {

// Grass, a tree of radius 0.3 at (3, 0), a pond of radius 1 at (-3, 0) and a
// bush of radius 0.5 at (0, -5).
World smallWorld() {
  World w;
  w.min = Vec2(-10, -10);
  w.max = Vec2(10, 10);
  Obstacle tree;
  tree.kind = wildos_sim::ObstacleKind::kTree;
  tree.shape = Obstacle::Shape::kCylinder;
  tree.center = Vec2(3, 0);
  tree.radius = 0.3;
  w.obstacles.push_back(tree);
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kCircle;
  pond.center = Vec2(-3, 0);
  pond.radii = Vec2(1.0, 1.0);
  w.ground.push_back(pond);
  GroundRegion bush = pond;
  bush.ground = GroundClass::kBush;
  bush.center = Vec2(0, -5);
  bush.radii = Vec2(0.5, 0.5);
  w.ground.push_back(bush);
  return w;
}

// Area of a convex polygon clipped to an axis-aligned box (Sutherland-Hodgman).
// Coordinates are taken relative to the box so that tiny overlaps keep their area.
double overlapArea(std::vector<Eigen::Vector2d> poly, double x0, double y0, double x1, double y1) {
  for (Eigen::Vector2d& p : poly) p -= Eigen::Vector2d(x0, y0);
  x1 -= x0;
  y1 -= y0;
  x0 = y0 = 0.0;
  auto clip = [&](int axis, double bound, bool keep_below) {
    std::vector<Eigen::Vector2d> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& p = poly[i];
      const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
      const bool p_in = keep_below ? p[axis] <= bound : p[axis] >= bound;
      const bool q_in = keep_below ? q[axis] <= bound : q[axis] >= bound;
      if (p_in) out.push_back(p);
      if (p_in != q_in) out.push_back(p + (q - p) * ((bound - p[axis]) / (q[axis] - p[axis])));
    }
    poly = out;
  };
  clip(0, x0, false);
  clip(0, x1, true);
  clip(1, y0, false);
  clip(1, y1, true);
  double area = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(area);
}

void drive(Unicycle& robot, double v, double omega, double seconds, double dt) {
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) robot.step(v, omega, dt);
}

}  // namespace

TEST(Unicycle, KeepsSpeedAndAccelerationLimits) {
  const UnicycleLimits limits;
  Unicycle robot(limits);
  robot.reset(Pose2D{});
  const double dt = 0.05;
  double v = 0.0, w = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double cmd = i < 50 ? 5.0 : -5.0;  // far beyond the limits both ways
    robot.step(cmd, cmd, dt);
    EXPECT_LE(std::abs(robot.linearVelocity() - v), limits.max_linear_acceleration * dt + 1e-12);
    EXPECT_LE(std::abs(robot.angularVelocity() - w), limits.max_angular_acceleration * dt + 1e-12);
    EXPECT_LE(robot.linearVelocity(), limits.max_forward_speed + 1e-12);
    EXPECT_GE(robot.linearVelocity(), -limits.max_reverse_speed - 1e-12);
    EXPECT_LE(std::abs(robot.angularVelocity()), limits.max_angular_speed + 1e-12);
    v = robot.linearVelocity();
    w = robot.angularVelocity();
    if (i == 49) {
      EXPECT_NEAR(v, limits.max_forward_speed, 1e-9);
      EXPECT_NEAR(w, limits.max_angular_speed, 1e-9);
    }
  }
  EXPECT_NEAR(v, -limits.max_reverse_speed, 1e-9);
  EXPECT_NEAR(w, -limits.max_angular_speed, 1e-9);
}

TEST(Unicycle, StraightDriveCoversTheRampedDistance) {
  Unicycle robot;  // 1 m/s forward, 0.3 m/s reverse, 1 m/s^2
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  drive(robot, 1.0, 0.0, 10.0, 0.01);
  // 1 s ramp (0.5 m), then 9 s at 1 m/s.
  EXPECT_NEAR(robot.pose().x, 9.5, 1e-6);
  EXPECT_NEAR(robot.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(robot.distanceTravelled(), 9.5, 1e-6);
  // Reverse: 1 s braking (0.5 m on), 0.3 s ramp back (0.045 m), 3.7 s at 0.3 m/s.
  drive(robot, -1.0, 0.0, 5.0, 0.01);
  EXPECT_NEAR(robot.pose().x, 9.5 + 0.5 - 0.045 - 1.11, 1e-6);
  EXPECT_NEAR(robot.distanceTravelled(), 9.5 + 0.5 + 0.045 + 1.11, 1e-6);
  EXPECT_NEAR(robot.pose().yaw, 0.0, 1e-12);
}

TEST(Unicycle, TurnsOnTheExactArc) {
  UnicycleLimits instant;  // no ramp, so the arc is exactly v / omega
  instant.max_linear_acceleration = instant.max_angular_acceleration = 1e9;
  Unicycle robot(instant);
  robot.reset(Pose2D{0.0, 0.0, 0.0});
  drive(robot, 1.0, 1.0, M_PI, M_PI / 100);  // half a circle of radius 1, coarse steps
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(robot.pose().y, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(robot.pose().yaw), M_PI, 1e-9);
  EXPECT_NEAR(robot.distanceTravelled(), M_PI, 1e-9);
}

TEST(Unicycle, CollidesWhenTheFootprintTouchesAnObstacle) {
  const WorldRaster raster(smallWorld());
  const Unicycle robot;  // 1.1 m x 0.5 m
  // The tree spans x in [2.7, 3.3]; the front edge is 0.55 m ahead of base_link.
  EXPECT_TRUE(robot.collides(raster, Pose2D{2.2, 0.0, 0.0}));   // front edge at 2.75
  EXPECT_FALSE(robot.collides(raster, Pose2D{1.95, 0.0, 0.0}));  // front edge at 2.5
  // Beside the tree the footprint's orientation decides.
  EXPECT_FALSE(robot.collides(raster, Pose2D{3.0, -0.7, 0.0}));       // side edge at -0.45
  EXPECT_TRUE(robot.collides(raster, Pose2D{3.0, -0.7, M_PI / 2}));  // front edge at -0.15
  EXPECT_TRUE(robot.collides(raster, Pose2D{3.0, 0.0, 0.3}));         // on it
}

TEST(Unicycle, CollidesWhenTheFootprintEntersWaterOrBush) {
  const WorldRaster raster(smallWorld());
  const Unicycle robot;
  // The pond reaches y = 1 above its centre; the side edge is 0.25 m off base_link.
  EXPECT_FALSE(robot.collides(raster, Pose2D{-3.0, 1.4, 0.0}));
  EXPECT_TRUE(robot.collides(raster, Pose2D{-3.0, 1.15, 0.0}));
  EXPECT_TRUE(robot.collides(raster, Pose2D{-3.0, 0.0, 0.0}));
  // The bush reaches y = -4.5.
  EXPECT_FALSE(robot.collides(raster, Pose2D{0.0, -3.9, 0.0}));
  EXPECT_TRUE(robot.collides(raster, Pose2D{0.0, -4.1, M_PI / 2}));
  // Leaving the world counts as a collision.
  EXPECT_TRUE(robot.collides(raster, Pose2D{9.7, 5.0, 0.0}));
}

TEST(Unicycle, NoCollisionAnywhereInOpenGrass) {
  const WorldRaster raster(smallWorld());
  const Unicycle robot;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-9.0, 9.0), y(2.5, 9.0), yaw(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    const Pose2D p{x(rng), y(rng), yaw(rng)};
    ASSERT_FALSE(robot.collides(raster, p)) << p.x << " " << p.y << " " << p.yaw;
  }
}

TEST(Footprint, CoversExactlyTheCellsItOverlaps) {
  const Footprint fp{1.1, 0.5};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), yaw(-M_PI, M_PI), cell(0.05, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d c(pos(rng), pos(rng));
    const double a = yaw(rng), size = cell(rng);
    std::set<std::pair<int, int>> covered;
    fp.forEachCell(c / size, a, size, [&](int ix, int iy) {
      covered.insert({ix, iy});
      return true;
    });
    std::vector<Eigen::Vector2d> corners;
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1),
                                          Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1)}) {
      const double du = 0.5 * fp.length * corner.x(), dv = 0.5 * fp.width * corner.y();
      corners.push_back(c + Eigen::Vector2d(std::cos(a) * du - std::sin(a) * dv,
                                            std::sin(a) * du + std::cos(a) * dv));
    }
    // Every cell of the surrounding window: a cell the rectangle clearly
    // overlaps is covered, a covered cell at least touches the rectangle
    // (within rounding: the cell grown by 1e-9 m overlaps it).
    const double e = 1e-9;
    const int x0 = static_cast<int>(std::floor((c.x() - 1.0) / size));
    const int y0 = static_cast<int>(std::floor((c.y() - 1.0) / size));
    for (int iy = y0; iy * size < c.y() + 1.0; ++iy) {
      for (int ix = x0; ix * size < c.x() + 1.0; ++ix) {
        const double lx = ix * size, ly = iy * size, hx = lx + size, hy = ly + size;
        const bool is_covered = covered.count({ix, iy}) == 1;
        if (overlapArea(corners, lx + e, ly + e, hx - e, hy - e) > 0.0) {
          EXPECT_TRUE(is_covered) << "overlapped cell " << ix << ", " << iy << " left out";
        }
        if (is_covered) {
          EXPECT_GT(overlapArea(corners, lx - e, ly - e, hx + e, hy + e), 0.0)
              << "cell " << ix << ", " << iy << " covered but apart";
        }
      }
    }
  }
}

TEST(Unicycle, StopZeroesTheVelocityAndResetTheDistance) {
  Unicycle robot;
  robot.reset(Pose2D{1.0, 2.0, 7.0});
  EXPECT_NEAR(robot.pose().yaw, 7.0 - 2 * M_PI, 1e-12);
  drive(robot, 1.0, 0.5, 2.0, 0.05);
  EXPECT_GT(robot.linearVelocity(), 0.0);
  robot.stop();
  EXPECT_EQ(robot.linearVelocity(), 0.0);
  EXPECT_EQ(robot.angularVelocity(), 0.0);
  EXPECT_GT(robot.distanceTravelled(), 0.0);
  robot.reset(Pose2D{});
  EXPECT_EQ(robot.distanceTravelled(), 0.0);
}
