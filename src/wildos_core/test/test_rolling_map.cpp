#include <gtest/gtest.h>

#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

TEST(RollingMap, RemembersCellsThatLeftTheSensorRange) {
  SyntheticScene scene;
  scene.walls = {{{-2.0, 6.0}, {2.0, 6.0}, 0.4}};
  RollingMap rolling;
  rolling.integrate(scene.sense({0.0, 0.0}, LocalMapSensor{}));
  // From (9, 0) the wall face at (0.5, 5.85) and the ground at (0.5, 5.5) lie
  // beyond the 10 m sensing circle but still inside the 20 m window.
  const LocalMap& fused = rolling.integrate(scene.sense({9.0, 0.0}, LocalMapSensor{}));
  int ix, iy;
  ASSERT_TRUE(fused.worldToCell({0.5, 5.85}, ix, iy));
  EXPECT_EQ(fused.state(ix, iy), CellState::kObstacle);
  ASSERT_TRUE(fused.worldToCell({0.5, 5.5}, ix, iy));
  EXPECT_EQ(fused.state(ix, iy), CellState::kFree);
  const LocalMap scan = scene.sense({9.0, 0.0}, LocalMapSensor{});
  ASSERT_TRUE(scan.worldToCell({0.5, 5.85}, ix, iy));
  EXPECT_EQ(scan.state(ix, iy), CellState::kUnknown);  // the bare scan has forgotten it
}

TEST(RollingMap, NewObservationsOverrideMemory) {
  SyntheticScene empty, rock;
  rock.circles = {{{2.0, 0.0}, 0.5}};
  RollingMap rolling;
  rolling.integrate(empty.sense({0.0, 0.0}, LocalMapSensor{}));
  const LocalMap& fused = rolling.integrate(rock.sense({0.5, 0.0}, LocalMapSensor{}));
  int ix, iy;
  ASSERT_TRUE(fused.worldToCell({1.6, 0.0}, ix, iy));
  EXPECT_EQ(fused.state(ix, iy), CellState::kObstacle);
}

TEST(RollingMap, RefusesAScanOfAnotherResolution) {
  RollingMap rolling;
  rolling.integrate(SyntheticScene().sense({0, 0}, LocalMapSensor{}));
  LocalMapSensor coarse;
  coarse.resolution = 0.2;
  coarse.size = 100;
  EXPECT_THROW(rolling.integrate(SyntheticScene().sense({0, 0}, coarse)), std::invalid_argument);
}
