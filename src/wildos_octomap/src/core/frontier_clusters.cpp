#include "wildos_octomap/frontier_clusters.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>

namespace wildos_octomap {

std::vector<FrontierCluster> FrontierClusters::compute(const std::vector<SliceKey>& keys,
                                                       double resolution) const {
  std::unordered_set<uint32_t> open;
  open.reserve(keys.size() * 2);
  for (const SliceKey& k : keys) open.insert(k.packed());
  std::vector<std::vector<SliceKey>> components;
  std::vector<SliceKey> stack;
  for (const SliceKey& seed : keys) {
    if (!open.erase(seed.packed())) continue;  // already in a component
    std::vector<SliceKey> component{seed};
    stack.assign(1, seed);
    while (!stack.empty()) {
      const SliceKey k = stack.back();
      stack.pop_back();
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const int x = k.x + dx, y = k.y + dy;
          if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x > 65535 || y > 65535) continue;
          const SliceKey n{static_cast<uint16_t>(x), static_cast<uint16_t>(y)};
          if (!open.erase(n.packed())) continue;
          component.push_back(n);
          stack.push_back(n);
        }
    }
    components.push_back(std::move(component));
  }
  return finishClusters(std::move(components), params_, resolution);
}

std::vector<FrontierCluster> finishClusters(std::vector<std::vector<SliceKey>> components,
                                            const FrontierClusterParams& params, double resolution) {
  std::vector<FrontierCluster> out;
  const double tile = params.split_size > 0.0 ? std::max(1.0, params.split_size / resolution) : 0.0;
  for (std::vector<SliceKey>& component : components) {
    if (component.size() < params.min_cluster_size) continue;
    std::map<std::pair<long, long>, std::vector<SliceKey>> pieces;  // tile -> keys
    for (const SliceKey& k : component) {
      // Tiles aligned with the metric origin (key 32768 is coordinate 0).
      const std::pair<long, long> t =
          tile > 0.0 ? std::make_pair(static_cast<long>(std::floor((k.x - 32768.0) / tile)),
                                      static_cast<long>(std::floor((k.y - 32768.0) / tile)))
                     : std::make_pair(0L, 0L);
      pieces[t].push_back(k);
    }
    for (auto& [t, piece] : pieces) {
      if (piece.size() < params.min_cluster_size) continue;
      FrontierCluster c;
      std::sort(piece.begin(), piece.end());
      c.keys = std::move(piece);
      for (const SliceKey& k : c.keys) {
        c.points.emplace_back(keyCentre(k.x, resolution), keyCentre(k.y, resolution));
        c.centroid += c.points.back();
      }
      c.centroid /= static_cast<double>(c.keys.size());
      out.push_back(std::move(c));
    }
  }
  std::sort(out.begin(), out.end(), [](const FrontierCluster& a, const FrontierCluster& b) {
    return a.keys.front() < b.keys.front();
  });
  return out;
}

}  // namespace wildos_octomap
