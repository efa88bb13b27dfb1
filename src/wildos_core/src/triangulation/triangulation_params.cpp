#include "wildos_core/triangulation/triangulation_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wildos {

void validate(const GoalTriangulatorParams& p) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("GoalTriangulatorParams: " + what);
  };
  if (p.N_p == 0) fail("N_p must be at least 1");
  if (!(std::isfinite(p.d_min) && std::isfinite(p.d_max) && p.d_min > 0.0 && p.d_min < p.d_max))
    fail("need 0 < d_min < d_max (finite)");
  if (!(std::isfinite(p.epsilon) && p.epsilon > 0.0)) fail("epsilon must be > 0");
  if (!(std::isfinite(p.min_view_distance) && p.min_view_distance >= 0.0))
    fail("min_view_distance must be >= 0");
  if (p.max_views == 0) fail("max_views must be at least 1");
  if (!(p.outlier_angle > 0.0 && p.outlier_angle < M_PI / 2)) fail("outlier_angle must be in (0, pi/2)");
  if (!(std::isfinite(p.angular_noise) && p.angular_noise > 0.0)) fail("angular_noise must be > 0");
  if (p.max_hypotheses == 0) fail("max_hypotheses must be at least 1");
}

const char* toString(TriangulationEstimator e) {
  switch (e) {
    case TriangulationEstimator::kRayWeightedMean: return "ray_weighted_mean";
    case TriangulationEstimator::kRobustRayIntersection: return "robust_ray_intersection";
  }
  return "?";
}

TriangulationEstimator estimatorFromString(const char* name) {
  const std::string s = name ? name : "";
  if (s == "paper" || s == "ray_weighted_mean") return TriangulationEstimator::kRayWeightedMean;
  if (s == "robust" || s == "robust_ray_intersection")
    return TriangulationEstimator::kRobustRayIntersection;
  throw std::invalid_argument("unknown estimator '" + s +
                              "' (known: paper, ray_weighted_mean, robust, robust_ray_intersection)");
}

}  // namespace wildos
