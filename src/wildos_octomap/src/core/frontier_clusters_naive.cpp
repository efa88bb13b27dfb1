#include <cstdlib>
#include <map>
#include <numeric>

#include "wildos_octomap/frontier_clusters_naive.h"

namespace wildos_octomap {

std::vector<FrontierCluster> frontierClustersNaive(const std::vector<SliceKey>& keys, double resolution,
                                                   const FrontierClusterParams& params) {
  // Every pair of voxels: joined when they touch (8-neighbourhood).
  std::vector<size_t> parent(keys.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  for (size_t i = 0; i < keys.size(); ++i)
    for (size_t j = i + 1; j < keys.size(); ++j)
      if (std::abs(keys[i].x - keys[j].x) <= 1 && std::abs(keys[i].y - keys[j].y) <= 1)
        parent[root(j)] = root(i);
  std::map<size_t, std::vector<SliceKey>> by_root;
  for (size_t i = 0; i < keys.size(); ++i) by_root[root(i)].push_back(keys[i]);
  std::vector<std::vector<SliceKey>> components;
  for (auto& [r, c] : by_root) components.push_back(std::move(c));
  return finishClusters(std::move(components), params, resolution);
}

}  // namespace wildos_octomap
