#include "wildos_octomap/projected_grid_2d_naive.h"

namespace wildos_octomap {

ProjectedGrid2D projectNaive(const OccupancyOctree& map, const GroundLayer& layer,
                             const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  const octomap::OcTree& tree = map.tree();
  ProjectedGrid2D grid(min, max, tree.getResolution());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      grid.set(x, y, columnState(tree, layer, static_cast<uint16_t>(grid.keyX0() + x),
                                 static_cast<uint16_t>(grid.keyY0() + y)));
  return grid;
}

}  // namespace wildos_octomap
