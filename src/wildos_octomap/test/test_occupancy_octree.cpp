// OccupancyOctree: a scan of a known wall gives occupied voxels at the wall, free
// voxels before it, unknown behind it; bad points are skipped; max range
// truncates beams; the .bt round trip keeps every voxel's state, and a save
// that fails (full disk) leaves the previous file as it was.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "file_size_limit.h"
#include "scan_fixture.h"
#include "wildos_octomap/occupancy_octree.h"

using namespace wildos_octomap;

namespace {

const Eigen::Vector3d kSensor(0.0, 0.0, 0.6);

OccupancyOctree scannedWall() {
  OccupancyOctree map;
  test::ScanConfig c;
  c.min_azimuth = -0.6;
  c.max_azimuth = 0.6;  // a fan toward the wall, dense enough to hit every voxel of its face
  c.rings = 60;
  map.insertScan(test::scan(test::wallScene(), kSensor, c), kSensor);
  return map;
}

}  // namespace

TEST(OccupancyOctree, WallIsOccupiedAndTheSpaceBeforeItFree) {
  const OccupancyOctree map = scannedWall();
  EXPECT_DOUBLE_EQ(map.resolution(), 0.1);
  for (double y : {-1.0, 0.0, 1.5})
    for (double z : {0.35, 0.6, 1.0}) {
      SCOPED_TRACE(testing::Message() << "y " << y << " z " << z);
      EXPECT_EQ(map.state({5.05, y, z}), VoxelState::kOccupied);  // the wall's face
      EXPECT_EQ(map.state({2.0, y * 0.4, z}), VoxelState::kFree);
      EXPECT_EQ(map.state({4.75, y, z}), VoxelState::kFree);      // right before it
      EXPECT_EQ(map.state({6.0, y, z}), VoxelState::kUnknown);    // behind it
    }
  EXPECT_EQ(map.state({-3.0, 0.0, 0.6}), VoxelState::kUnknown);  // no beam went back
  EXPECT_GT(map.memoryBytes(), 0u);
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> sizes;
  map.occupiedLeaves(centres, sizes);
  ASSERT_FALSE(centres.empty());
  for (const Eigen::Vector3d& c : centres)  // the wall's face or the ground
    EXPECT_TRUE((c.x() > 4.9 && c.x() < 5.2) || c.z() < 0.1) << c.transpose();
}

TEST(OccupancyOctree, NonFiniteAndHighPointsAreSkipped) {
  OccupancyOctree map;
  std::vector<Eigen::Vector3f> pts = {{3, 0, 0.5}, {NAN, 0, 0}, {1, INFINITY, 0}, {3, 1, 9.0}};
  const InsertStats s = map.insertScan(pts, kSensor);
  EXPECT_EQ(s.points, 4u);
  EXPECT_EQ(s.non_finite, 2u);
  EXPECT_EQ(s.inserted, 1u);  // z = 9 is over max_point_z
  EXPECT_EQ(map.state({3.05, 0.05, 0.55}), VoxelState::kOccupied);

  const size_t leaves = map.numLeaves();
  EXPECT_EQ(map.insertScan({}, kSensor).inserted, 0u);  // empty: nothing changes
  EXPECT_EQ(map.insertScan(pts, Eigen::Vector3d(NAN, 0, 0)).inserted, 0u);  // bad origin
  EXPECT_EQ(map.numLeaves(), leaves);
}

TEST(OccupancyOctree, MaxRangeTruncatesBeams) {
  OccupancyOctreeParams p;
  p.max_range = 10.0;
  OccupancyOctree map(p);
  Box3 changed;
  map.insertScan({{30.0f, 0.0f, 0.6f}}, kSensor, &changed);
  EXPECT_EQ(map.state({5.0, 0.0, 0.6}), VoxelState::kFree);
  EXPECT_EQ(map.state({30.05, 0.0, 0.65}), VoxelState::kUnknown);  // beyond max range: not a hit
  EXPECT_EQ(map.state({15.0, 0.0, 0.6}), VoxelState::kUnknown);
  ASSERT_FALSE(changed.empty);
  EXPECT_NEAR(changed.max.x(), 10.2, 1e-6);  // where the beam stopped, plus a margin
}

