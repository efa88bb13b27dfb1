// SliceKey: an OctoMap key's (x, y) in the traversal slice, packed for hashing.
#pragma once

#include <cmath>
#include <cstdint>

namespace wildos_octomap {

struct SliceKey {
  uint16_t x = 0, y = 0;
  uint32_t packed() const { return (static_cast<uint32_t>(x) << 16) | y; }
  static SliceKey unpack(uint32_t k) {
    return {static_cast<uint16_t>(k >> 16), static_cast<uint16_t>(k & 0xffffu)};
  }
  bool operator==(const SliceKey& o) const { return x == o.x && y == o.y; }
  bool operator<(const SliceKey& o) const { return packed() < o.packed(); }
};

}  // namespace wildos_octomap

namespace wildos_octomap {

// The key of a coordinate along one axis, clamped to the tree's key range:
// OctoMap's coordToKey at depth 16 (same arithmetic, so the same voxel at
// boundaries), without its overflow.
inline uint16_t clampedKey(double coordinate, double resolution) {
  const double k = std::floor((1.0 / resolution) * coordinate) + 32768.0;  // tree_max_val
  if (!(k > 0.0)) return 0;
  if (k >= 65535.0) return 65535;
  return static_cast<uint16_t>(k);
}

// The centre coordinate of a key along one axis (OctoMap's keyToCoord at depth 16).
inline double keyCentre(uint16_t key, double resolution) {
  return (static_cast<double>(key) - 32768.0 + 0.5) * resolution;
}

}  // namespace wildos_octomap
