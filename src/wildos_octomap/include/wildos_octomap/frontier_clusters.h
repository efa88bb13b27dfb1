// FrontierClusters: frontier voxels grouped into 8-connected components of the
// slice, each split along a tile grid of split_size so that one long frontier
// arc does not collapse into a single centroid far from any of its voxels.
// Pieces smaller than min_cluster_size voxels are dropped (beam gaps at long
// range leave single unknown voxels inside free space).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

struct FrontierClusterParams {
  size_t min_cluster_size = 8;  // [voxels]
  double split_size = 5.0;      // [m] tile edge; <= 0: whole components
};

struct FrontierCluster {
  std::vector<SliceKey> keys;      // sorted
  std::vector<Eigen::Vector2d> points;  // voxel centres, in the order of keys
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  size_t size() const { return keys.size(); }
};

class FrontierClusters {
 public:
  explicit FrontierClusters(const FrontierClusterParams& params = FrontierClusterParams())
      : params_(params) {}

  // `keys` as FrontierVoxels::keys() gives them; `resolution` of the tree.
  // Clusters come out ordered by their smallest key.
  std::vector<FrontierCluster> compute(const std::vector<SliceKey>& keys, double resolution) const;
  const FrontierClusterParams& params() const { return params_; }

 private:
  FrontierClusterParams params_;
};

// Splits components (lists of keys) into tiles, drops small pieces, fills in
// points and centroids: the step both implementations share.
std::vector<FrontierCluster> finishClusters(std::vector<std::vector<SliceKey>> components,
                                            const FrontierClusterParams& params, double resolution);

}  // namespace wildos_octomap
