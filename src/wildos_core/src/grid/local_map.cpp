#include "wildos_core/grid/local_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wildos {

LocalMap::LocalMap(int width, int height, double resolution, const Pose2D& origin,
                   std::vector<float> traversability, float obstacle_threshold)
    : width_(width), height_(height), resolution_(resolution), origin_(origin),
      traversability_(std::move(traversability)) {
  if (width <= 0 || height <= 0) {
    std::ostringstream msg;
    msg << "local map has zero size (" << width << " x " << height << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("local map resolution must be positive and finite");
  }
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.yaw)) {
    throw std::invalid_argument("local map origin is not finite");
  }
  // Beyond this, positions (doubles) near the map no longer resolve its cells: a map
  // at 1e300 m gave nodes whose cell indices overflowed int and wrote outside the
  // grid (found by test/stack_fuzz.test). 1e8 m still holds UTM and ECEF frames.
  if (std::abs(origin.x) > kMaxCoordinate || std::abs(origin.y) > kMaxCoordinate ||
      width * resolution > kMaxCoordinate || height * resolution > kMaxCoordinate) {
    std::ostringstream msg;
    msg << "local map at (" << origin.x << ", " << origin.y << ") m, " << width * resolution << " x "
        << height * resolution << " m, reaches beyond " << kMaxCoordinate << " m";
    throw std::invalid_argument(msg.str());
  }
  const size_t expected = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (traversability_.size() != expected) {
    std::ostringstream msg;
    msg << "local map data has " << traversability_.size() << " cells but " << width << " x "
        << height << " = " << expected << " were declared";
    throw std::invalid_argument(msg.str());
  }
  cos_yaw_ = std::cos(origin.yaw);
  sin_yaw_ = std::sin(origin.yaw);
  state_.resize(expected);
  for (size_t i = 0; i < expected; ++i) {
    float& t = traversability_[i];
    // NaN is how elevation mapping marks cells without returns: unknown.
    if (!(t >= 0.0f)) {
      t = kUnknown;
      state_[i] = CellState::kUnknown;
    } else {
      t = std::min(t, 1.0f);
      state_[i] = t < obstacle_threshold ? CellState::kObstacle : CellState::kFree;
    }
  }
}

LocalMap LocalMap::fromOccupancy(int width, int height, double resolution, const Pose2D& origin,
                                 const std::vector<int8_t>& occupancy, float obstacle_threshold) {
  std::vector<float> traversability(occupancy.size());
  for (size_t i = 0; i < occupancy.size(); ++i) {
    const int v = occupancy[i];
    if (v < -1 || v > 100) {
      std::ostringstream msg;
      msg << "occupancy value " << v << " at cell " << i << " is outside [-1, 100]";
      throw std::invalid_argument(msg.str());
    }
    traversability[i] = v < 0 ? kUnknown : 1.0f - static_cast<float>(v) / 100.0f;
  }
  return LocalMap(width, height, resolution, origin, std::move(traversability),
                  obstacle_threshold);
}

Eigen::Vector2d LocalMap::worldToGrid(const Eigen::Vector2d& p) const {
  const double dx = p.x() - origin_.x;
  const double dy = p.y() - origin_.y;
  return {(cos_yaw_ * dx + sin_yaw_ * dy) / resolution_,
          (-sin_yaw_ * dx + cos_yaw_ * dy) / resolution_};
}

Eigen::Vector2d LocalMap::gridToWorld(const Eigen::Vector2d& g) const {
  const double gx = g.x() * resolution_;
  const double gy = g.y() * resolution_;
  return {origin_.x + cos_yaw_ * gx - sin_yaw_ * gy, origin_.y + sin_yaw_ * gx + cos_yaw_ * gy};
}

Eigen::Vector2d LocalMap::cellCenter(int ix, int iy) const {
  return gridToWorld({ix + 0.5, iy + 0.5});
}

bool LocalMap::worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const {
  const Eigen::Vector2d g = worldToGrid(p);
  ix = static_cast<int>(std::floor(g.x()));
  iy = static_cast<int>(std::floor(g.y()));
  return inside(ix, iy);
}

bool LocalMap::contains(const Eigen::Vector2d& p) const {
  int ix, iy;
  return worldToCell(p, ix, iy);
}

Eigen::Vector2d LocalMap::boundsMin() const {
  Eigen::Vector2d lo = gridToWorld({0, 0});
  for (const Eigen::Vector2d& c : farCorners()) lo = lo.cwiseMin(c);
  return lo;
}

Eigen::Vector2d LocalMap::boundsMax() const {
  Eigen::Vector2d hi = gridToWorld({0, 0});
  for (const Eigen::Vector2d& c : farCorners()) hi = hi.cwiseMax(c);
  return hi;
}

std::array<Eigen::Vector2d, 3> LocalMap::farCorners() const {
  return {gridToWorld({double(width_), 0.0}), gridToWorld({0.0, double(height_)}),
          gridToWorld({double(width_), double(height_)})};
}

}  // namespace wildos
