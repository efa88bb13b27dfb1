// Parameters of the goal triangulation (paper Sec. IV-D, Algorithms 6 and 7) and
// the choice of estimator. Defaults are the authors' values.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wildos {

enum class TriangulationEstimator {
  // Algorithm 7 as written: the mean of all particles weighted by
  // sum_i 1 / (distance to ray_i + epsilon). Biased toward the cameras when the
  // baseline is short (a particle is always close to its own view's ray).
  kRayWeightedMean,
  // Robust least-squares intersection of the mask-centroid rays: MSAC over ray
  // pairs picks the consistent rays, then Tukey-weighted IRLS on the angular
  // residual. Falls back to kRayWeightedMean while fewer than two rays agree.
  kRobustRayIntersection,
};

struct GoalTriangulatorParams {
  size_t N_p = 1000;               // particles per view (Algorithm 6)
  double d_min = 1.0;              // [m] particle depth range (Algorithm 6)
  double d_max = 100.0;            // [m]
  double epsilon = 1e-3;           // [m] in the weight 1 / (d_ik + epsilon) (Algorithm 7)
  double min_view_distance = 1.0;  // [m] a view is kept only after the camera moved more
  size_t max_views = 350;          // at the cap the oldest view is dropped
  size_t min_lidar_points = 150;   // LiDAR points in the mask needed for a LiDAR fix
  uint32_t seed = 0;               // particle sampling: same seed and views, same particles
  TriangulationEstimator estimator = TriangulationEstimator::kRobustRayIntersection;
  // Robust estimator only. [rad] Tukey cut-off: a ray whose bearing misses the
  // estimate by more than this has no influence (a false-positive mask).
  double outlier_angle = 0.052;  // 3 deg: several mask patches of a distant object
  // [rad] assumed bearing noise of a mask centroid; the floor of the covariance.
  double angular_noise = 0.0087;  // 0.5 deg
  size_t max_hypotheses = 300;    // ray pairs tried by MSAC (all pairs when fewer)
};

// Throws std::invalid_argument when a value is out of its domain.
void validate(const GoalTriangulatorParams& params);

const char* toString(TriangulationEstimator estimator);
// "paper" / "ray_weighted_mean" and "robust" / "robust_ray_intersection";
// throws std::invalid_argument on anything else.
TriangulationEstimator estimatorFromString(const char* name);

}  // namespace wildos
