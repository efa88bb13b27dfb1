// LocalMap: the robot-centric rolling traversability map T^geo_t of the paper
// (Sec. IV-B), with unknown cells, placed in the fixed frame by a 2D pose.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wildos {

// Planar pose of a grid's cell (0, 0) corner in the fixed frame, like
// nav_msgs/MapMetaData::origin projected on the ground plane.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

enum class CellState : uint8_t { kUnknown = 0, kFree = 1, kObstacle = 2 };

class LocalMap {
 public:
  static constexpr float kUnknown = -1.0f;

  // [m] the farthest a map may reach from the frame's origin (the constructor throws).
  static constexpr double kMaxCoordinate = 1e8;

  LocalMap() = default;

  // traversability: row-major (x fastest), value in [0, 1] (1 = safe), or a
  // negative value / NaN for unknown. A known cell with traversability below
  // obstacle_threshold is an obstacle. Throws std::invalid_argument with a
  // message that names the problem when the sizes do not agree.
  LocalMap(int width, int height, double resolution, const Pose2D& origin,
           std::vector<float> traversability, float obstacle_threshold);

  // nav_msgs/OccupancyGrid semantics: 0 = safe ... 100 = lethal, -1 = unknown.
  // Throws std::invalid_argument on values outside [-1, 100] or a size mismatch.
  static LocalMap fromOccupancy(int width, int height, double resolution,
                                const Pose2D& origin, const std::vector<int8_t>& occupancy,
                                float obstacle_threshold);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Pose2D& origin() const { return origin_; }
  int index(int ix, int iy) const { return iy * width_ + ix; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }

  CellState state(int ix, int iy) const { return state_[index(ix, iy)]; }
  CellState state(int i) const { return state_[i]; }
  float traversability(int ix, int iy) const { return traversability_[index(ix, iy)]; }
  const std::vector<CellState>& states() const { return state_; }

  // World (fixed frame) <-> continuous cell coordinates (cell (i, j) spans [i, i+1)).
  Eigen::Vector2d worldToGrid(const Eigen::Vector2d& p) const;
  Eigen::Vector2d gridToWorld(const Eigen::Vector2d& g) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  // Cell containing p; false when p lies outside the map.
  bool worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const;
  bool contains(const Eigen::Vector2d& p) const;

  // Axis-aligned bounds of the (possibly rotated) map in the fixed frame.
  Eigen::Vector2d boundsMin() const;
  Eigen::Vector2d boundsMax() const;

 private:
  std::array<Eigen::Vector2d, 3> farCorners() const;  // the corners other than the origin

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.1;
  Pose2D origin_;
  double cos_yaw_ = 1.0;
  double sin_yaw_ = 0.0;
  std::vector<float> traversability_;
  std::vector<CellState> state_;
};

}  // namespace wildos
