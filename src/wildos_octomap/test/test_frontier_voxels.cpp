// FrontierVoxels: frontier voxels are exactly the free ground-layer columns at
// the free/unknown boundary (hand-built map), and the incremental, leaf-based
// update agrees with the brute-force scan over every key after a drive of scans.
#include <set>

#include <gtest/gtest.h>

#include "scan_fixture.h"
#include "wildos_octomap/frontier_voxels.h"
#include "wildos_octomap/frontier_voxels_naive.h"
#include "wildos_octomap/column_state.h"

using namespace wildos_octomap;

namespace {

const GroundLayer kLayer;

// Marks the column at (x, y): free up to the robot's height, or free under an
// occupied voxel above the free band.
void setColumn(OccupancyOctree& map, double x, double y, bool occupied) {
  for (double z = kLayer.bandMinZ(); z < kLayer.bandMaxZ(); z += 0.1)
    map.tree().updateNode(octomap::point3d(x, y, z), occupied && z > 0.5);
}

uint16_t key(double c) { return clampedKey(c, 0.1); }

}  // namespace

TEST(FrontierVoxels, OnlyAtTheFreeUnknownBoundary) {
  OccupancyOctree map;
  // A known free square [0, 2) x [0, 2): its rim borders unknown space.
  for (double x = 0.05; x < 2.0; x += 0.1)
    for (double y = 0.05; y < 2.0; y += 0.1) setColumn(map, x, y, false);
  // An obstacle column on the rim (occupied above the slice, free at it): not a frontier.
  setColumn(map, 0.05, 1.05, true);
  FrontierVoxels frontier(kLayer);
  frontier.recompute(map);
  std::set<std::pair<int, int>> got;
  for (const SliceKey& k : frontier.keys()) got.insert({k.x, k.y});
  std::set<std::pair<int, int>> want;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      if ((i == 0 || j == 0 || i == 19 || j == 19) && !(i == 0 && j == 10))
        want.insert({key(0.05 + 0.1 * i), key(0.05 + 0.1 * j)});
  EXPECT_EQ(got, want);
  EXPECT_EQ(frontier.keys(), frontierVoxelsNaive(map, kLayer));

  // Fill the unknown ring around the square with free space: the old rim is
  // interior now and the new rim is the frontier.
  for (double x = -0.05; x < 2.1; x += 0.1)
    for (double y : {-0.05, 2.05}) setColumn(map, x, y, false);
  for (double y = -0.05; y < 2.1; y += 0.1)
    for (double x : {-0.05, 2.05}) setColumn(map, x, y, false);
  Box3 region;
  region.extend(Eigen::Vector3d(-0.3, -0.3, 0));
  region.extend(Eigen::Vector3d(2.3, 2.3, 1));
  frontier.update(map, region);
  for (const SliceKey& k : frontier.keys()) {
    const bool outer = k.x == key(-0.05) || k.x == key(2.05) || k.y == key(-0.05) || k.y == key(2.05);
    EXPECT_TRUE(outer) << k.x << " " << k.y;
  }
  EXPECT_EQ(frontier.size(), 4u * 22u - 4u);
  EXPECT_EQ(frontier.keys(), frontierVoxelsNaive(map, kLayer));
}

TEST(FrontierVoxels, EachFrontierVoxelIsFreeWithAnUnknownNeighbour) {
  OccupancyOctree map;
  const Eigen::Vector3d sensor(0.0, 0.0, 0.6);
  map.insertScan(test::scan(test::wallScene(), sensor), sensor);
  FrontierVoxels frontier(kLayer);
  frontier.recompute(map);
  ASSERT_GT(frontier.size(), 100u);
  for (const SliceKey& k : frontier.keys()) {
    ASSERT_EQ(columnState(map.tree(), kLayer, k.x, k.y), Cell::kFree);
    int unknown = 0;
    for (const auto& [dx, dy] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      unknown += columnState(map.tree(), kLayer, static_cast<uint16_t>(k.x + dx),
                             static_cast<uint16_t>(k.y + dy)) == Cell::kUnknown;
    EXPECT_GT(unknown, 0);
  }
}

TEST(FrontierVoxels, IncrementalUpdateMatchesTheBruteForceScan) {
  test::Scene scene = test::wallScene();
  scene.boxes.push_back({Eigen::Vector3d(-4, 2, 0), Eigen::Vector3d(-3, 3, 1.5)});
  scene.boxes.push_back({Eigen::Vector3d(2, -6, 0), Eigen::Vector3d(2.5, -5, 0.4)});  // a low rock
  OccupancyOctreeParams p;
  p.max_range = 12.0;
  OccupancyOctree map(p);
  FrontierVoxels frontier(kLayer);
  for (int step = 0; step < 5; ++step) {
    const Eigen::Vector3d sensor(-2.0 + 1.5 * step, -1.0 + 0.5 * step, 0.6);
    Box3 changed;
    map.insertScan(test::scan(scene, sensor), sensor, &changed);
    frontier.update(map, changed);
    ASSERT_EQ(frontier.keys(), frontierVoxelsNaive(map, kLayer)) << "step " << step;
  }
  EXPECT_GT(frontier.size(), 100u);
}
