// ObstacleIndex: the ray caster of the simulated cameras and LiDAR — a coarse 2D grid
// over the World's obstacles (vertical prisms) and exact ray–prism intersection.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

struct RayHit {
  enum class Surface : uint8_t { kNone = 0, kGround, kObstacle };
  Surface surface = Surface::kNone;
  double distance = std::numeric_limits<double>::infinity();  // along the unit direction [m]
  int obstacle = -1;                                           // index into World::obstacles
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, facing the ray's origin side
  bool hit() const { return surface != Surface::kNone; }
};

// Exact intersection of a ray (unit direction) with one obstacle's solid, within
// (0, max_range]. A cylinder is its side and top cap, a box its four sides and top,
// a polyline one thin box per segment (sides, ends, top) of the polyline's
// thickness, lengthened by half the thickness so that the joints close as the
// rasteriser's rounded footprint does. A ray that starts inside the solid does not
// hit it (sensors sit outside obstacles).
bool intersectObstacle(const Obstacle& obstacle, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction, double max_range, double& distance,
                       Eigen::Vector3d& normal);

class ObstacleIndex {
 public:
  // cell_size: edge of the coarse grid's cells [m]; a few metres suits trees and walls.
  explicit ObstacleIndex(const World& world, double cell_size = 2.0);

  // Nearest hit within (0, max_range] of the obstacles and, when `ground`, of z = 0.
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range,
              bool ground = true) const;

  // Nearest obstacle hit within (0, max_range]; the renderer's inner loop, which
  // solves the ground plane itself and passes its distance as max_range.
  bool castObstacles(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     double max_range, double& distance, int& obstacle,
                     Eigen::Vector3d& normal) const;

  // Does any obstacle cut the ray within (0, max_range]? Stops at the first one
  // found (shadow rays).
  bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                double max_range) const;

  double cellSize() const { return cell_size_; }
  int cellsX() const { return nx_; }
  int cellsY() const { return ny_; }
  const Vec2& gridOrigin() const { return grid_origin_; }  // corner of cell (0, 0)
  double maxHeight() const { return max_height_; }          // of all obstacles [m]
  size_t primitiveCount() const { return prisms_.size(); }
  // Indices of the obstacles registered in coarse cell (cx, cy), sorted, unique.
  std::vector<int> obstaclesInCell(int cx, int cy) const;

 private:
  // A convex vertical prism from z = 0 to `height` over a circle or an oriented
  // rectangle; every obstacle is one prism or, for a polyline, several.
  struct Prism {
    double cx, cy;  // centre
    double ax, ay;  // unit axis of the rectangle's local x
    double hx, hy;  // half sizes; hx is the radius of a circle
    double height;
    int32_t obstacle;
    bool circle;
  };
  static void prismsOf(const Obstacle& obstacle, int32_t index, std::vector<Prism>& out);
  static bool intersectPrism(const Prism& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double max_range, double& distance, Eigen::Vector3d& normal);
  friend bool intersectObstacle(const Obstacle&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                                double, double&, Eigen::Vector3d&);

  // Calls visit(cell, t_enter, t_exit) for the cells that the ray's ground
  // projection crosses within [t_min, t_max], in order, while visit returns true.
  template <class Visit>
  void walk(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max,
            Visit&& visit) const;
  // The part of [0, max_range] in which the ray is below the tallest obstacle.
  bool heightWindow(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range,
                    double& t_min, double& t_max) const;

  double cell_size_ = 2.0;
  Vec2 grid_origin_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  double max_height_ = 0.0;
  std::vector<Prism> prisms_;
  // Compressed rows: cell c holds prism ids cell_items_[cell_start_[c] .. cell_start_[c + 1]).
  std::vector<uint32_t> cell_start_;
  std::vector<uint32_t> cell_items_;
  std::vector<float> cell_max_height_;  // lets rays pass over cells of low obstacles
};

}  // namespace wildos_sim
