#include "wildos_sim/sensors/local_map_sensor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace wildos_sim {

LocalMapSensor::LocalMapSensor(const WorldRaster& raster, const LocalMapSensorConfig& config)
    : raster_(raster), config_(config) {
  const double circumference = 6.283185307179586 * (config_.r_max + config_.resolution);
  const size_t rays = static_cast<size_t>(
      std::ceil(circumference / (config_.ray_spacing * config_.resolution)));
  for (size_t k = 0; k < rays; ++k) {
    const double a = 6.283185307179586 * static_cast<double>(k) / static_cast<double>(rays);
    ray_cos_.push_back(std::cos(a));
    ray_sin_.push_back(std::sin(a));
  }
}

wildos::LocalMap LocalMapSensor::sense(const Vec2& position) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double res = config_.resolution;
  const int n = config_.size;
  const double h = config_.sensor_height;
  wildos::Pose2D origin;
  origin.x = std::floor(position.x() / res - n / 2) * res;
  origin.y = std::floor(position.y() / res - n / 2) * res;

  // The window's cells in the raster: both grids are axis aligned, so the raster
  // column depends on the map column only and the row on the map row only.
  std::vector<int> raster_x(n), raster_y(n);
  for (int k = 0; k < n; ++k) {
    raster_x[k] = static_cast<int>(
        std::floor((origin.x + (k + 0.5) * res - raster_.origin().x()) / raster_.resolution()));
    raster_y[k] = static_cast<int>(
        std::floor((origin.y + (k + 0.5) * res - raster_.origin().y()) / raster_.resolution()));
  }
  const size_t cells = static_cast<size_t>(n) * n;
  std::vector<float> height(cells, std::numeric_limits<float>::infinity());
  std::vector<float> ground_truth(cells, 0.0f);
  std::vector<uint8_t> in_raster(cells, 0);
  float tallest = 0.0f;
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      if (!raster_.inside(raster_x[ix], raster_y[iy])) continue;
      const size_t c = static_cast<size_t>(iy) * n + ix;
      height[c] = raster_.obstacleHeight(raster_x[ix], raster_y[iy]);
      ground_truth[c] = raster_.traversability(raster_x[ix], raster_y[iy]);
      in_raster[c] = 1;
      tallest = std::max(tallest, height[c]);
    }
  }

  std::vector<uint8_t> seen(cells, 0);
  const double gx = (position.x() - origin.x) / res, gy = (position.y() - origin.y) / res;
  const int start_x = static_cast<int>(std::floor(gx)), start_y = static_cast<int>(std::floor(gy));
  const double reach = config_.r_max / res + 1.0;  // [cells] farther cells cannot be within r_max
  for (size_t k = 0; k < ray_cos_.size(); ++k) {
    // Amanatides–Woo in cell units: t is the ground distance from the sensor [cells].
    const double dx = ray_cos_[k], dy = ray_sin_[k];
    int cx = start_x, cy = start_y;
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    const double dt_x = std::abs(dx) > 1e-12 ? 1.0 / std::abs(dx) : kInf;
    const double dt_y = std::abs(dy) > 1e-12 ? 1.0 / std::abs(dy) : kInf;
    double next_x = dt_x < kInf ? ((cx + (step_x > 0 ? 1 : 0)) - gx) / dx : kInf;
    double next_y = dt_y < kInf ? ((cy + (step_y > 0 ? 1 : 0)) - gy) / dy : kInf;
    double t_in = 0.0;
    // The steepest line of sight blocked so far, as a slope (dz / ground distance).
    double blocked_slope = -kInf;
    while (cx >= 0 && cy >= 0 && cx < n && cy < n && t_in <= reach) {
      const size_t c = static_cast<size_t>(cy) * n + cx;
      if (!in_raster[c]) break;  // nothing is known past the world's edge
      const double t_out = std::min(next_x, next_y);
      const double r_in = t_in * res, r_out = t_out * res;
      const double top = height[c];
      if (t_in == 0.0) {
        // The sensor's own cell: its ground is seen from above; it hides nothing.
        seen[c] = 1;
      } else {
        // The lowest line of sight that still touches the cell's top: above the
        // sensor the near edge, below it the far edge.
        const double slope = top >= h ? (top - h) / r_in : (top - h) / r_out;
        if (slope > blocked_slope) {
          seen[c] = 1;
          blocked_slope = slope;
        }
        // Past this, only obstacles taller than the window's tallest could show.
        if (h + blocked_slope * r_in >= tallest && blocked_slope >= 0) break;
      }
      t_in = t_out;
      if (next_x <= next_y) {
        cx += step_x;
        next_x += dt_x;
      } else {
        cy += step_y;
        next_y += dt_y;
      }
    }
  }

  std::vector<float> traversability(cells, wildos::LocalMap::kUnknown);
  const double r2 = (config_.r_max / res) * (config_.r_max / res);
  for (int iy = 0; iy < n; ++iy) {
    const double ey = iy + 0.5 - gy;
    for (int ix = 0; ix < n; ++ix) {
      const size_t c = static_cast<size_t>(iy) * n + ix;
      const double ex = ix + 0.5 - gx;
      if (seen[c] && ex * ex + ey * ey <= r2) traversability[c] = ground_truth[c];
    }
  }
  return wildos::LocalMap(n, n, res, origin, std::move(traversability),
                          config_.obstacle_threshold);
}

}  // namespace wildos_sim
