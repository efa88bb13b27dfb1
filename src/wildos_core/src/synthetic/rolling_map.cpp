#include "wildos_core/synthetic/rolling_map.h"

#include <cmath>
#include <stdexcept>

namespace wildos {

const LocalMap& RollingMap::integrate(const LocalMap& scan) {
  if (!has_map_) {
    map_ = scan;
    has_map_ = true;
    return map_;
  }
  const double res = scan.resolution();
  if (std::abs(res - map_.resolution()) > 1e-9 ||
      std::abs(scan.origin().yaw - map_.origin().yaw) > 1e-9) {
    throw std::invalid_argument("rolling map: scans differ in resolution or rotation");
  }
  // Offset of the new window in cells of the old one (whole cells by contract).
  const Eigen::Vector2d shift = map_.worldToGrid(scan.gridToWorld({0.0, 0.0}));
  const int sx = static_cast<int>(std::lround(shift.x()));
  const int sy = static_cast<int>(std::lround(shift.y()));
  std::vector<float> fused(static_cast<size_t>(scan.width()) * scan.height());
  for (int iy = 0; iy < scan.height(); ++iy) {
    for (int ix = 0; ix < scan.width(); ++ix) {
      const int i = scan.index(ix, iy);
      float t = scan.state(i) == CellState::kUnknown ? LocalMap::kUnknown : scan.traversability(ix, iy);
      const int ox = ix + sx, oy = iy + sy;
      if (t < 0.0f && map_.inside(ox, oy) && map_.state(ox, oy) != CellState::kUnknown) {
        t = map_.traversability(ox, oy);
      }
      fused[i] = t;
    }
  }
  map_ = LocalMap(scan.width(), scan.height(), res, scan.origin(), std::move(fused),
                  obstacle_threshold_);
  return map_;
}

}  // namespace wildos
