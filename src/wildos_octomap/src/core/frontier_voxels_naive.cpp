#include "wildos_octomap/frontier_voxels_naive.h"

#include "wildos_octomap/frontier_voxels.h"

namespace wildos_octomap {

std::vector<SliceKey> frontierVoxelsNaive(const OccupancyOctree& map, const GroundLayer& layer) {
  std::vector<SliceKey> out;
  const octomap::OcTree& tree = map.tree();
  if (tree.size() == 0) return out;
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  const double res = tree.getResolution();
  // Key order (x major, then y): already SliceKey's sort order.
  for (uint32_t kx = clampedKey(x0, res); kx <= clampedKey(x1, res); ++kx)
    for (uint32_t ky = clampedKey(y0, res); ky <= clampedKey(y1, res); ++ky)
      if (isFrontierVoxel(tree, layer, static_cast<uint16_t>(kx), static_cast<uint16_t>(ky)))
        out.push_back(SliceKey{static_cast<uint16_t>(kx), static_cast<uint16_t>(ky)});
  return out;
}

}  // namespace wildos_octomap
