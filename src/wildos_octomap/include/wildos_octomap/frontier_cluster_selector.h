// FrontierClusterSelector: classic goal-biased frontier exploration. A cluster
// costs  J = w_travel * d_travel(v) + w_goal * ||v - goal||  at its best voxel v,
// with d_travel the robot's travel distance over the projected 2D free space
// (a GridPlanner DistanceField). Voxels that are unreachable, outside the grid,
// or within blacklist_radius of a blacklisted region are not candidates; the
// cluster with the least J wins and its best voxel is the target.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "wildos_octomap/frontier_clusters.h"
#include "wildos_octomap/grid_planner.h"

namespace wildos_octomap {

struct FrontierSelectorParams {
  double w_travel = 1.0;  // weight of the travel distance
  double w_goal = 1.0;    // weight of the cluster-to-goal distance
  // Commitment: a candidate within keep_radius of the previous target is kept
  // unless another is cheaper by more than switch_margin. Without it the robot
  // oscillates between two frontiers whose costs swap as it drives, and never
  // stands still long enough to be blacklisted.
  double keep_radius = 1.5;    // [m]
  double switch_margin = 5.0;  // [m] of cost J
};

struct FrontierChoice {
  size_t cluster = 0;                          // index into the clusters given
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // its best voxel's centre
  size_t target_cell = 0;                       // that voxel's cell in the grid
  double cost = 0.0, travel = 0.0;             // J and d_travel at the target
};

class FrontierClusterSelector {
 public:
  explicit FrontierClusterSelector(const FrontierSelectorParams& params = FrontierSelectorParams())
      : params_(params) {}

  // J per cluster (+inf without a candidate voxel) in `costs` when given.
  // `previous`: the last target, for commitment (none: the cheapest wins).
  std::optional<FrontierChoice> select(const std::vector<FrontierCluster>& clusters,
                                       const ProjectedGrid2D& grid, const DistanceField& field,
                                       const Eigen::Vector2d& goal,
                                       const std::vector<Eigen::Vector2d>& blacklisted_regions,
                                       double blacklist_radius,
                                       std::vector<double>* costs = nullptr,
                                       const std::optional<Eigen::Vector2d>& previous = std::nullopt) const;

 private:
  FrontierSelectorParams params_;
};

}  // namespace wildos_octomap
