#include "wildos_octomap/projected_grid_2d_naive.h"

#include "wildos_octomap/frontier_voxels.h"
#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

ProjectedGrid2D projectNaive(const OccupancyOctree& map, const GroundLayer& layer,
                             const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  const octomap::OcTree& tree = map.tree();
  ProjectedGrid2D grid(min, max, tree.getResolution());
  const uint16_t kz = clampedKey(layer.sliceZ(), tree.getResolution());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const uint16_t kx = static_cast<uint16_t>(grid.keyX0() + x);
      const uint16_t ky = static_cast<uint16_t>(grid.keyY0() + y);
      if (columnOccupied(tree, layer, kx, ky)) {
        grid.set(x, y, Cell::kOccupied);
        continue;
      }
      const octomap::OcTreeNode* n = tree.search(octomap::OcTreeKey(kx, ky, kz));
      if (n && !tree.isNodeOccupied(n)) grid.set(x, y, Cell::kFree);
    }
  return grid;
}

}  // namespace wildos_octomap
