// ProjectedGrid2D: the wall scan projects to occupied cells at the wall, free
// cells before it, unknown behind it; the leaf-based projection equals the
// per-cell reference.
#include <gtest/gtest.h>

#include "scan_fixture.h"
#include "wildos_octomap/projected_grid_2d.h"
#include "wildos_octomap/projected_grid_2d_naive.h"

using namespace wildos_octomap;

TEST(ProjectedGrid2D, WallScanProjects) {
  OccupancyOctree map;
  const Eigen::Vector3d sensor(0.0, 0.0, 0.6);
  map.insertScan(test::scan(test::wallScene(), sensor), sensor);
  const GroundLayer layer;
  const auto grid = ProjectedGrid2D::project(map, layer, {-8, -8}, {8, 8});
  EXPECT_EQ(grid.width(), 161);
  EXPECT_NEAR(grid.origin().x(), -8.0, 1e-9);
  int x, y;
  auto at = [&](double px, double py) {
    EXPECT_TRUE(grid.cellOf({px, py}, x, y));
    return grid.at(x, y);
  };
  EXPECT_EQ(at(5.05, 0.05), Cell::kOccupied);
  EXPECT_EQ(at(5.05, 2.55), Cell::kOccupied);
  EXPECT_EQ(at(3.05, 0.05), Cell::kFree);
  EXPECT_EQ(at(-3.05, 1.05), Cell::kFree);  // a full turn: free all around
  EXPECT_EQ(at(6.55, 0.05), Cell::kUnknown);  // behind the wall
  EXPECT_FALSE(grid.cellOf({9.0, 0.0}, x, y));
  EXPECT_GT(grid.count(Cell::kFree), grid.count(Cell::kOccupied));
}

TEST(ProjectedGrid2D, SameAsThePerCellReference) {
  test::Scene scene = test::wallScene();
  scene.boxes.push_back({Eigen::Vector3d(-4, 2, 0), Eigen::Vector3d(-3, 3, 1.5)});
  scene.boxes.push_back({Eigen::Vector3d(2, -6, 0), Eigen::Vector3d(2.5, -5, 0.4)});  // lower than the slice
  scene.boxes.push_back({Eigen::Vector3d(-2, -3, 1.2), Eigen::Vector3d(-1, -2, 3.0)});  // overhang above the band
  OccupancyOctree map;
  for (const Eigen::Vector3d& sensor : {Eigen::Vector3d(0, 0, 0.6), Eigen::Vector3d(-2, 1, 0.6)})
    map.insertScan(test::scan(scene, sensor), sensor);
  GroundLayer layer;
  const auto fast = ProjectedGrid2D::project(map, layer, {-12.3, -11.0}, {9.0, 10.7});
  const auto naive = projectNaive(map, layer, {-12.3, -11.0}, {9.0, 10.7});
  ASSERT_EQ(fast.width(), naive.width());
  ASSERT_EQ(fast.height(), naive.height());
  size_t differ = 0;
  for (size_t i = 0; i < fast.size(); ++i) differ += fast.at(i) != naive.at(i);
  EXPECT_EQ(differ, 0u);
  int x, y;
  size_t rock = 0;  // the low rock is in the obstacle band: its faces are occupied cells
  for (double px = 1.95; px < 2.6; px += 0.1)
    for (double py = -6.05; py < -4.9; py += 0.1)
      rock += fast.cellOf({px, py}, x, y) && fast.at(x, y) == Cell::kOccupied;
  EXPECT_GT(rock, 3u);
  ASSERT_TRUE(fast.cellOf({-1.45, -2.45}, x, y));
  EXPECT_NE(fast.at(x, y), Cell::kOccupied);  // the overhang is above the robot
}
