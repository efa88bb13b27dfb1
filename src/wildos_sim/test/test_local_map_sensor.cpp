// LocalMapSensor: what the robot's elevation map would know — occlusion by tall
// obstacles, low obstacles seen over, water seen but not traversable, r_max.
#include <gtest/gtest.h>

#include <cmath>

#include "wildos_sim/sensors/local_map_sensor.h"

namespace wildos_sim {
namespace {

using wildos::CellState;
using wildos::LocalMap;

World field() {
  World w;
  w.min = Vec2(-30, -30);
  w.max = Vec2(30, 30);
  return w;
}

Obstacle rock(Vec2 c, double r, double h) {
  Obstacle o;
  o.kind = ObstacleKind::kRock;
  o.shape = Obstacle::Shape::kCylinder;
  o.center = c;
  o.radius = r;
  o.height = h;
  return o;
}

// Map state at a world point.
CellState stateAt(const LocalMap& m, Vec2 p) {
  int ix, iy;
  EXPECT_TRUE(m.worldToCell(p, ix, iy)) << p.transpose();
  return m.state(ix, iy);
}
float traversabilityAt(const LocalMap& m, Vec2 p) {
  int ix, iy;
  EXPECT_TRUE(m.worldToCell(p, ix, iy));
  return m.traversability(ix, iy);
}

TEST(LocalMapSensor, OpenFieldIsKnownExactlyWithinRMax) {
  const World w = field();
  const WorldRaster raster(w);
  const LocalMapSensor sensor(raster);
  const Vec2 robot(1.234, -2.345);
  const LocalMap m = sensor.sense(robot);
  ASSERT_EQ(m.width(), 200);
  ASSERT_EQ(m.height(), 200);
  EXPECT_DOUBLE_EQ(m.resolution(), 0.1);
  // Origin snapped to whole cells: floor(p / res - n / 2) * res.
  EXPECT_NEAR(m.origin().x, std::floor(1.234 / 0.1 - 100) * 0.1, 1e-12);
  EXPECT_NEAR(m.origin().y, std::floor(-2.345 / 0.1 - 100) * 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m.origin().yaw, 0.0);
  int known = 0;
  for (int iy = 0; iy < m.height(); ++iy) {
    for (int ix = 0; ix < m.width(); ++ix) {
      const double r = (m.cellCenter(ix, iy) - robot).norm();
      // Every cell within r_max is reached by a ray; none beyond.
      if (r <= 9.99) {
        ASSERT_EQ(m.state(ix, iy), CellState::kFree) << ix << "," << iy;
        EXPECT_FLOAT_EQ(m.traversability(ix, iy), groundTraversability(GroundClass::kGrass));
        ++known;
      }
      if (r > 10.01) {
        ASSERT_EQ(m.state(ix, iy), CellState::kUnknown) << ix << "," << iy;
      }
    }
  }
  EXPECT_NEAR(known, M_PI * 100 * 100, 400);
}

TEST(LocalMapSensor, WallHidesWhatIsBehindIt) {
  World w = field();
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kPolyline;
  wall.points = {Vec2(4, -2), Vec2(4, 2)};
  wall.thickness = 0.4;
  wall.height = 2.0;
  w.obstacles.push_back(wall);
  const WorldRaster raster(w);
  const LocalMapSensor sensor(raster);
  const LocalMap m = sensor.sense(Vec2(0.05, 0.05));
  // In front of the wall: known ground.
  EXPECT_EQ(stateAt(m, Vec2(3.0, 0.0)), CellState::kFree);
  // The wall's face is seen: a known obstacle, traversability 0.
  EXPECT_EQ(stateAt(m, Vec2(3.85, 0.0)), CellState::kObstacle);
  EXPECT_EQ(traversabilityAt(m, Vec2(3.85, 0.0)), 0.0f);
  // Its back half and the ground behind it, within its angular shadow, are unknown.
  EXPECT_EQ(stateAt(m, Vec2(4.15, 0.0)), CellState::kUnknown);
  for (double x : {4.5, 6.0, 9.0}) {
    EXPECT_EQ(stateAt(m, Vec2(x, 0.0)), CellState::kUnknown) << x;
    EXPECT_EQ(stateAt(m, Vec2(x, 1.5 * x / 4.0)), CellState::kUnknown) << x;
  }
  // Beside the shadow the ground is seen.
  EXPECT_EQ(stateAt(m, Vec2(8.0, 5.0)), CellState::kFree);
  EXPECT_EQ(stateAt(m, Vec2(8.0, -5.0)), CellState::kFree);
}

TEST(LocalMapSensor, LowRockHidesOnlyAShortShadow) {
  World w = field();
  w.obstacles.push_back(rock(Vec2(3.0, 0.05), 0.3, 0.2));
  const WorldRaster raster(w);
  LocalMapSensorConfig config;
  config.sensor_height = 0.6;
  const LocalMapSensor high(raster, config);
  const LocalMap m = high.sense(Vec2(0.05, 0.05));
  // The rock's top is seen from above: known, not traversable.
  EXPECT_EQ(stateAt(m, Vec2(2.85, 0.05)), CellState::kObstacle);
  EXPECT_EQ(stateAt(m, Vec2(3.15, 0.05)), CellState::kObstacle);
  // The line of sight over its far edge (3.3 m, 0.2 m high) meets the ground at
  // 3.3 * 0.6 / 0.4 = 4.95 m: hidden before, seen after.
  EXPECT_EQ(stateAt(m, Vec2(3.6, 0.05)), CellState::kUnknown);
  EXPECT_EQ(stateAt(m, Vec2(4.6, 0.05)), CellState::kUnknown);
  EXPECT_EQ(stateAt(m, Vec2(5.3, 0.05)), CellState::kFree);
  EXPECT_EQ(stateAt(m, Vec2(8.0, 0.05)), CellState::kFree);

  // From below the rock's top, everything behind it within its shadow is hidden.
  config.sensor_height = 0.15;
  const LocalMapSensor low(raster, config);
  const LocalMap lm = low.sense(Vec2(0.05, 0.05));
  EXPECT_EQ(stateAt(lm, Vec2(2.75, 0.05)), CellState::kObstacle);
  for (double x : {3.5, 5.3, 8.0}) EXPECT_EQ(stateAt(lm, Vec2(x, 0.05)), CellState::kUnknown) << x;
}

TEST(LocalMapSensor, WaterIsKnownButNotTraversable) {
  World w = field();
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kCircle;
  pond.center = Vec2(5, 0);
  pond.radii = Vec2(1.5, 1.5);
  w.ground.push_back(pond);
  GroundRegion road = pond;
  road.ground = GroundClass::kAsphalt;
  road.center = Vec2(-5, 0);
  w.ground.push_back(road);
  const WorldRaster raster(w);
  const LocalMapSensor sensor(raster);
  const LocalMap m = sensor.sense(Vec2(0.05, 0.05));
  EXPECT_EQ(stateAt(m, Vec2(5.0, 0.0)), CellState::kObstacle);
  EXPECT_EQ(traversabilityAt(m, Vec2(5.0, 0.0)), 0.0f);
  // Water is flat: the ground beyond it is seen.
  EXPECT_EQ(stateAt(m, Vec2(7.5, 0.0)), CellState::kFree);
  EXPECT_FLOAT_EQ(traversabilityAt(m, Vec2(-5.0, 0.0)),
                  groundTraversability(GroundClass::kAsphalt));
}

TEST(LocalMapSensor, WorldEdgeAndMapSize) {
  // A robot 4 m from the world's edge: the map window runs past it, unknown there.
  const World w = field();
  const WorldRaster raster(w);
  LocalMapSensorConfig config;
  config.r_max = 5.0;
  config.size = 120;
  const LocalMapSensor sensor(raster, config);
  const LocalMap m = sensor.sense(Vec2(26.0, 0.0));
  EXPECT_EQ(m.width(), 120);
  EXPECT_EQ(stateAt(m, Vec2(29.5, 0.0)), CellState::kFree);
  EXPECT_EQ(stateAt(m, Vec2(30.5, 0.0)), CellState::kUnknown);
  EXPECT_EQ(stateAt(m, Vec2(21.5, 0.0)), CellState::kFree);
  EXPECT_EQ(stateAt(m, Vec2(20.5, 0.0)), CellState::kUnknown);  // beyond r_max = 5
}

}  // namespace
}  // namespace wildos_sim
