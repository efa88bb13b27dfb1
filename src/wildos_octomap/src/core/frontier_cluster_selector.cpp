#include "wildos_octomap/frontier_cluster_selector.h"

#include <limits>

namespace wildos_octomap {

std::optional<FrontierChoice> FrontierClusterSelector::select(
    const std::vector<FrontierCluster>& clusters, const ProjectedGrid2D& grid,
    const DistanceField& field, const Eigen::Vector2d& goal,
    const std::vector<Eigen::Vector2d>& blacklisted_regions, double blacklist_radius,
    std::vector<double>* costs, const std::optional<Eigen::Vector2d>& previous) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTie = 1e-3;  // [m]
  std::optional<FrontierChoice> best, kept;  // kept: the cheapest candidate near `previous`
  const double keep2 = params_.keep_radius * params_.keep_radius;
  if (costs) costs->assign(clusters.size(), kInf);
  const double r2 = blacklist_radius * blacklist_radius;
  for (size_t c = 0; c < clusters.size(); ++c) {
    for (const Eigen::Vector2d& p : clusters[c].points) {
      bool blacklisted = false;
      for (const Eigen::Vector2d& b : blacklisted_regions) blacklisted = blacklisted || (p - b).squaredNorm() <= r2;
      int x, y;
      if (blacklisted || !grid.cellOf(p, x, y)) continue;
      const size_t cell = grid.index(x, y);
      if (field.distance.size() != grid.size() || !field.reachable(cell)) continue;
      const double travel = field.distance[cell];
      const double cost = params_.w_travel * travel + params_.w_goal * (p - goal).norm();
      if (costs && cost < (*costs)[c]) (*costs)[c] = cost;
      // Ties (every voxel straight toward the goal costs the same with equal
      // weights) go to the farther voxel: it ends more of the way.
      const bool better = !best || cost < best->cost - kTie || (cost <= best->cost + kTie && travel > best->travel);
      if (better) best = FrontierChoice{c, p, cell, cost, travel};
      if (previous && (p - *previous).squaredNorm() <= keep2 && (!kept || cost < kept->cost))
        kept = FrontierChoice{c, p, cell, cost, travel};
    }
  }
  if (kept && kept->cost <= best->cost + params_.switch_margin) return kept;
  return best;
}

}  // namespace wildos_octomap
