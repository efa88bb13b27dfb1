#include "wildos_core/triangulation/reference_goal_triangulator.h"

#include "wildos_core/triangulation/goal_triangulator.h"  // rayIntersectionParams
#include "wildos_core/triangulation/weighted_moments.h"

namespace wildos {

ReferenceGoalTriangulator::ReferenceGoalTriangulator(const GoalTriangulatorParams& params)
    : params_(params), rng_(params.seed) {
  validate(params_);
}

bool ReferenceGoalTriangulator::addView(const Eigen::Matrix3d& K,
                                        const Eigen::Isometry3d& T_world_optical,
                                        const MaskPixels& mask, double /*stamp*/) {
  validateView(K, T_world_optical, mask);
  if (mask.empty()) return false;
  const Eigen::Vector3d centre = T_world_optical.translation();
  if (!views_.empty() && (centre - views_.back().ray.origin).norm() <= params_.min_view_distance)
    return false;
  View view;
  view.ray = centroidRay(K, T_world_optical, mask);
  projectParticles(K, T_world_optical, mask, params_.N_p, params_.d_min, params_.d_max, rng_,
                   view.particles);
  if (views_.size() == params_.max_views) views_.pop_front();
  views_.push_back(std::move(view));
  recompute();
  return true;
}

void ReferenceGoalTriangulator::recompute() {
  // ProjectParticles' output, then RayWeightedTriangulation from zero weights.
  all_particles_.clear();
  for (const View& v : views_) all_particles_.insert(all_particles_.end(), v.particles.begin(), v.particles.end());
  weights_.assign(all_particles_.size(), 0.0);
  WeightedMoments moments;
  moments.clear(views_.front().ray.origin);
  for (size_t k = 0; k < all_particles_.size(); ++k) {
    for (const View& v : views_) weights_[k] += 1.0 / (distanceToRay(all_particles_[k], v.ray) + params_.epsilon);
    moments.add(all_particles_[k], weights_[k]);
  }
  mean_ = moments.mean();
  estimate_ = mean_;
  spread_ = moments.covariance();
  if (params_.estimator == TriangulationEstimator::kRobustRayIntersection) {
    std::vector<CentroidRay> rays;
    for (const View& v : views_) rays.push_back(v.ray);
    const RayIntersection r = robustRayIntersection(rays, rayIntersectionParams(params_));
    if (r.ok) {
      estimate_ = r.point;
      spread_ = r.covariance;
    }
  }
}

}  // namespace wildos
