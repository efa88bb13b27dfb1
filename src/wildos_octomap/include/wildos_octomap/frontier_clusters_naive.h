// The reference of FrontierClusters: union-find over every pair of frontier
// voxels (O(n^2)), then the same tiling and size filter.
#pragma once

#include <vector>

#include "wildos_octomap/frontier_clusters.h"

namespace wildos_octomap {

std::vector<FrontierCluster> frontierClustersNaive(const std::vector<SliceKey>& keys, double resolution,
                                                   const FrontierClusterParams& params);

}  // namespace wildos_octomap
