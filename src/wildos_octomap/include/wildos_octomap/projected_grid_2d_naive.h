// The reference of ProjectedGrid2D::project: every cell asks the tree with
// search() for its slice voxel and its obstacle-band column.
#pragma once

#include "wildos_octomap/projected_grid_2d.h"

namespace wildos_octomap {

ProjectedGrid2D projectNaive(const OccupancyOctree& map, const GroundLayer& layer,
                             const Eigen::Vector2d& min, const Eigen::Vector2d& max);

}  // namespace wildos_octomap
