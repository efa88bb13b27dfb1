// The LiDAR fixes of the latest views, and the point enough of them agree on: one
// mask on the wrong thing inside LiDAR range gives one stray fix, which must not
// redirect the robot any more than one false view may move the triangulation.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include <Eigen/Core>

#include "wildos_core/triangulation/goal_triangulator.h"

namespace wildos_triangulation {

struct LidarConsensusParams {
  size_t window = 5;       // the latest fixes considered
  size_t min_fixes = 3;    // fixes within `agreement` of each other needed for a point
  double agreement = 2.0;  // [m] the object seen from a moving robot: its facing surface moves
  double sigma_floor = 0.3;  // [m] least standard deviation reported per axis
};

struct ConsensusPoint {
  Eigen::Vector3d point;       // mean of the agreeing fixes
  Eigen::Matrix3d covariance;  // of the agreeing fixes, at least sigma_floor^2 per axis
  size_t support = 0;
};

class LidarFixConsensus {
 public:
  explicit LidarFixConsensus(const LidarConsensusParams& params = LidarConsensusParams())
      : params_(params) {}
  void add(const Eigen::Vector3d& fix);
  void clear() { fixes_.clear(); }
  // The largest group of fixes within `agreement` of one of them (the latest on a
  // tie), when it has at least min_fixes; nothing otherwise.
  std::optional<ConsensusPoint> consensus() const;
  size_t size() const { return fixes_.size(); }

 private:
  LidarConsensusParams params_;
  std::deque<Eigen::Vector3d> fixes_;
};

// The kept views that support the triangulated estimate: the inlier rays of the
// robust estimator; every view for the paper's estimator; none while the robust
// estimator has fallen back (fewer than two rays agree).
size_t supportingViews(const wildos::GoalTriangulator& triangulator);

}  // namespace wildos_triangulation
