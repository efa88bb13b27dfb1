// FrontierVoxels: the frontier of the ground layer. A frontier voxel is a known
// free voxel of the free band whose column is traversable (GroundLayer) and
// has a 4-neighbour column that is unknown; it is kept as its column's key.
// Kept incrementally: after a scan only the box it swept (plus one cell) is
// projected again with ProjectedGrid2D, because a scan changes no column
// outside it. frontierVoxelsNaive() is the brute-force reference.
#pragma once

#include <unordered_set>
#include <vector>

#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

class FrontierVoxels {
 public:
  explicit FrontierVoxels(const GroundLayer& layer = GroundLayer()) : layer_(layer) {}

  // Re-examines the columns inside `region` (only x, y are used).
  void update(const OccupancyOctree& map, const Box3& region);
  // Everything again (after loading a map).
  void recompute(const OccupancyOctree& map);
  void clear() { keys_.clear(); }

  size_t size() const { return keys_.size(); }
  // Sorted, so that clustering and tests are deterministic.
  std::vector<SliceKey> keys() const;
  const GroundLayer& layer() const { return layer_; }

 private:
  GroundLayer layer_;
  std::unordered_set<uint32_t> keys_;  // SliceKey::packed()
};

}  // namespace wildos_octomap