TEST(OccupancyOctree, BinaryRoundTripKeepsEveryVoxel) {
  const OccupancyOctree map = scannedWall();
  const std::string path = testing::TempDir() + "/wall.bt";
  ASSERT_TRUE(map.writeBinary(path));
  OccupancyOctreeParams p;
  p.resolution = 0.5;  // the file's resolution wins
  OccupancyOctree loaded(p);
  ASSERT_TRUE(loaded.readBinary(path));
  EXPECT_DOUBLE_EQ(loaded.resolution(), 0.1);
  size_t compared = 0;
  for (auto it = map.tree().begin_leafs(), end = map.tree().end_leafs(); it != end; ++it, ++compared) {
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    ASSERT_EQ(loaded.state(c), map.state(c)) << c.transpose();
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_EQ(loaded.state({6.0, 0.0, 0.5}), VoxelState::kUnknown);
  EXPECT_FALSE(loaded.readBinary(testing::TempDir() + "/does_not_exist.bt"));
  EXPECT_DOUBLE_EQ(loaded.resolution(), 0.1);  // unchanged after a failed read
  std::remove(path.c_str());
}

namespace {
std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

// The .bt is replaced atomically: a write that fails part way (here at the
// kernel's file size limit, which fails write() as a full disk does) leaves the
// previous file intact and no temporary file behind.
TEST(OccupancyOctree, BinarySaveOnAFullDiskKeepsTheOldFileAndLeavesNoTemp) {
  namespace fs = std::filesystem;
  const fs::path dir =  // the pid: a run of this test from another worktree has its own
      fs::path(testing::TempDir()) / ("octree_full_disk_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "map.bt").string();
  OccupancyOctree small;
  small.insertScan({{3.0f, 0.0f, 0.5f}}, kSensor);
  ASSERT_TRUE(small.writeBinary(path));
  const std::string old_bytes = readAll(path);
  ASSERT_FALSE(old_bytes.empty());
  const OccupancyOctree wall = scannedWall();
  for (rlim_t limit : {rlim_t(0), rlim_t(100), rlim_t(old_bytes.size())}) {
    SCOPED_TRACE(testing::Message() << "file size limit " << limit << " bytes");
    {
      test::FileSizeLimit full(limit);
      ASSERT_TRUE(full.ok());
      std::string error;
      EXPECT_FALSE(wall.writeBinary(path, &error));
      EXPECT_NE(error.find(path), std::string::npos) << error;
    }
    EXPECT_EQ(readAll(path), old_bytes) << "the previous .bt was damaged";
    EXPECT_FALSE(fs::exists(path + ".tmp")) << "a failed save left its temporary file";
  }
  ASSERT_TRUE(wall.writeBinary(path));
  OccupancyOctree loaded;
  ASSERT_TRUE(loaded.readBinary(path));
  EXPECT_EQ(loaded.state({5.05, 0.0, 0.6}), VoxelState::kOccupied);
  fs::remove_all(dir);
}

TEST(OccupancyOctree, MarkOccupiedNeedsNoRay) {
  OccupancyOctree map;
  Box3 changed;
  map.markOccupied({{2.05f, 1.05f, 0.25f}, {NAN, 0.0f, 0.0f}}, &changed);
  EXPECT_EQ(map.state({2.05, 1.05, 0.25}), VoxelState::kOccupied);
  EXPECT_EQ(map.state({1.0, 0.5, 0.25}), VoxelState::kUnknown);  // nothing cast on the way
  ASSERT_FALSE(changed.empty);
  EXPECT_NEAR(changed.min.x(), 1.85, 1e-6);
}
