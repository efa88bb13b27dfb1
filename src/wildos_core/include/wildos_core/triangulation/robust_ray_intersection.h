// Robust least-squares intersection of bearing rays: the point the mask-centroid
// rays of the consistent views point at, ignoring views whose mask lies on
// something else. Minimises sum_i rho(theta_i), theta_i the angle between ray i
// and the direction from its origin to the point, rho Tukey's biweight (a ray
// beyond the cut-off has no influence at all).
//
// 1. MSAC: the midpoint of the closest approach of ray pairs (all pairs, or
//    max_hypotheses random ones), in front of both cameras, scored by
//    sum_i min(theta_i, cut-off)^2; the best seeds step 2.
// 2. IRLS: minimise sum_i w_i |P_i (p - o_i)|^2 / r_i^2 (P_i = I - d_i d_i^T, so
//    each term is sin^2 theta_i), w_i Tukey's weight of theta_i, r_i the range,
//    both from the previous iterate; a 3x3 solve per iteration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos {

struct RayIntersectionParams {
  double outlier_angle = 0.052;   // [rad] Tukey cut-off
  double angular_noise = 0.0087;  // [rad] covariance floor of the bearing noise
  double d_min = 1.0;             // [m] hypotheses nearer than this to a camera are refused
  double d_max = 100.0;           // [m] the estimate is kept within d_max of the inlier cameras
  size_t max_hypotheses = 300;
  int iterations = 30;
  uint32_t seed = 0;  // for sampling pairs when there are more than max_hypotheses
};

struct RayIntersection {
  bool ok = false;  // false: fewer than two rays agree, or only near-parallel pairs
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // sigma^2 (sum_i w_i P_i / r_i^2)^-1, sigma^2 the weighted mean squared angular
  // residual (at least angular_noise^2): long along the rays when the baseline is short.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  size_t inliers = 0;  // rays within the cut-off at the solution
};

RayIntersection robustRayIntersection(const std::vector<CentroidRay>& rays,
                                      const RayIntersectionParams& params);

// Angle between the ray and the direction from its origin to p (pi when p is
// the origin).
double bearingError(const CentroidRay& ray, const Eigen::Vector3d& p);

}  // namespace wildos
