// The state of one map column (x, y) at the ground layer, asked of the tree key
// by key with search(): the definition, and the naive references' building block.
#pragma once

#include <cstdint>

#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/octomap_system.h"

namespace wildos_octomap {

enum class Cell : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

Cell columnState(const octomap::OcTree& tree, const GroundLayer& layer, uint16_t kx, uint16_t ky);

}  // namespace wildos_octomap
