#include <chrono>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "wildos_sim/planning/geodesic.h"

using wildos_sim::GeodesicConfig;
using wildos_sim::GeodesicPath;
using wildos_sim::GeodesicPlanner;
using wildos_sim::GroundClass;
using wildos_sim::GroundRegion;
using wildos_sim::Obstacle;
using wildos_sim::Vec2;
using wildos_sim::World;
using wildos_sim::WorldRaster;

namespace {

World openWorld(double half) {
  World w;
  w.min = Vec2(-half, -half);
  w.max = Vec2(half, half);
  return w;
}

Obstacle wallBetween(const Vec2& a, const Vec2& b, double thickness) {
  Obstacle o;
  o.kind = wildos_sim::ObstacleKind::kWall;
  o.shape = Obstacle::Shape::kPolyline;
  o.points = {a, b};
  o.thickness = thickness;
  return o;
}

Obstacle tree(const Vec2& c, double r) {
  Obstacle o;
  o.kind = wildos_sim::ObstacleKind::kTree;
  o.shape = Obstacle::Shape::kCylinder;
  o.center = c;
  o.radius = r;
  return o;
}

// Each point of the path keeps the clearance, and the path starts at the start.
void expectClearPath(const GeodesicPlanner& planner, const GeodesicPath& path, const Vec2& start) {
  ASSERT_FALSE(path.points.empty());
  EXPECT_NEAR((path.points.front() - start).norm(), 0.0, 1e-12);
  for (size_t k = 1; k < path.points.size(); ++k) {
    const Vec2 a = path.points[k - 1], b = path.points[k];
    for (double t = 0.0; t <= 1.0; t += 0.01) EXPECT_TRUE(planner.clear(a + t * (b - a)));
  }
}

}  // namespace

TEST(Geodesic, EqualsTheStraightLineInAnOpenWorld) {
  const WorldRaster raster(openWorld(30.0));
  const GeodesicPlanner planner(raster);
  const Vec2 start(-20.0, -15.0), goal(18.0, 12.0);
  const GeodesicPath path = planner.shortestPath(start, goal, 0.5);
  ASSERT_TRUE(path.reachable);
  EXPECT_NEAR(path.length, (goal - start).norm() - 0.5, 0.02);
  EXPECT_NEAR((path.points.back() - goal).norm(), 0.5, 1e-6);
  // The 8-connected path alone is longer: the shortcut is what makes it exact.
  EXPECT_GT(path.grid_length, path.length + 1.0);
  expectClearPath(planner, path, start);
  // A goal disc smaller than a search cell is still entered.
  const GeodesicPath tight = planner.shortestPath(start, goal, 0.05);
  ASSERT_TRUE(tight.reachable);
  EXPECT_NEAR(tight.length, (goal - start).norm() - 0.05, 0.02);
  EXPECT_NEAR((tight.points.back() - goal).norm(), 0.05, 1e-6);
}

TEST(Geodesic, GoesAroundAWallByTheHandComputedDetour) {
  World world = openWorld(30.0);
  // A 0.2 m wall from the south edge of the world to y = 10, between start and goal.
  world.obstacles.push_back(wallBetween({0.0, -31.0}, {0.0, 10.0}, 0.2));
  const WorldRaster raster(world);
  const GeodesicConfig config;
  const GeodesicPlanner planner(raster, config);
  const Vec2 start(-5.0, 0.0), goal(5.0, 0.0), cap(0.0, 10.0);
  const double radius = 0.5;
  const GeodesicPath path = planner.shortestPath(start, goal, radius);
  ASSERT_TRUE(path.reachable);
  expectClearPath(planner, path, start);

  // By hand: the centre keeps rho = half the wall + clearance + half a raster
  // cell from the wall's round end; the path is tangent, arc, tangent, less the
  // goal radius.
  const double rho = 0.1 + config.clearance + 0.05;
  const double d = (start - cap).norm();
  const double tangent = std::sqrt(d * d - rho * rho);
  const double phi = 2.0 * std::atan2(5.0, 10.0);  // between the rays to start and goal
  const double arc = 2.0 * M_PI - phi - 2.0 * std::acos(rho / d);
  const double by_hand = 2.0 * tangent + rho * arc - radius;
  EXPECT_NEAR(path.length, by_hand, 2.0 * planner.cellSize());
  EXPECT_GT(path.length, by_hand - 0.1);
  std::printf("detour: %.3f m, by hand %.3f m, grid %.3f m\n", path.length, by_hand,
              path.grid_length);
  // Over the top of the wall, not through it.
  double top = -1e9;
  for (const Vec2& p : path.points) top = std::max(top, p.y());
  EXPECT_GT(top, 10.0);
}

