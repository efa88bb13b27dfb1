#include <gtest/gtest.h>

#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

TEST(SyntheticScene, AWallHidesWhatIsBehindIt) {
  SyntheticScene scene;
  scene.walls = {{{3.0, -2.0}, {3.0, 2.0}, 0.2}};
  const LocalMap map = scene.sense({0.05, 0.05}, LocalMapSensor{});
  int ix, iy;
  ASSERT_TRUE(map.worldToCell({1.5, 0.0}, ix, iy));
  EXPECT_EQ(map.state(ix, iy), CellState::kFree);
  ASSERT_TRUE(map.worldToCell({2.92, 0.0}, ix, iy));  // the wall's near face is seen
  EXPECT_EQ(map.state(ix, iy), CellState::kObstacle);
  ASSERT_TRUE(map.worldToCell({5.0, 0.0}, ix, iy));
  EXPECT_EQ(map.state(ix, iy), CellState::kUnknown);
  ASSERT_TRUE(map.worldToCell({5.0, 6.0}, ix, iy));  // past the wall's end: seen
  EXPECT_EQ(map.state(ix, iy), CellState::kFree);
}

TEST(SyntheticScene, SeesNothingBeyondRange) {
  const LocalMap map = SyntheticScene().sense({0.0, 0.0}, LocalMapSensor{});
  int ix, iy;
  ASSERT_TRUE(map.worldToCell({9.5, 0.0}, ix, iy));
  EXPECT_EQ(map.state(ix, iy), CellState::kFree);
  ASSERT_TRUE(map.worldToCell({9.0, 9.0}, ix, iy));  // 12.7 m away: a corner
  EXPECT_EQ(map.state(ix, iy), CellState::kUnknown);
}

TEST(SyntheticScene, MapOriginMovesByWholeCells) {
  const LocalMap map = SyntheticScene().sense({1.234, -5.678}, LocalMapSensor{});
  EXPECT_NEAR(std::remainder(map.origin().x, 0.1), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(map.origin().y, 0.1), 0.0, 1e-9);
  EXPECT_TRUE(map.contains({1.234, -5.678}));
}

TEST(SyntheticScene, WaterIsSeenAsAnObstacleThatDoesNotBlockTheView) {
  SyntheticScene scene;
  scene.patches = {{{4.0, 0.0}, 1.0, 0.0f}};
  const LocalMap map = scene.sense({0.0, 0.0}, LocalMapSensor{});
  const auto occ = toOccupancy(map);
  int ix, iy;
  ASSERT_TRUE(map.worldToCell({4.0, 0.0}, ix, iy));
  EXPECT_EQ(occ[map.index(ix, iy)], 100);
  ASSERT_TRUE(map.worldToCell({6.0, 0.0}, ix, iy));
  EXPECT_EQ(occ[map.index(ix, iy)], 0);
}

TEST(SyntheticScene, ForestKeepsTheRouteClear) {
  const auto route = meanderingRoute(100.0, 5.0, 50.0);
  const auto scene = SyntheticScene::forest(1, {-10, -20}, {110, 20}, 4.0, 0.4, route, 2.0);
  ASSERT_GT(scene.circles.size(), 100u);
  for (const auto& p : resampleRoute(route, 0.25)) EXPECT_FALSE(scene.occupied(p));
  EXPECT_NEAR(resampleRoute(route, 1.0).size(), 101.0, 2.0);
}
