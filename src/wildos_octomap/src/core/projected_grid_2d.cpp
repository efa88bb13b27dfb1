#include "wildos_octomap/projected_grid_2d.h"

#include <algorithm>
#include <cmath>

#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

ProjectedGrid2D::ProjectedGrid2D(const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                                 double resolution)
    : resolution_(resolution) {
  kx0_ = clampedKey(min.x(), resolution);
  ky0_ = clampedKey(min.y(), resolution);
  const uint16_t kx1 = clampedKey(max.x(), resolution), ky1 = clampedKey(max.y(), resolution);
  width_ = std::max(0, kx1 - kx0_ + 1);
  height_ = std::max(0, ky1 - ky0_ + 1);
  origin_ = Eigen::Vector2d((kx0_ - 32768.0) * resolution, (ky0_ - 32768.0) * resolution);
  cells_.assign(static_cast<size_t>(width_) * height_, Cell::kUnknown);
}

bool ProjectedGrid2D::cellOf(const Eigen::Vector2d& p, int& x, int& y) const {
  if (!p.allFinite()) return false;
  x = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  y = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  return contains(x, y);
}

Eigen::Vector2d ProjectedGrid2D::centre(int x, int y) const {
  return origin_ + resolution_ * Eigen::Vector2d(x + 0.5, y + 0.5);
}

size_t ProjectedGrid2D::count(Cell c) const {
  return static_cast<size_t>(std::count(cells_.begin(), cells_.end(), c));
}

ProjectedGrid2D ProjectedGrid2D::project(const OccupancyOctree& map, const GroundLayer& layer,
                                         const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  const octomap::OcTree& tree = map.tree();
  const double res = tree.getResolution();
  ProjectedGrid2D grid(min, max, res);
  if (grid.cells_.empty()) return grid;
  const unsigned depth = tree.getTreeDepth();
  const uint16_t kx1 = static_cast<uint16_t>(grid.kx0_ + grid.width_ - 1);
  const uint16_t ky1 = static_cast<uint16_t>(grid.ky0_ + grid.height_ - 1);
  // Writes `c` over the cells a leaf covers (clipped to the window); occupied wins.
  auto paint = [&](const octomap::OcTreeKey& corner, unsigned leaf_depth, Cell c) {
    const uint32_t n = 1u << (depth - leaf_depth);
    const uint32_t ax = std::max<uint32_t>(corner[0], grid.kx0_), bx = std::min<uint32_t>(corner[0] + n - 1, kx1);
    const uint32_t ay = std::max<uint32_t>(corner[1], grid.ky0_), by = std::min<uint32_t>(corner[1] + n - 1, ky1);
    for (uint32_t y = ay; y <= by; ++y) {
      Cell* row = &grid.cells_[grid.index(0, static_cast<int>(y - grid.ky0_))];
      for (uint32_t x = ax; x <= bx; ++x) {
        Cell& cell = row[x - grid.kx0_];
        if (c == Cell::kOccupied || cell == Cell::kUnknown) cell = c;
      }
    }
  };
  const uint16_t f0 = clampedKey(layer.freeMinZ(), res), f1 = clampedKey(layer.freeMaxZ(), res);
  for (auto it = tree.begin_leafs_bbx(octomap::OcTreeKey(grid.kx0_, grid.ky0_, f0),
                                      octomap::OcTreeKey(kx1, ky1, f1)),
            end = tree.end_leafs_bbx();
       it != end; ++it)
    if (!tree.isNodeOccupied(*it)) paint(it.getIndexKey(), it.getDepth(), Cell::kFree);
  const uint16_t z0 = clampedKey(layer.bandMinZ(), res), z1 = clampedKey(layer.bandMaxZ(), res);
  for (auto it = tree.begin_leafs_bbx(octomap::OcTreeKey(grid.kx0_, grid.ky0_, z0),
                                      octomap::OcTreeKey(kx1, ky1, z1)),
            end = tree.end_leafs_bbx();
       it != end; ++it)
    if (tree.isNodeOccupied(*it)) paint(it.getIndexKey(), it.getDepth(), Cell::kOccupied);
  return grid;
}

}  // namespace wildos_octomap
