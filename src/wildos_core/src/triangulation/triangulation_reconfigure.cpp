#include "wildos_core/triangulation/triangulation_reconfigure.h"

#include <stdexcept>

namespace wildos {

TriangulationTuning triangulationTuning(const GoalTriangulatorParams& p, const EstimateConfirmationParams& c,
                                        int min_inlier_views, bool confirm_lidar_goals) {
  TriangulationTuning t;
  // The short names the YAML uses (estimatorFromString reads both).
  t.estimator = p.estimator == TriangulationEstimator::kRobustRayIntersection ? "robust" : "paper";
  t.outlier_angle = p.outlier_angle;
  t.min_inlier_views = min_inlier_views;
  t.confirm_misses = static_cast<int>(c.confirm_misses);
  t.confirm_min_range = c.confirm_min_range;
  t.confirm_range = c.confirm_range;
  t.reject_radius = c.reject_radius;
  t.approach_progress = c.approach_progress;
  t.confirm_lidar_goals = confirm_lidar_goals;
  return t;
}

TunedTriangulationParams tunedTriangulationParams(const GoalTriangulatorParams& triangulator,
                                                  const EstimateConfirmationParams& confirmation,
                                                  const TriangulationTuning& t) {
  TunedTriangulationParams out{triangulator, confirmation};
  out.triangulator.estimator = estimatorFromString(t.estimator.c_str());  // throws on an unknown name
  out.triangulator.outlier_angle = t.outlier_angle;
  validate(out.triangulator);
  if (t.min_inlier_views < 1) throw std::invalid_argument("min_inlier_views must be >= 1");
  if (t.confirm_misses < 0) throw std::invalid_argument("confirm_misses must be >= 0 (0: no confirmation)");
  out.confirmation.confirm_misses = static_cast<size_t>(t.confirm_misses);
  out.confirmation.confirm_min_range = t.confirm_min_range;
  out.confirmation.confirm_range = t.confirm_range;
  out.confirmation.reject_radius = t.reject_radius;
  out.confirmation.approach_progress = t.approach_progress;
  if (t.confirm_misses > 0) validate(out.confirmation);  // off, its ranges do not matter
  return out;
}

ReconfigureChanges changes(const TriangulationTuning& a, const TriangulationTuning& b) {
  ReconfigureChanges c;
  c.add("estimator", a.estimator, b.estimator);
  c.add("outlier_angle", a.outlier_angle, b.outlier_angle);
  c.add("min_inlier_views", a.min_inlier_views, b.min_inlier_views);
  c.add("confirm_misses", a.confirm_misses, b.confirm_misses);
  c.add("confirm_min_range", a.confirm_min_range, b.confirm_min_range);
  c.add("confirm_range", a.confirm_range, b.confirm_range);
  c.add("reject_radius", a.reject_radius, b.reject_radius);
  c.add("approach_progress", a.approach_progress, b.approach_progress);
  c.add("confirm_lidar_goals", a.confirm_lidar_goals, b.confirm_lidar_goals);
  return c;
}

}  // namespace wildos
