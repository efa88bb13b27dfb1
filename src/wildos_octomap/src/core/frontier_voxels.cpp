#include "wildos_octomap/frontier_voxels.h"

#include <algorithm>

namespace wildos_octomap {

bool columnOccupied(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky) {
  const double res = tree.getResolution();
  const uint16_t z0 = clampedKey(layer.bandMinZ(), res), z1 = clampedKey(layer.bandMaxZ(), res);
  for (uint32_t kz = z0; kz <= z1; ++kz) {
    const octomap::OcTreeNode* n = tree.search(octomap::OcTreeKey(kx, ky, static_cast<uint16_t>(kz)));
    if (n && tree.isNodeOccupied(n)) return true;
  }
  return false;
}

bool isFrontierVoxel(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky) {
  const uint16_t kz = clampedKey(layer.sliceZ(), tree.getResolution());
  const octomap::OcTreeNode* n = tree.search(octomap::OcTreeKey(kx, ky, kz));
  if (!n || tree.isNodeOccupied(n)) return false;
  if (kx == 0 || ky == 0 || kx == 65535 || ky == 65535) return false;  // the key range's rim
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  bool unknown_next = false;
  for (int i = 0; i < 4 && !unknown_next; ++i) {
    const octomap::OcTreeKey k(static_cast<uint16_t>(kx + dx[i]), static_cast<uint16_t>(ky + dy[i]), kz);
    unknown_next = tree.search(k) == nullptr;
  }
  return unknown_next && !columnOccupied(tree, layer, kx, ky);
}

void FrontierVoxels::update(const OccupancyOctree& map, const Box3& region) {
  if (region.empty) return;
  const octomap::OcTree& tree = map.tree();
  const double res = tree.getResolution();
  const uint16_t x0 = clampedKey(region.min.x(), res), x1 = clampedKey(region.max.x(), res);
  const uint16_t y0 = clampedKey(region.min.y(), res), y1 = clampedKey(region.max.y(), res);
  const uint16_t kz = clampedKey(layer_.sliceZ(), res);
  for (auto it = keys_.begin(); it != keys_.end();) {
    const SliceKey k = SliceKey::unpack(*it);
    it = (k.x >= x0 && k.x <= x1 && k.y >= y0 && k.y <= y1) ? keys_.erase(it) : std::next(it);
  }
  const octomap::OcTreeKey kmin(x0, y0, kz), kmax(x1, y1, kz);
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(kmin, kmax), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) continue;
    // A pruned free leaf spans n x n slice voxels; only its rim can touch unknown space.
    const octomap::OcTreeKey corner = it.getIndexKey();
    const uint32_t n = 1u << (depth - it.getDepth());
    const uint32_t ax = std::max<uint32_t>(corner[0], x0), bx = std::min<uint32_t>(corner[0] + n - 1, x1);
    const uint32_t ay = std::max<uint32_t>(corner[1], y0), by = std::min<uint32_t>(corner[1] + n - 1, y1);
    for (uint32_t x = ax; x <= bx; ++x) {
      const bool x_rim = x == corner[0] || x == corner[0] + n - 1;
      for (uint32_t y = ay; y <= by; ++y) {
        if (!x_rim && y != corner[1] && y != corner[1] + n - 1) {
          y = corner[1] + n - 2;  // jump to the far rim
          continue;
        }
        if (isFrontierVoxel(tree, layer_, static_cast<uint16_t>(x), static_cast<uint16_t>(y)))
          keys_.insert(SliceKey{static_cast<uint16_t>(x), static_cast<uint16_t>(y)}.packed());
      }
    }
  }
}

void FrontierVoxels::recompute(const OccupancyOctree& map) {
  keys_.clear();
  double x0, y0, z0, x1, y1, z1;
  map.tree().getMetricMin(x0, y0, z0);
  map.tree().getMetricMax(x1, y1, z1);
  if (map.tree().size() == 0) return;
  Box3 all;
  all.extend(Eigen::Vector3d(x0, y0, z0));
  all.extend(Eigen::Vector3d(x1, y1, z1));
  update(map, all);
}

std::vector<SliceKey> FrontierVoxels::keys() const {
  std::vector<SliceKey> out;
  out.reserve(keys_.size());
  for (uint32_t k : keys_) out.push_back(SliceKey::unpack(k));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace wildos_octomap
