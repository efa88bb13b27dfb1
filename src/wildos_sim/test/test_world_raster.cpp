#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "wildos_sim/world/world_raster.h"

using namespace wildos_sim;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Every region shape and obstacle shape, turned, overlapping, and partly outside the extent.
World mixedWorld() {
  World w;
  w.min = Vec2(-20, -15);
  w.max = Vec2(23.35, 17.9);  // not a whole number of cells at either test resolution
  w.default_ground = GroundClass::kGrass;
  GroundRegion r;
  r.ground = GroundClass::kSand;
  r.shape = GroundRegion::Shape::kPolygon;  // concave: an L
  r.points = {{-18, -13}, {-6, -13}, {-6, -8}, {-12, -8}, {-12, 2}, {-18, 2}};
  w.ground.push_back(r);
  r = GroundRegion();
  r.ground = GroundClass::kWater;
  r.shape = GroundRegion::Shape::kCircle;
  r.center = Vec2(5, 5);
  r.radii = Vec2(4, 4);
  w.ground.push_back(r);
  r = GroundRegion();
  r.ground = GroundClass::kBush;
  r.shape = GroundRegion::Shape::kEllipse;
  r.center = Vec2(-5, 8);
  r.radii = Vec2(6, 2.5);
  r.yaw = 0.6;
  w.ground.push_back(r);
  r = GroundRegion();
  r.ground = GroundClass::kAsphalt;
  r.shape = GroundRegion::Shape::kRectangle;
  r.center = Vec2(10, -8);
  r.radii = Vec2(7, 2);
  r.yaw = -0.4;
  w.ground.push_back(r);
  r = GroundRegion();
  r.ground = GroundClass::kDirt;  // crosses the pond and the asphalt: later regions win
  r.shape = GroundRegion::Shape::kTrail;
  r.points = {{-19, -3}, {0, 1}, {6, 6}, {22, -12}, {30, -20}};
  r.width = 2.5;
  w.ground.push_back(r);

  Obstacle o;
  o.kind = ObstacleKind::kTree;
  o.shape = Obstacle::Shape::kCylinder;
  o.center = Vec2(-9, -2);
  o.radius = 0.37;
  o.height = 8;
  w.obstacles.push_back(o);
  o = Obstacle();
  o.kind = ObstacleKind::kBuilding;
  o.shape = Obstacle::Shape::kBox;
  o.center = Vec2(14, 10);
  o.half_size = Vec2(5, 2.5);
  o.yaw = 0.8;
  o.height = 10;
  w.obstacles.push_back(o);
  o = Obstacle();
  o.kind = ObstacleKind::kRock;  // inside the building, lower: the building shows
  o.shape = Obstacle::Shape::kCylinder;
  o.center = Vec2(14, 10);
  o.radius = 1.0;
  o.height = 1;
  w.obstacles.push_back(o);
  o = Obstacle();
  o.kind = ObstacleKind::kFence;
  o.shape = Obstacle::Shape::kPolyline;
  o.points = {{-15, 12}, {-2, 15}, {3, 11}, {21, 16}};
  o.thickness = 0.15;
  o.height = 1.5;
  w.obstacles.push_back(o);
  o = Obstacle();
  o.kind = ObstacleKind::kCar;  // overlaps the fence, equal height: the later one shows
  o.shape = Obstacle::Shape::kBox;
  o.center = Vec2(-2, 14.5);
  o.half_size = Vec2(2.25, 0.9);
  o.yaw = 0.25;
  o.height = 1.5;
  w.obstacles.push_back(o);
  return w;
}

// The naive reference: ask the World about the cell's centre.
struct Expected {
  GroundClass ground;
  float height = 0.0f;
  int obstacle = -1;
};

// Walls and fences are drawn at least one cell diagonal thick, so that they cannot fall
// between cell centres.
Expected naive(const World& w, const Vec2& c, double resolution) {
  Expected e{w.groundAt(c)};
  for (size_t k = 0; k < w.obstacles.size(); ++k) {
    Obstacle o = w.obstacles[k];
    if (o.shape == Obstacle::Shape::kPolyline)
      o.thickness = std::max(o.thickness, resolution * std::sqrt(2.0));
    if (o.footprintContains(c) && o.height >= e.height) {
      e.height = static_cast<float>(o.height);
      e.obstacle = static_cast<int>(k);
    }
  }
  return e;
}

