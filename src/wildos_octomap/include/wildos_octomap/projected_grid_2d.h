// ProjectedGrid2D: the octree projected onto a 2D free / occupied / unknown grid
// at the robot's ground layer (GroundLayer's column states; unknown is not
// free), in a window, at the tree's resolution and aligned with its keys. Built by iterating the tree's leaves in the window, so
// pruned free regions are written a block at a time.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/column_state.h"
#include "wildos_octomap/ground_layer.h"
#include "wildos_octomap/occupancy_octree.h"

namespace wildos_octomap {

class ProjectedGrid2D {
 public:
  ProjectedGrid2D() = default;
  // An all-unknown grid covering [min, max] (snapped outward to voxel keys).
  ProjectedGrid2D(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double resolution);

  // Projects `map` inside [min, max].
  static ProjectedGrid2D project(const OccupancyOctree& map, const GroundLayer& layer,
                                 const Eigen::Vector2d& min, const Eigen::Vector2d& max);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  size_t size() const { return cells_.size(); }
  // Lower-left corner of cell (0, 0).
  Eigen::Vector2d origin() const { return origin_; }
  uint16_t keyX0() const { return kx0_; }
  uint16_t keyY0() const { return ky0_; }

  Cell at(int x, int y) const { return cells_[index(x, y)]; }
  Cell at(size_t i) const { return cells_[i]; }
  void set(int x, int y, Cell c) { cells_[index(x, y)] = c; }
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // Cell of a point; false outside.
  bool cellOf(const Eigen::Vector2d& p, int& x, int& y) const;
  Eigen::Vector2d centre(int x, int y) const;
  size_t count(Cell c) const;

 private:
  double resolution_ = 0.1;
  uint16_t kx0_ = 0, ky0_ = 0;
  int width_ = 0, height_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<Cell> cells_;
};

}  // namespace wildos_octomap
