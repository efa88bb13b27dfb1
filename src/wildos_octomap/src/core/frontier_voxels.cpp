#include "wildos_octomap/frontier_voxels.h"

#include <algorithm>

#include "wildos_octomap/projected_grid_2d.h"

namespace wildos_octomap {

void FrontierVoxels::update(const OccupancyOctree& map, const Box3& region) {
  if (region.empty) return;
  const double res = map.resolution();
  const uint16_t x0 = clampedKey(region.min.x(), res), x1 = clampedKey(region.max.x(), res);
  const uint16_t y0 = clampedKey(region.min.y(), res), y1 = clampedKey(region.max.y(), res);
  for (auto it = keys_.begin(); it != keys_.end();) {
    const SliceKey k = SliceKey::unpack(*it);
    it = (k.x >= x0 && k.x <= x1 && k.y >= y0 && k.y <= y1) ? keys_.erase(it) : std::next(it);
  }
  // One cell of margin so that every column of the region has its 4 neighbours.
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(res);
  const ProjectedGrid2D grid = ProjectedGrid2D::project(map, layer_, region.min.head<2>() - pad,
                                                        region.max.head<2>() + pad);
  for (int y = 1; y + 1 < grid.height(); ++y)
    for (int x = 1; x + 1 < grid.width(); ++x) {
      if (grid.at(x, y) != Cell::kFree) continue;
      if (grid.at(x + 1, y) == Cell::kUnknown || grid.at(x - 1, y) == Cell::kUnknown ||
          grid.at(x, y + 1) == Cell::kUnknown || grid.at(x, y - 1) == Cell::kUnknown)
        keys_.insert(SliceKey{static_cast<uint16_t>(grid.keyX0() + x), static_cast<uint16_t>(grid.keyY0() + y)}
                         .packed());
    }
}

void FrontierVoxels::recompute(const OccupancyOctree& map) {
  keys_.clear();
  if (map.tree().size() == 0) return;
  double x0, y0, z0, x1, y1, z1;
  map.tree().getMetricMin(x0, y0, z0);
  map.tree().getMetricMax(x1, y1, z1);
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
