// RollingMap: fuses successive robot-centric scans into a rolling local map the
// way elevation mapping does. A cell seen now takes the new value; a cell not
// seen now keeps its last value while it stays inside the moving window.
// Scans must share one resolution and have origins on the same cell lattice.
#pragma once

#include "wildos_core/grid/local_map.h"

namespace wildos {

class RollingMap {
 public:
  explicit RollingMap(float obstacle_threshold = 0.5f) : obstacle_threshold_(obstacle_threshold) {}

  // Returns the fused map, in the scan's window. Throws std::invalid_argument
  // when the scan's resolution or rotation differs from the previous one's.
  const LocalMap& integrate(const LocalMap& scan);
  const LocalMap& map() const { return map_; }

 private:
  float obstacle_threshold_;
  bool has_map_ = false;
  LocalMap map_;
};

}  // namespace wildos
