#include "wildos_octomap/column_state.h"

#include "wildos_octomap/slice_key.h"

namespace wildos_octomap {

Cell columnState(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky) {
  const double res = tree.getResolution();
  for (uint32_t kz = clampedKey(layer.bandMinZ(), res); kz <= clampedKey(layer.bandMaxZ(), res); ++kz) {
    const octomap::OcTreeNode* n = tree.search(octomap::OcTreeKey(kx, ky, static_cast<uint16_t>(kz)));
    if (n && tree.isNodeOccupied(n)) return Cell::kOccupied;
  }
  for (uint32_t kz = clampedKey(layer.freeMinZ(), res); kz <= clampedKey(layer.freeMaxZ(), res); ++kz) {
    const octomap::OcTreeNode* n = tree.search(octomap::OcTreeKey(kx, ky, static_cast<uint16_t>(kz)));
    if (n && !tree.isNodeOccupied(n)) return Cell::kFree;
  }
  return Cell::kUnknown;
}

}  // namespace wildos_octomap