class RasterResolution : public ::testing::TestWithParam<double> {};

}  // namespace

TEST_P(RasterResolution, AgreesWithTheWorldAtTheCellCentresOfRandomPoints) {
  const World w = mixedWorld();
  const double res = GetParam();
  const WorldRaster raster(w, res);
  std::mt19937 rng(7);
  auto u = [&] { return rng() / 4294967296.0; };
  int on_obstacles = 0, on_water = 0;
  for (int n = 0; n < 40000; ++n) {
    const Vec2 p(w.min.x() + u() * (w.max.x() - w.min.x()),
                 w.min.y() + u() * (w.max.y() - w.min.y()));
    int ix, iy;
    ASSERT_TRUE(raster.cellOf(p, ix, iy)) << p.transpose();
    const Vec2 c = raster.cellCenter(ix, iy);
    ASSERT_LE((c - p).cwiseAbs().maxCoeff(), 0.5 * res + 1e-9);
    const Expected e = naive(w, c, res);
    ASSERT_EQ(raster.ground(ix, iy), e.ground) << "at " << c.transpose();
    ASSERT_EQ(raster.obstacleIndex(ix, iy), e.obstacle) << "at " << c.transpose();
    ASSERT_FLOAT_EQ(raster.obstacleHeight(ix, iy), e.height) << "at " << c.transpose();
    const bool blocked = e.obstacle >= 0 || !isTraversable(e.ground);
    ASSERT_EQ(raster.blocked(ix, iy), blocked) << "at " << c.transpose();
    ASSERT_EQ(raster.blockedAt(p), blocked);
    ASSERT_FLOAT_EQ(raster.traversability(ix, iy),
                    e.obstacle >= 0 ? 0.0f : groundTraversability(e.ground));
    on_obstacles += e.obstacle >= 0;
    on_water += e.ground == GroundClass::kWater;
  }
  // The samples really visited obstacles and water, not only open grass.
  EXPECT_GT(on_obstacles, 400);
  EXPECT_GT(on_water, 400);
}

INSTANTIATE_TEST_SUITE_P(WorldRaster, RasterResolution, ::testing::Values(0.1, 0.37));

