// ObstacleIndex: exact ray–prism hits checked by hand, and the grid walk checked
// against a naive reference that tests every obstacle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wildos_sim/sensors/obstacle_index.h"

namespace wildos_sim {
namespace {

using Eigen::Vector3d;

Obstacle cylinder(Vec2 c, double r, double h) {
  Obstacle o;
  o.kind = ObstacleKind::kTree;
  o.shape = Obstacle::Shape::kCylinder;
  o.center = c;
  o.radius = r;
  o.height = h;
  return o;
}

Obstacle box(Vec2 c, Vec2 half, double yaw, double h) {
  Obstacle o;
  o.kind = ObstacleKind::kBuilding;
  o.shape = Obstacle::Shape::kBox;
  o.center = c;
  o.half_size = half;
  o.yaw = yaw;
  o.height = h;
  return o;
}

Obstacle polyline(std::vector<Vec2> pts, double thickness, double h) {
  Obstacle o;
  o.kind = ObstacleKind::kFence;
  o.shape = Obstacle::Shape::kPolyline;
  o.points = std::move(pts);
  o.thickness = thickness;
  o.height = h;
  return o;
}

TEST(IntersectObstacle, CylinderSideAndTopCap) {
  const Obstacle o = cylinder(Vec2(10, 0), 1.0, 2.0);
  double t;
  Vector3d n;
  ASSERT_TRUE(intersectObstacle(o, Vector3d(0, 0, 1), Vector3d(1, 0, 0), 100, t, n));
  EXPECT_NEAR(t, 9.0, 1e-12);
  EXPECT_NEAR((n - Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
  // Straight down onto the cap, off centre.
  ASSERT_TRUE(intersectObstacle(o, Vector3d(10.5, 0.2, 5), Vector3d(0, 0, -1), 100, t, n));
  EXPECT_NEAR(t, 3.0, 1e-12);
  EXPECT_NEAR((n - Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
  // Passing over the top, and stopping short of the side, miss.
  EXPECT_FALSE(intersectObstacle(o, Vector3d(0, 0, 2.5), Vector3d(1, 0, 0), 100, t, n));
  EXPECT_FALSE(intersectObstacle(o, Vector3d(0, 0, 1), Vector3d(1, 0, 0), 8.9, t, n));
  // A ray grazing past the side misses.
  EXPECT_FALSE(intersectObstacle(o, Vector3d(0, 1.01, 1), Vector3d(1, 0, 0), 100, t, n));
  // A ray that starts inside the solid does not see it.
  EXPECT_FALSE(intersectObstacle(o, Vector3d(10, 0, 1), Vector3d(1, 0, 0), 100, t, n));
}

TEST(IntersectObstacle, RotatedBoxSidesAndTop) {
  // A 4 x 2 box turned by 90 deg: its long side runs along y.
  const Obstacle o = box(Vec2(0, 0), Vec2(2, 1), M_PI / 2, 3.0);
  double t;
  Vector3d n;
  ASSERT_TRUE(intersectObstacle(o, Vector3d(-5, 1.5, 1), Vector3d(1, 0, 0), 100, t, n));
  EXPECT_NEAR(t, 4.0, 1e-9);  // the face at x = -1 (half width 1 across)
  EXPECT_NEAR((n - Vector3d(-1, 0, 0)).norm(), 0.0, 1e-9);
  ASSERT_TRUE(intersectObstacle(o, Vector3d(0.5, -6, 1), Vector3d(0, 1, 0), 100, t, n));
  EXPECT_NEAR(t, 4.0, 1e-9);  // the face at y = -2 (half length 2 along)
  EXPECT_NEAR((n - Vector3d(0, -1, 0)).norm(), 0.0, 1e-9);
  // Obliquely onto the top: from (-0.5, 0, 4) down at 45 deg towards +x, meeting z = 3 at x = 0.5.
  const Vector3d d = Vector3d(1, 0, -1).normalized();
  ASSERT_TRUE(intersectObstacle(o, Vector3d(-0.5, 0, 4), d, 100, t, n));
  EXPECT_NEAR(t, std::sqrt(2.0), 1e-9);
  EXPECT_NEAR((n - Vector3d(0, 0, 1)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(intersectObstacle(o, Vector3d(-5, 2.5, 1), Vector3d(1, 0, 0), 100, t, n));
}

TEST(IntersectObstacle, PolylineSegmentsAreThinBoxes) {
  // An L: along x from (0, 0) to (10, 0), then up y to (10, 10), 0.4 m thick, 1.5 m high.
  const Obstacle o = polyline({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, 0.4, 1.5);
  double t;
  Vector3d n;
  // The side of the first segment.
  ASSERT_TRUE(intersectObstacle(o, Vector3d(5, -5, 1), Vector3d(0, 1, 0), 100, t, n));
  EXPECT_NEAR(t, 4.8, 1e-9);
  EXPECT_NEAR((n - Vector3d(0, -1, 0)).norm(), 0.0, 1e-9);
  // The free end at (0, 0) extends by half the thickness.
  ASSERT_TRUE(intersectObstacle(o, Vector3d(-5, 0, 1), Vector3d(1, 0, 0), 100, t, n));
  EXPECT_NEAR(t, 4.8, 1e-9);
  EXPECT_NEAR((n - Vector3d(-1, 0, 0)).norm(), 0.0, 1e-9);
  // The second segment from outside the corner.
  ASSERT_TRUE(intersectObstacle(o, Vector3d(15, 5, 1), Vector3d(-1, 0, 0), 100, t, n));
  EXPECT_NEAR(t, 4.8, 1e-9);
  // The top.
  ASSERT_TRUE(intersectObstacle(o, Vector3d(10, 5, 3), Vector3d(0, 0, -1), 100, t, n));
  EXPECT_NEAR(t, 1.5, 1e-9);
  // Over the wall and through the opening of the L: no hit.
  EXPECT_FALSE(intersectObstacle(o, Vector3d(5, -5, 1.6), Vector3d(0, 1, 0), 100, t, n));
  EXPECT_FALSE(intersectObstacle(o, Vector3d(5, 5, 1), Vector3d(0, 1, 0), 100, t, n));
}

World randomWorld(uint32_t seed, int count) {
  World w;
  w.min = Vec2(-40, -40);
  w.max = Vec2(40, 40);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-38, 38), unit(0, 1);
  for (int k = 0; k < count; ++k) {
    const Vec2 c(pos(rng), pos(rng));
    const double h = 0.2 + 6 * unit(rng);
    switch (k % 3) {
      case 0: w.obstacles.push_back(cylinder(c, 0.1 + 1.5 * unit(rng), h)); break;
      case 1:
        w.obstacles.push_back(box(c, Vec2(0.2 + 3 * unit(rng), 0.2 + 2 * unit(rng)),
                                  M_PI * unit(rng), h));
        break;
      default: {
        std::vector<Vec2> pts{c};
        for (int i = 0; i < 4; ++i)
          pts.push_back(pts.back() + Vec2(8 * unit(rng) - 4, 8 * unit(rng) - 4));
        w.obstacles.push_back(polyline(pts, 0.05 + 0.5 * unit(rng), h));
      }
    }
  }
  return w;
}

// The reference: every obstacle, then the ground plane.
RayHit naiveCast(const World& w, const Vector3d& o, const Vector3d& d, double max_range) {
  RayHit best;
  if (d.z() < 0 && o.z() > 0 && -o.z() / d.z() <= max_range) {
    best.surface = RayHit::Surface::kGround;
    best.distance = -o.z() / d.z();
  }
  for (size_t k = 0; k < w.obstacles.size(); ++k) {
    double t;
    Vector3d n;
    if (intersectObstacle(w.obstacles[k], o, d, std::min(max_range, best.distance), t, n) &&
        t < best.distance) {
      best.surface = RayHit::Surface::kObstacle;
      best.distance = t;
      best.obstacle = static_cast<int>(k);
      best.normal = n;
    }
  }
  return best;
}

TEST(ObstacleIndex, MatchesNaiveReferenceOnRandomRays) {
  const World w = randomWorld(3, 150);
  const ObstacleIndex index(w, 2.0);
  ASSERT_GT(index.primitiveCount(), w.obstacles.size());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-45, 45), height(0.05, 8), unit(-1, 1);
  int obstacle_hits = 0, ground_hits = 0, misses = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vector3d o(pos(rng), pos(rng), height(rng));
    Vector3d d(unit(rng), unit(rng), 0.4 * unit(rng));
    if (d.norm() < 1e-3) continue;
    d.normalize();
    const double range = k % 2 ? 60.0 : 15.0;
    const RayHit fast = index.cast(o, d, range);
    const RayHit ref = naiveCast(w, o, d, range);
    ASSERT_EQ(fast.surface, ref.surface) << "ray " << k;
    if (ref.hit()) {
      ASSERT_NEAR(fast.distance, ref.distance, 1e-9) << "ray " << k;
    }
    if (ref.surface == RayHit::Surface::kObstacle) {
      ASSERT_EQ(fast.obstacle, ref.obstacle) << "ray " << k;
      ASSERT_NEAR((fast.normal - ref.normal).norm(), 0.0, 1e-9);
      ASSERT_NEAR((fast.point - (o + ref.distance * d)).norm(), 0.0, 1e-9);
      ++obstacle_hits;
    } else if (ref.hit()) {
      ASSERT_NEAR(fast.point.z(), 0.0, 1e-12);
      ++ground_hits;
    } else {
      ++misses;
    }
    // The shadow-ray query: does any obstacle cut the ray within range?
    bool ref_blocked = false;
    for (const Obstacle& ob : w.obstacles) {
      double t;
      Vector3d n;
      ref_blocked = ref_blocked || intersectObstacle(ob, o, d, range, t, n);
    }
    ASSERT_EQ(index.occluded(o, d, range), ref_blocked) << "ray " << k;
  }
  // The sample exercises every outcome.
  EXPECT_GT(obstacle_hits, 2000);
  EXPECT_GT(ground_hits, 2000);
  EXPECT_GT(misses, 500);
}

TEST(ObstacleIndex, CellSizeDoesNotChangeAnswers) {
  const World w = randomWorld(5, 80);
  const ObstacleIndex coarse(w, 7.0), fine(w, 0.5);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> pos(-45, 45), unit(-1, 1);
  for (int k = 0; k < 3000; ++k) {
    const Vector3d o(pos(rng), pos(rng), 1.0);
    const Vector3d d = Vector3d(unit(rng), unit(rng), 0.2 * unit(rng)).normalized();
    const RayHit a = coarse.cast(o, d, 80), b = fine.cast(o, d, 80);
    ASSERT_EQ(a.surface, b.surface);
    ASSERT_EQ(a.obstacle, b.obstacle);
    if (a.hit()) {
      ASSERT_NEAR(a.distance, b.distance, 1e-9);
    }
  }
}

TEST(ObstacleIndex, RegistersObstaclesInTheirCellsAndSkipsNothing) {
  World w;
  w.min = Vec2(0, 0);
  w.max = Vec2(20, 20);
  w.obstacles.push_back(cylinder(Vec2(3, 3), 0.5, 1));
  w.obstacles.push_back(polyline({Vec2(1, 11), Vec2(19, 11)}, 0.2, 2));  // spans the grid
  const ObstacleIndex index(w, 2.0);
  EXPECT_EQ(index.cellsX(), 10);
  EXPECT_EQ(index.cellsY(), 10);
  EXPECT_DOUBLE_EQ(index.maxHeight(), 2.0);
  EXPECT_EQ(index.obstaclesInCell(1, 1), std::vector<int>{0});
  for (int cx = 0; cx < 10; ++cx) EXPECT_EQ(index.obstaclesInCell(cx, 5), std::vector<int>{1});
  EXPECT_TRUE(index.obstaclesInCell(5, 1).empty());
  // A vertical ray straight down onto the wall's top, and a ray below the ground, behave.
  const RayHit top = index.cast(Vector3d(10, 11, 5), Vector3d(0, 0, -1), 100);
  ASSERT_EQ(top.surface, RayHit::Surface::kObstacle);
  EXPECT_NEAR(top.distance, 3.0, 1e-12);
  const RayHit up = index.cast(Vector3d(10, 5, 0.5), Vector3d(0, 0, 1), 100);
  EXPECT_FALSE(up.hit());
}

TEST(ObstacleIndex, GroundHitAndRangeLimit) {
  World w;
  w.obstacles.push_back(cylinder(Vec2(20, 0), 1, 3));
  const ObstacleIndex index(w);
  const Vector3d o(0, 0, 1);
  const Vector3d down = Vector3d(1, 0, -0.2).normalized();  // meets z = 0 at x = 5
  RayHit hit = index.cast(o, down, 100);
  ASSERT_EQ(hit.surface, RayHit::Surface::kGround);
  EXPECT_NEAR(hit.point.x(), 5.0, 1e-9);
  EXPECT_NEAR((hit.normal - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_FALSE(index.cast(o, down, 5.0).hit());  // the hit lies at 5.099 m
  EXPECT_FALSE(index.cast(o, down, 100, false).hit());
  hit = index.cast(o, Vector3d(1, 0, 0), 100);
  ASSERT_EQ(hit.surface, RayHit::Surface::kObstacle);
  EXPECT_EQ(hit.obstacle, 0);
  EXPECT_NEAR(hit.distance, 19.0, 1e-9);
  EXPECT_FALSE(index.cast(o, Vector3d(1, 0, 0), 18.9).hit());
}

}  // namespace
}  // namespace wildos_sim
