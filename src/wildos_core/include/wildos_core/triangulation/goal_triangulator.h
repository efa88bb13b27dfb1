// GoalTriangulator: the coarse 3D position of the queried object from the object
// masks of many camera views (paper Sec. IV-D, Algorithms 6 and 7), updated view
// by view for a robot that keeps seeing the object beyond LiDAR range.
//
// Each kept view adds N_p particles (Algorithm 6) and one ray through its mask
// centroid. Algorithm 7 weights every particle by sum_i 1 / (d_ik + epsilon) over
// all rays. Recomputing that per view costs O(views^2 N_p) over a mission; here
// every particle keeps its weight, and a new view adds only its ray's term to the
// old particles and all rays' terms to its new particles, so a view costs
// O(views N_p) and gives the same estimate as the literal algorithm
// (ReferenceGoalTriangulator, checked in the gtests).
//
// At max_views the oldest view is dropped: its ray's term is subtracted from
// every remaining particle and its particles are overwritten by the new view's
// (storage is a ring of view slots). The weighted sums are re-accumulated from
// the per-particle weights on every update, in the same pass, so they never drift.
#pragma once

#include <cstddef>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/triangulation/lidar_localisation.h"
#include "wildos_core/triangulation/robust_ray_intersection.h"
#include "wildos_core/triangulation/triangulation_params.h"
#include "wildos_core/triangulation/triangulation_view.h"
#include "wildos_core/triangulation/weighted_moments.h"

namespace wildos {

class GoalTriangulator {
 public:
  // Throws std::invalid_argument on bad parameters (validate()).
  explicit GoalTriangulator(const GoalTriangulatorParams& params = GoalTriangulatorParams());

  // Offers a view (K, the optical frame's pose in the world, the mask pixels, its
  // time). Returns true when it is kept: the mask is non-empty and the camera
  // moved more than min_view_distance since the last kept view. An empty mask is
  // a normal "not seen" and is ignored (false). A malformed view (non-finite K or
  // pose, fx or fy <= 0, non-orthonormal rotation, non-finite pixel) throws
  // std::invalid_argument and leaves the state unchanged.
  bool addView(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
               const MaskPixels& mask, double stamp);
  void reset();  // forget every view (a new query); the sampler restarts from the seed

  // Nothing before the first kept view.
  std::optional<Eigen::Vector3d> estimate() const;
  // Covariance of estimate(): the weighted particle covariance for
  // kRayWeightedMean, the least-squares covariance for kRobustRayIntersection.
  std::optional<Eigen::Matrix3d> spread() const;
  // The estimator that produced estimate(): the robust one falls back to the
  // ray-weighted mean while fewer than two rays agree (e.g. a single view).
  TriangulationEstimator activeEstimator() const { return active_; }
  // Algorithm 7's estimate and particle covariance, whatever the estimator.
  std::optional<Eigen::Vector3d> rayWeightedMean() const;
  std::optional<Eigen::Matrix3d> particleCovariance() const;

  // Particles and their Algorithm-7 weights (for display), in storage order:
  // view slot s holds [s N_p, (s + 1) N_p).
  const std::vector<Eigen::Vector3d>& particles() const { return particles_; }
  const std::vector<double>& weights() const { return weights_; }
  size_t numViews() const { return rays_.size(); }
  // The kept views' centroid rays and stamps, oldest first.
  std::vector<CentroidRay> rays() const;
  std::vector<double> stamps() const;
  size_t numInlierViews() const { return robust_.ok ? robust_.inliers : 0; }

  // LiDAR fix with this triangulator's min_lidar_points (see lidar_localisation.h).
  std::optional<LidarFix> localiseWithLidar(const std::vector<Eigen::Vector3f>& points,
                                            const Eigen::Matrix3d& K,
                                            const Eigen::Isometry3d& T_world_optical,
                                            const MaskPixels& mask) const;

  const GoalTriangulatorParams& params() const { return params_; }
  // New parameters, the views kept (a live reconfiguration): the estimate is made again
  // with them at once. Throws std::invalid_argument (nothing changes) when they are
  // invalid or change what the stored views were made with (N_p, d_min, d_max, epsilon,
  // max_views, seed: a restart's business).
  void setParams(const GoalTriangulatorParams& params);

 private:
  size_t slotOrder(size_t i) const { return (oldest_ + i) % rays_.size(); }
  void updateEstimate();

  GoalTriangulatorParams params_;
  std::mt19937 rng_;
  std::vector<CentroidRay> rays_;  // per slot
  std::vector<double> stamps_;     // per slot
  size_t oldest_ = 0;              // slot to overwrite at the cap
  Eigen::Vector3d last_centre_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> particles_;
  std::vector<double> weights_;
  std::vector<Eigen::Vector3d> scratch_;
  WeightedMoments moments_;
  RayIntersection robust_;
  TriangulationEstimator active_ = TriangulationEstimator::kRayWeightedMean;
};

RayIntersectionParams rayIntersectionParams(const GoalTriangulatorParams& params);

}  // namespace wildos
