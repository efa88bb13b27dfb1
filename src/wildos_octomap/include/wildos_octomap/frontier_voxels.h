// FrontierVoxels: the known free voxels of the traversal slice (GroundLayer)
// that have an unknown (never observed) 4-neighbour in the slice and whose
// column has no occupied voxel in the obstacle band. Kept incrementally: after
// a scan only the box it swept is scanned again (the scan cannot have changed a
// voxel's state, or a neighbour's, outside it). frontierVoxelsNaive() is the
// brute-force reference over every key of the map.
#pragma once

#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

class FrontierVoxels {
 public:
  explicit FrontierVoxels(const GroundLayer& layer = GroundLayer()) : layer_(layer) {}

  // Re-examines the slice inside `region` (only x, y are used).
  void update(const OccupancyOctree& map, const Box3& region);
  // Everything again (after loading a map).
  void recompute(const OccupancyOctree& map);
  void clear() { keys_.clear(); }

  size_t size() const { return keys_.size(); }
  // Sorted, so that clustering and tests are deterministic.
  std::vector<SliceKey> keys() const;
  const GroundLayer& layer() const { return layer_; }
  void setLayer(const GroundLayer& layer) { layer_ = layer; }

 private:
  GroundLayer layer_;
  std::unordered_set<uint32_t> keys_;  // SliceKey::packed()
};

// Shared by the fast and the naive scan: one slice voxel's frontier test.
bool isFrontierVoxel(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky);
// True when some voxel of column (kx, ky) in the obstacle band is occupied.
bool columnOccupied(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky);

}  // namespace wildos_octomap
