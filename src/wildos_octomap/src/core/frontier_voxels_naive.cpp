#include "wildos_octomap/frontier_voxels_naive.h"

#include "wildos_octomap/column_state.h"

namespace wildos_octomap {

std::vector<SliceKey> frontierVoxelsNaive(const OccupancyOctree& map, const GroundLayer& layer) {
  std::vector<SliceKey> out;
  const octomap::OcTree& tree = map.tree();
  if (tree.size() == 0) return out;
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  const double res = tree.getResolution();
  auto state = [&](uint32_t kx, uint32_t ky) {
    return columnState(tree, layer, static_cast<uint16_t>(kx), static_cast<uint16_t>(ky));
  };
  // Key order (x major, then y): already SliceKey's sort order.
  for (uint32_t kx = clampedKey(x0, res); kx <= clampedKey(x1, res); ++kx)
    for (uint32_t ky = clampedKey(y0, res); ky <= clampedKey(y1, res); ++ky) {
      if (kx == 0 || ky == 0 || kx == 65535 || ky == 65535 || state(kx, ky) != Cell::kFree) continue;
      if (state(kx + 1, ky) == Cell::kUnknown || state(kx - 1, ky) == Cell::kUnknown ||
          state(kx, ky + 1) == Cell::kUnknown || state(kx, ky - 1) == Cell::kUnknown)
        out.push_back(SliceKey{static_cast<uint16_t>(kx), static_cast<uint16_t>(ky)});
    }
  return out;
}

}  // namespace wildos_octomap
