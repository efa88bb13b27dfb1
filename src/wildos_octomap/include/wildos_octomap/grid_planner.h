// GridPlanner: shortest paths with clearance on a ProjectedGrid2D. A cell is
// traversable when it is free and no occupied cell is within `clearance`
// (the robot's inscribed radius plus a margin); unknown is not traversable,
// except the disc of start_radius around the robot: it stands there, and the
// LiDAR (min range 0.5 m, mounted at 0.6 m) cannot see its own footprint.
// 8-connected moves cost their length. distancesFrom() is a Dijkstra from the
// robot to every cell (travel distance to all frontier clusters in one pass);
// astar() plans one start-goal pair; each is the other's reference in the tests.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/projected_grid_2d.h"

namespace wildos_octomap {

struct GridPlannerParams {
  double clearance = 0.35;    // [m]
  double start_radius = 0.8;  // [m]
};

struct DistanceField {
  std::vector<float> distance;  // [m], +inf where unreachable
  std::vector<int> parent;      // cell index, -1 at the start and where unreachable
  int start = -1;
  bool reachable(size_t i) const { return std::isfinite(distance[i]); }
};

class GridPlanner {
 public:
  // Keeps a reference: grid must outlive the planner.
  GridPlanner(const ProjectedGrid2D& grid, const Eigen::Vector2d& robot,
              const GridPlannerParams& params = GridPlannerParams());

  bool traversable(size_t i) const { return traversable_[i] != 0; }
  const ProjectedGrid2D& grid() const { return grid_; }

  // Dijkstra from the robot's cell; an empty field (start = -1) outside the grid.
  DistanceField distancesFrom() const;
  // Cell centres from the robot's cell to `goal_cell`, empty when unreachable.
  std::vector<Eigen::Vector2d> pathTo(const DistanceField& field, size_t goal_cell) const;
  // A* (octile heuristic) from the robot's cell; the path's length in `length`
  // (+inf and an empty path when unreachable).
  std::vector<Eigen::Vector2d> astar(size_t goal_cell, double& length) const;
  int startCell() const { return start_; }

 private:
  const ProjectedGrid2D& grid_;
  GridPlannerParams params_;
  std::vector<uint8_t> traversable_;
  int start_ = -1;
};

}  // namespace wildos_octomap