TEST(Geodesic, ReportsAnUnreachableGoal) {
  World world = openWorld(20.0);
  // A pond around one goal, a ring of wall around another.
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kCircle;
  pond.center = Vec2(10.0, 10.0);
  pond.radii = Vec2(3.0, 3.0);
  world.ground.push_back(pond);
  Obstacle ring;
  ring.shape = Obstacle::Shape::kPolyline;
  ring.thickness = 0.2;
  for (int k = 0; k <= 64; ++k) {
    const double a = 2.0 * M_PI * k / 64;
    ring.points.push_back(Vec2(-10.0 + 3.0 * std::cos(a), -10.0 + 3.0 * std::sin(a)));
  }
  world.obstacles.push_back(ring);
  const WorldRaster raster(world);
  const GeodesicPlanner planner(raster);
  const Vec2 start(0.0, 0.0);
  const GeodesicPath in_pond = planner.shortestPath(start, {10.0, 10.0}, 0.5);
  EXPECT_FALSE(in_pond.reachable);
  EXPECT_TRUE(std::isinf(in_pond.length));
  EXPECT_TRUE(in_pond.points.empty());
  EXPECT_FALSE(planner.shortestPath(start, {-10.0, -10.0}, 0.5).reachable);
  // The pond's shore is reachable with a radius that reaches past the water.
  EXPECT_TRUE(planner.shortestPath(start, {10.0, 10.0}, 3.5).reachable);
}

TEST(Geodesic, PassesOnlyGapsWideEnoughForTheRobot) {
  World world = openWorld(20.0);
  // Two walls across the world at x = 0, with a gap between y = 0 and y = gap.
  auto withGap = [&](double gap) {
    World w = world;
    w.obstacles.push_back(wallBetween({0.0, -21.0}, {0.0, -0.1}, 0.2));
    w.obstacles.push_back(wallBetween({0.0, gap + 0.1}, {0.0, 21.0}, 0.2));
    return w;
  };
  const Vec2 start(-5.0, 0.5), goal(5.0, 0.5);
  {
    const WorldRaster raster(withGap(1.0));  // 1.0 m: the 0.5 m wide robot fits
    const GeodesicPlanner planner(raster);
    const GeodesicPath path = planner.shortestPath(start, goal, 0.3);
    ASSERT_TRUE(path.reachable);
    EXPECT_NEAR(path.length, 10.0 - 0.3, 0.1);
  }
  {
    const WorldRaster raster(withGap(0.4));  // 0.4 m: it does not
    const GeodesicPlanner planner(raster);
    EXPECT_FALSE(planner.shortestPath(start, goal, 0.3).reachable);
  }
}

// Its speed is measured by `./wildos bench sim`, not asserted here (a busy CI machine).
TEST(Geodesic, GoesAroundAWallOnA500MetreWorld) {
  World world = openWorld(250.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-245.0, 245.0), radius(0.2, 0.8);
  for (int i = 0; i < 4000; ++i) world.obstacles.push_back(tree({pos(rng), pos(rng)}, radius(rng)));
  // A long wall the path must go around.
  world.obstacles.push_back(wallBetween({-250.0, 20.0}, {200.0, 20.0}, 0.3));
  const WorldRaster raster(world);
  const Vec2 start(-240.0, -240.0), goal(240.0, 240.0);

  const auto t0 = std::chrono::steady_clock::now();
  const GeodesicPlanner planner(raster);
  const GeodesicPath path = planner.shortestPath(start, goal, 0.5);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("500 m world: %.3f s, length %.1f m (straight %.1f m)\n", seconds, path.length,
              (goal - start).norm());
  ASSERT_TRUE(path.reachable);
  EXPECT_GT(path.length, (goal - start).norm());
  // The wall ends at x = 200: the path must pass its end, at least as long as via its tip.
  const Vec2 tip(200.0, 20.0);
  EXPECT_GE(path.length, (tip - start).norm() + (goal - tip).norm() - 1.0);
}