TEST(WorldRaster, RefusesMoreCellsThanTheLimitBeforeAllocating) {
  World w;
  w.min = Vec2(-1e6, -1e6);
  w.max = Vec2(1e6, 1e6);
  EXPECT_THROW(WorldRaster(w, 0.1), std::invalid_argument);
  w.min = Vec2(-10, -10);
  w.max = Vec2(10, 10);
  EXPECT_THROW(WorldRaster(w, 1e-4), std::invalid_argument);  // 4e10 cells: a resolution too fine
  EXPECT_THROW(WorldRaster(w, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(checkRasterSize(Vec2(-1000, -1000), Vec2(1000, 1000), 0.1));  // a 2 km square fits
  EXPECT_THROW(checkRasterSize(Vec2(-1000, -1000), Vec2(1001, 1000), 0.1), std::invalid_argument);
}

TEST(WorldRaster, CoversTheExtentFromItsMinimumCorner) {
  const World w = mixedWorld();
  const WorldRaster raster(w, 0.1);
  EXPECT_EQ(raster.width(), static_cast<int>(std::ceil((w.max.x() - w.min.x()) / 0.1)));
  EXPECT_EQ(raster.height(), static_cast<int>(std::ceil((w.max.y() - w.min.y()) / 0.1)));
  EXPECT_TRUE(raster.origin().isApprox(w.min));
  EXPECT_TRUE(raster.cellCenter(0, 0).isApprox(w.min + Vec2(0.05, 0.05)));
  int ix, iy;
  ASSERT_TRUE(raster.cellOf(w.max - Vec2(1e-6, 1e-6), ix, iy));
  EXPECT_EQ(ix, raster.width() - 1);
  EXPECT_EQ(iy, raster.height() - 1);
}

TEST(WorldRaster, ShowsTheTallestObstacleWhereObstaclesOverlap) {
  const World w = mixedWorld();
  const WorldRaster raster(w, 0.1);
  int ix, iy;
  ASSERT_TRUE(raster.cellOf(Vec2(14, 10), ix, iy));
  EXPECT_EQ(raster.obstacleIndex(ix, iy), 1);  // the building, not the rock inside it
  EXPECT_FLOAT_EQ(raster.obstacleHeight(ix, iy), 10.0f);
}

TEST(WorldRaster, BlocksWaterAndBushAndNoOtherGround) {
  for (int c = 0; c < static_cast<int>(GroundClass::kCount); ++c) {
    const GroundClass g = static_cast<GroundClass>(c);
    World w;
    w.min = Vec2(-5, -5);
    w.max = Vec2(5, 5);
    GroundRegion r;
    r.ground = g;
    r.shape = GroundRegion::Shape::kRectangle;
    r.radii = Vec2(2, 2);
    w.ground.push_back(r);
    const WorldRaster raster(w, 0.1);
    const bool untraversable = g == GroundClass::kWater || g == GroundClass::kBush;
    EXPECT_EQ(raster.blockedAt(Vec2(0.33, -0.71)), untraversable) << groundClassName(g);
    EXPECT_FALSE(raster.blockedAt(Vec2(3.5, 3.5))) << "grass around " << groundClassName(g);
    int ix, iy;
    ASSERT_TRUE(raster.cellOf(Vec2(0.33, -0.71), ix, iy));
    EXPECT_EQ(raster.traversability(ix, iy) == 0.0f, untraversable) << groundClassName(g);
    EXPECT_EQ(raster.obstacleIndex(ix, iy), -1);
  }
}

TEST(WorldRaster, TreatsEverythingOutsideTheExtentAsBlocked) {
  World w;
  w.min = Vec2(-10, -4);
  w.max = Vec2(6, 8);
  const WorldRaster raster(w, 0.1);
  EXPECT_FALSE(raster.blockedAt(Vec2(0, 0)));
  EXPECT_FALSE(raster.blockedAt(Vec2(-9.99, 7.99)));
  for (const Vec2& p : {Vec2(-10.01, 0), Vec2(6.01, 0), Vec2(0, -4.01), Vec2(0, 8.01),
                        Vec2(-300, -300), Vec2(1e4, 2)}) {
    int ix, iy;
    EXPECT_FALSE(raster.cellOf(p, ix, iy)) << p.transpose();
    EXPECT_TRUE(raster.blockedAt(p)) << p.transpose();
  }
}

TEST(WorldRaster, LeavesNoGapInAThinFenceAtAnyAngle) {
  // A 2 cm fence, far thinner than a cell, at many angles and two resolutions.
  for (double res : {0.1, 0.37})
    for (double angle = 0.0; angle < kPi; angle += 0.13) {
      World w;
      w.min = Vec2(-6, -6);
      w.max = Vec2(6, 6);
      Obstacle f;
      f.kind = ObstacleKind::kFence;
      f.shape = Obstacle::Shape::kPolyline;
      f.points = {Vec2(-10 * std::cos(angle), -10 * std::sin(angle)),
                  Vec2(10 * std::cos(angle), 10 * std::sin(angle))};
      f.thickness = 0.02;
      w.obstacles.push_back(f);
      const WorldRaster raster(w, res);
      // No two 8-adjacent free cells lie on opposite sides of the fence.
      const Vec2 n(-std::sin(angle), std::cos(angle));
      for (int iy = 1; iy + 1 < raster.height(); ++iy)
        for (int ix = 0; ix + 1 < raster.width(); ++ix)
          for (const auto& [dx, dy] :
               {std::pair{1, 1}, std::pair{1, 0}, std::pair{0, 1}, std::pair{1, -1}}) {
            if (raster.blocked(ix, iy) || raster.blocked(ix + dx, iy + dy)) continue;
            const double s0 = n.dot(raster.cellCenter(ix, iy));
            const double s1 = n.dot(raster.cellCenter(ix + dx, iy + dy));
            ASSERT_EQ(s0 > 0, s1 > 0) << "gap at angle " << angle << ", resolution " << res
                                      << ", cell " << ix << "," << iy;
          }
    }
}
