// ReferenceGoalTriangulator: Algorithms 6 and 7 read literally. Every kept view
// recomputes every particle's weight against every ray (O(views^2 N_p) over a
// mission). GoalTriangulator is held to it in the gtests and the benchmark uses
// it as the baseline. Same view rules, sampling and estimators as GoalTriangulator.
#pragma once

#include <deque>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/triangulation/robust_ray_intersection.h"
#include "wildos_core/triangulation/triangulation_params.h"
#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos {

class ReferenceGoalTriangulator {
 public:
  explicit ReferenceGoalTriangulator(
      const GoalTriangulatorParams& params = GoalTriangulatorParams());

  bool addView(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
               const MaskPixels& mask, double stamp);

  std::optional<Eigen::Vector3d> estimate() const { return estimate_; }
  std::optional<Eigen::Matrix3d> spread() const { return spread_; }
  std::optional<Eigen::Vector3d> rayWeightedMean() const { return mean_; }
  // Particles and weights of the kept views, oldest view first.
  const std::vector<Eigen::Vector3d>& particles() const { return all_particles_; }
  const std::vector<double>& weights() const { return weights_; }
  size_t numViews() const { return views_.size(); }

 private:
  struct View {
    CentroidRay ray;
    std::vector<Eigen::Vector3d> particles;
  };
  void recompute();

  GoalTriangulatorParams params_;
  std::mt19937 rng_;
  std::deque<View> views_;
  std::vector<Eigen::Vector3d> all_particles_;
  std::vector<double> weights_;
  std::optional<Eigen::Vector3d> estimate_, mean_;
  std::optional<Eigen::Matrix3d> spread_;
};

}  // namespace wildos
