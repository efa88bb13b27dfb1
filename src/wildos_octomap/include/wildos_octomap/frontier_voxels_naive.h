// The brute-force reference of FrontierVoxels: every column of the map's
// bounding box and its four neighbours asked with columnState() (search() per
// voxel); no leaf iteration, no incremental state.
#pragma once

#include <vector>

#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

std::vector<SliceKey> frontierVoxelsNaive(const OccupancyOctree& map, const GroundLayer& layer);

}  // namespace wildos_octomap
