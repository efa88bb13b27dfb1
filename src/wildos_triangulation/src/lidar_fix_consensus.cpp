#include "wildos_triangulation/lidar_fix_consensus.h"

#include <algorithm>

namespace wildos_triangulation {

void LidarFixConsensus::add(const Eigen::Vector3d& fix) {
  if (!fix.allFinite()) return;
  fixes_.push_back(fix);
  while (fixes_.size() > params_.window) fixes_.pop_front();
}

std::optional<ConsensusPoint> LidarFixConsensus::consensus() const {
  size_t best = 0, best_support = 0;
  for (size_t i = 0; i < fixes_.size(); ++i) {
    size_t support = 0;
    for (const Eigen::Vector3d& f : fixes_) support += (f - fixes_[i]).norm() <= params_.agreement;
    if (support >= best_support) {
      best = i;
      best_support = support;
    }
  }
  if (best_support < params_.min_fixes || best_support == 0) return std::nullopt;
  ConsensusPoint out;
  out.support = best_support;
  out.point.setZero();
  for (const Eigen::Vector3d& f : fixes_)
    if ((f - fixes_[best]).norm() <= params_.agreement) out.point += f;
  out.point /= static_cast<double>(best_support);
  out.covariance.setZero();
  for (const Eigen::Vector3d& f : fixes_)
    if ((f - fixes_[best]).norm() <= params_.agreement)
      out.covariance += (f - out.point) * (f - out.point).transpose();
  out.covariance /= static_cast<double>(best_support);
  for (int k = 0; k < 3; ++k)
    out.covariance(k, k) = std::max(out.covariance(k, k), params_.sigma_floor * params_.sigma_floor);
  return out;
}

size_t supportingViews(const wildos::GoalTriangulator& triangulator) {
  using wildos::TriangulationEstimator;
  if (triangulator.params().estimator == TriangulationEstimator::kRayWeightedMean)
    return triangulator.numViews();
  return triangulator.activeEstimator() == TriangulationEstimator::kRobustRayIntersection
             ? triangulator.numInlierViews()
             : 0;
}

}  // namespace wildos_triangulation
