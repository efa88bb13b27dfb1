#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/grid/local_map.h"

using wildos::CellState;
using wildos::LocalMap;
using wildos::Pose2D;

TEST(LocalMap, ReadsOccupancyGridSemantics) {
  const std::vector<int8_t> occ{0, 30, 70, 100, -1, 0};
  const LocalMap map = LocalMap::fromOccupancy(3, 2, 0.1, Pose2D{}, occ, 0.5f);
  EXPECT_EQ(map.state(0, 0), CellState::kFree);
  EXPECT_FLOAT_EQ(map.traversability(1, 0), 0.7f);
  EXPECT_EQ(map.state(2, 0), CellState::kObstacle);  // 70 -> traversability 0.3 < 0.5
  EXPECT_EQ(map.state(0, 1), CellState::kObstacle);
  EXPECT_EQ(map.state(1, 1), CellState::kUnknown);
}

TEST(LocalMap, TreatsNanAsUnknown) {
  const LocalMap map(2, 1, 0.1, Pose2D{}, {NAN, 1.0f}, 0.5f);
  EXPECT_EQ(map.state(0, 0), CellState::kUnknown);
  EXPECT_EQ(map.state(1, 0), CellState::kFree);
}

TEST(LocalMap, RejectsMisSizedZeroSizedAndOutOfRangeData) {
  EXPECT_THROW(LocalMap::fromOccupancy(3, 3, 0.1, Pose2D{}, std::vector<int8_t>(8, 0), 0.5f),
               std::invalid_argument);
  EXPECT_THROW(LocalMap::fromOccupancy(0, 3, 0.1, Pose2D{}, {}, 0.5f), std::invalid_argument);
  EXPECT_THROW(LocalMap::fromOccupancy(1, 1, 0.0, Pose2D{}, {0}, 0.5f), std::invalid_argument);
  EXPECT_THROW(LocalMap::fromOccupancy(1, 1, 0.1, Pose2D{}, {101}, 0.5f), std::invalid_argument);
  EXPECT_THROW(LocalMap(1, 1, 0.1, Pose2D{NAN, 0, 0}, {1.0f}, 0.5f), std::invalid_argument);
}

// A finite origin too far out (the fuzzer's 1e300 m) once gave graph nodes whose cell
// indices overflowed int and wrote outside the grid: such maps are refused whole.
TEST(LocalMap, RejectsMapsReachingBeyondTheFramesRange) {
  const std::vector<float> free(100, 1.0f);
  for (double far : {1e300, -1e300, 1e12, 1.0001e8}) {
    EXPECT_THROW(LocalMap(10, 10, 0.1, Pose2D{far, 0, 0}, free, 0.5f), std::invalid_argument) << far;
    EXPECT_THROW(LocalMap(10, 10, 0.1, Pose2D{0, far, 0}, free, 0.5f), std::invalid_argument) << far;
  }
  EXPECT_THROW(LocalMap(10, 10, 1e8, Pose2D{}, free, 0.5f), std::invalid_argument);  // 1e9 m wide
  // UTM northings (up to 1e7 m) and ordinary maps stay usable.
  const LocalMap utm(10, 10, 0.1, Pose2D{5e5, 9.9e6, 0.3}, free, 0.5f);
  EXPECT_EQ(utm.state(9, 9), CellState::kFree);
}

TEST(LocalMap, PlacesRotatedCellsInTheFixedFrame) {
  const LocalMap map(10, 4, 0.5, Pose2D{2.0, 1.0, M_PI / 2}, std::vector<float>(40, 1.0f), 0.5f);
  const Eigen::Vector2d c = map.cellCenter(0, 0);
  EXPECT_NEAR(c.x(), 2.0 - 0.25, 1e-9);
  EXPECT_NEAR(c.y(), 1.0 + 0.25, 1e-9);
  int ix, iy;
  ASSERT_TRUE(map.worldToCell(map.cellCenter(7, 3), ix, iy));
  EXPECT_EQ(ix, 7);
  EXPECT_EQ(iy, 3);
  EXPECT_FALSE(map.contains({2.5, 1.0}));  // the map extends along +y from its origin
  EXPECT_NEAR(map.boundsMin().x(), 0.0, 1e-9);
  EXPECT_NEAR(map.boundsMax().y(), 6.0, 1e-9);
}
