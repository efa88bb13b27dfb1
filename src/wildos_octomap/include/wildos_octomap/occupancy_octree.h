// OccupancyOctree: an OctoMap OcTree built from LiDAR scans with their sensor
// origin: each point is an occupied endpoint and the ray to it is free space
// (OcTree::insertPointCloud, truncated at max_range). ROS-free; the plugin feeds
// it clouds already transformed into the fixed frame.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/octomap_system.h"

namespace wildos_octomap {

enum class VoxelState : unsigned char { kUnknown, kFree, kOccupied };

struct OccupancyOctreeParams {
  double resolution = 0.1;  // [m] voxel edge, like the local map's cells
  double max_range = 20.0;  // [m] beams are inserted up to here (< 0: whole beam)
  double prob_hit = 0.7;    // OctoMap's sensor model
  double prob_miss = 0.4;
  double clamp_min = 0.12;
  double clamp_max = 0.97;
  // Points above this height (fixed frame) are dropped before insertion:
  // canopy and building tops cost ray casts and never matter on the ground.
  double max_point_z = 2.5;  // [m]
  bool discretize = true;    // one ray per endpoint voxel (OctoMap's computeDiscreteUpdate)
};

// What one insertion did; bad points are counted, not inserted.
struct InsertStats {
  size_t points = 0;       // offered
  size_t inserted = 0;     // finite, under max_point_z
  size_t non_finite = 0;   // NaN / inf coordinates
  double ms = 0.0;         // wall time of the insertion
};

// An axis-aligned box of the map (metres), e.g. what one scan can have changed.
struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  bool empty = true;
  void extend(const Eigen::Vector3d& p);
  void extend(const Box3& other);
};

class OccupancyOctree {
 public:
  explicit OccupancyOctree(const OccupancyOctreeParams& params = OccupancyOctreeParams());
  // Deep copies (benchmarks time one step on a copy of a grown map).
  OccupancyOctree(const OccupancyOctree& other);
  OccupancyOctree& operator=(const OccupancyOctree& other);
  OccupancyOctree(OccupancyOctree&&) = default;
  OccupancyOctree& operator=(OccupancyOctree&&) = default;

  // Points and origin in the fixed frame. Returns what was inserted; `changed`
  // (if given) grows by the box the rays swept.
  InsertStats insertScan(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& origin,
                         Box3* changed = nullptr);

  // Marks the voxels at these points occupied, without ray casting: obstacles
  // known by other means than a return there (untraversable ground).
  void markOccupied(const std::vector<Eigen::Vector3f>& points, Box3* changed = nullptr);

  VoxelState state(const Eigen::Vector3d& p) const;
  // Centres of the occupied leaves (pruned leaves as one centre each) and their sizes.
  void occupiedLeaves(std::vector<Eigen::Vector3d>& centres, std::vector<double>& sizes) const;
  size_t numLeaves() const { return tree_->getNumLeafNodes(); }
  size_t memoryBytes() const { return tree_->memoryUsage(); }  // OcTree::memoryUsage()
  double resolution() const { return tree_->getResolution(); }
  const OccupancyOctreeParams& params() const { return params_; }

  // OctoMap's own compact binary format (.bt: free/occupied bits, max-likelihood).
  // Replaces the file atomically; false (the old file unchanged) on failure, with
  // the reason in *error if given.
  bool writeBinary(const std::string& path, std::string* error = nullptr) const;
  // Replaces the tree; false (tree unchanged) when the file is not a readable .bt.
  bool readBinary(const std::string& path);
  void clear() { tree_->clear(); }

  const octomap::OcTree& tree() const { return *tree_; }
  octomap::OcTree& tree() { return *tree_; }

 private:
  OccupancyOctreeParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace wildos_octomap
