// Running sums of weights, weighted positions and weighted outer products, for
// the weighted mean and covariance of the particles. Positions are taken about
// an anchor (the first camera) so that the covariance keeps its precision far
// from the world origin.
#pragma once

#include <Eigen/Core>

namespace wildos {

struct WeightedMoments {
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  double sum_w = 0.0;
  Eigen::Vector3d sum_wq = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_wqq = Eigen::Matrix3d::Zero();

  void clear(const Eigen::Vector3d& new_anchor) { *this = WeightedMoments(); anchor = new_anchor; }
  void add(const Eigen::Vector3d& p, double w) {
    const Eigen::Vector3d q = p - anchor;
    sum_w += w;
    sum_wq += w * q;
    sum_wqq.noalias() += w * q * q.transpose();
  }
  Eigen::Vector3d mean() const { return anchor + sum_wq / sum_w; }
  Eigen::Matrix3d covariance() const {
    const Eigen::Vector3d m = sum_wq / sum_w;
    return sum_wqq / sum_w - m * m.transpose();
  }
};

}  // namespace wildos
