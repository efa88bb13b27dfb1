// The brute-force reference of FrontierVoxels: every key of the map's bounding
// box in the slice is tested with search(), no leaf iteration, no incremental state.
#pragma once

#include <vector>

#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

std::vector<SliceKey> frontierVoxelsNaive(const OccupancyOctree& map, const GroundLayer& layer);

}  // namespace wildos_octomap
