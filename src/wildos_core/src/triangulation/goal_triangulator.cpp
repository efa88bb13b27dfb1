#include "wildos_core/triangulation/goal_triangulator.h"

#include <algorithm>
#include <stdexcept>

namespace wildos {

RayIntersectionParams rayIntersectionParams(const GoalTriangulatorParams& params) {
  RayIntersectionParams r;
  r.outlier_angle = params.outlier_angle;
  r.angular_noise = params.angular_noise;
  r.d_min = params.d_min;
  r.d_max = params.d_max;
  r.max_hypotheses = params.max_hypotheses;
  r.seed = params.seed;
  return r;
}

GoalTriangulator::GoalTriangulator(const GoalTriangulatorParams& params)
    : params_(params), rng_(params.seed) {
  validate(params_);
}

void GoalTriangulator::reset() { *this = GoalTriangulator(params_); }

void GoalTriangulator::setParams(const GoalTriangulatorParams& params) {
  validate(params);
  const GoalTriangulatorParams& p = params_;
  if (params.N_p != p.N_p || params.d_min != p.d_min || params.d_max != p.d_max || params.epsilon != p.epsilon ||
      params.max_views != p.max_views || params.seed != p.seed)
    throw std::invalid_argument("GoalTriangulator: N_p, d_min, d_max, epsilon, max_views and seed shape the "
                                "stored views; they change on a restart only");
  params_ = params;
  if (!rays_.empty()) updateEstimate();
}

bool GoalTriangulator::addView(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
                               const MaskPixels& mask, double stamp) {
  validateView(K, T_world_optical, mask);
  if (mask.empty()) return false;
  const Eigen::Vector3d centre = T_world_optical.translation();
  if (!rays_.empty() && (centre - last_centre_).norm() <= params_.min_view_distance) return false;
  last_centre_ = centre;

  const CentroidRay ray = centroidRay(K, T_world_optical, mask);
  const size_t N_p = params_.N_p;
  scratch_.clear();
  projectParticles(K, T_world_optical, mask, N_p, params_.d_min, params_.d_max, rng_, scratch_);

  const bool evict = rays_.size() == params_.max_views;
  size_t slot;
  CentroidRay dropped;
  if (evict) {
    slot = oldest_;
    dropped = rays_[slot];
    rays_[slot] = ray;
    stamps_[slot] = stamp;
    oldest_ = (oldest_ + 1) % rays_.size();
  } else {
    if (rays_.empty()) moments_.clear(centre);
    slot = rays_.size();
    rays_.push_back(ray);
    stamps_.push_back(stamp);
    particles_.resize(rays_.size() * N_p);
    weights_.resize(rays_.size() * N_p);
  }

  // Old particles gain the new ray's term (and lose the dropped ray's); the new
  // particles get every ray's term. The sums are re-accumulated in the same pass.
  moments_.clear(moments_.anchor);
  const double eps = params_.epsilon;
  const size_t begin = slot * N_p, end = begin + N_p;
  for (size_t k = 0; k < particles_.size(); ++k) {
    if (k == begin) {
      k = end - 1;
      continue;
    }
    double& w = weights_[k];
    w += rayWeight(particles_[k], ray, eps);
    if (evict) w -= rayWeight(particles_[k], dropped, eps);
    moments_.add(particles_[k], w);
  }
  for (size_t k = begin; k < end; ++k) {
    const Eigen::Vector3d& p = scratch_[k - begin];
    double w = 0.0;
    for (const CentroidRay& r : rays_) w += rayWeight(p, r, eps);
    particles_[k] = p;
    weights_[k] = w;
    moments_.add(p, w);
  }
  updateEstimate();
  return true;
}

void GoalTriangulator::updateEstimate() {
  active_ = TriangulationEstimator::kRayWeightedMean;
  robust_ = RayIntersection();
  if (params_.estimator == TriangulationEstimator::kRobustRayIntersection) {
    robust_ = robustRayIntersection(rays(), rayIntersectionParams(params_));
    if (robust_.ok) active_ = TriangulationEstimator::kRobustRayIntersection;
  }
}

std::optional<Eigen::Vector3d> GoalTriangulator::rayWeightedMean() const {
  if (rays_.empty()) return std::nullopt;
  return moments_.mean();
}

std::optional<Eigen::Matrix3d> GoalTriangulator::particleCovariance() const {
  if (rays_.empty()) return std::nullopt;
  return moments_.covariance();
}

std::optional<Eigen::Vector3d> GoalTriangulator::estimate() const {
  if (active_ == TriangulationEstimator::kRobustRayIntersection) return robust_.point;
  return rayWeightedMean();
}

std::optional<Eigen::Matrix3d> GoalTriangulator::spread() const {
  if (active_ == TriangulationEstimator::kRobustRayIntersection) return robust_.covariance;
  return particleCovariance();
}

std::vector<CentroidRay> GoalTriangulator::rays() const {
  std::vector<CentroidRay> out;
  out.reserve(rays_.size());
  for (size_t i = 0; i < rays_.size(); ++i) out.push_back(rays_[slotOrder(i)]);
  return out;
}

std::vector<double> GoalTriangulator::stamps() const {
  std::vector<double> out;
  out.reserve(stamps_.size());
  for (size_t i = 0; i < stamps_.size(); ++i) out.push_back(stamps_[slotOrder(i)]);
  return out;
}

std::optional<LidarFix> GoalTriangulator::localiseWithLidar(
    const std::vector<Eigen::Vector3f>& points, const Eigen::Matrix3d& K,
    const Eigen::Isometry3d& T_world_optical, const MaskPixels& mask) const {
  return wildos::localiseWithLidar(points, K, T_world_optical, mask, params_.min_lidar_points);
}

}  // namespace wildos
