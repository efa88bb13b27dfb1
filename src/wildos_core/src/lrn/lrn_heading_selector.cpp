#include "wildos_core/lrn/lrn_heading_selector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace wildos {

namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double gaussian(double delta, double sigma) { return std::exp(-0.5 * delta * delta / (sigma * sigma)); }

bool usable(const LrnCameraView& v) {
  return v.frontiers && v.width > 0 && v.height > 0 && v.fx > 0.0 && v.fy > 0.0 &&
         v.world_from_optical.matrix().allFinite();
}

}  // namespace

LrnHeadingSelector::LrnHeadingSelector(const LrnParams& p) : params_(p) {
  if (p.n_bins < 1) throw std::invalid_argument("LRN: n_bins must be at least 1");
  for (double rate : {p.uniform_blend, p.ema_alpha, p.frontier_threshold, p.opening_kernel})
    if (!(rate >= 0.0 && rate <= 1.0)) throw std::invalid_argument("LRN: a rate or threshold is outside [0, 1]");
  for (double positive : {p.goal_sigma_deg, p.previous_sigma_deg, p.projection_distance, p.d_local})
    if (!(positive > 0.0)) throw std::invalid_argument("LRN: sigmas and distances must be positive");
  if (!(p.goal_radius >= 0.0)) throw std::invalid_argument("LRN: goal_radius must not be negative");
  filtered_.assign(p.n_bins, 1.0 / p.n_bins);
}

double LrnHeadingSelector::binYaw(int k) const { return 2.0 * M_PI * k / params_.n_bins; }

std::vector<double> LrnHeadingSelector::histogram(const std::vector<LrnCameraView>& views,
                                                  const Eigen::Vector2d& robot) const {
  std::vector<double> h(params_.n_bins, 0.0);
  const double bin_width = 2.0 * M_PI / params_.n_bins;
  for (const LrnCameraView& v : views) {
    if (!usable(v)) continue;
    const cv::Mat heat_map(v.height, v.width, CV_32FC1, const_cast<float*>(v.frontiers));
    cv::Mat heat = heat_map > params_.frontier_threshold;
    const int k = std::max(1, static_cast<int>(std::lround(params_.opening_kernel * v.width)));
    cv::morphologyEx(heat, heat, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
    const Eigen::Matrix3d R = v.world_from_optical.rotation();
    const Eigen::Vector3d c = v.world_from_optical.translation();
    for (int row = 0; row < v.height; ++row) {
      const uint8_t* line = heat.ptr<uint8_t>(row);
      for (int col = 0; col < v.width; ++col) {
        if (!line[col]) continue;
        const Eigen::Vector3d ray =
            (R * Eigen::Vector3d((col - v.cx) / v.fx, (row - v.cy) / v.fy, 1.0)).normalized();
        const Eigen::Vector3d p = c + params_.projection_distance * ray;
        const double yaw = std::atan2(p.y() - robot.y(), p.x() - robot.x());
        const int bin = static_cast<int>(std::lround(yaw / bin_width)) % params_.n_bins;
        h[(bin + params_.n_bins) % params_.n_bins] += v.frontiers[static_cast<size_t>(row) * v.width + col];
      }
    }
  }
  return h;
}

int LrnHeadingSelector::observe(const std::vector<LrnCameraView>& views, const Eigen::Vector2d& robot) {
  const int used = static_cast<int>(std::count_if(views.begin(), views.end(), usable));
  if (used == 0) return 0;
  std::vector<double> h = histogram(views, robot);
  double total = 0.0;
  for (double x : h) total += x;
  const double uniform = 1.0 / params_.n_bins;
  for (double& x : h) x = (1.0 - params_.uniform_blend) * (total > 0.0 ? x / total : uniform) +
                          params_.uniform_blend * uniform;
  const double a = has_observation_ ? params_.ema_alpha : 1.0;
  for (int k = 0; k < params_.n_bins; ++k) filtered_[k] = (1.0 - a) * filtered_[k] + a * h[k];
  has_observation_ = true;
  return used;
}

Eigen::Vector2d LrnHeadingSelector::chooseGoal(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) {
  const Eigen::Vector2d to_goal = goal - robot;
  if (to_goal.norm() <= params_.goal_radius) return goal;
  const double goal_yaw = std::atan2(to_goal.y(), to_goal.x());
  const double goal_sigma = params_.goal_sigma_deg * M_PI / 180.0;
  const double previous_sigma = params_.previous_sigma_deg * M_PI / 180.0;
  int best = 0;
  double best_value = -1.0;
  for (int k = 0; k < params_.n_bins; ++k) {
    double value = filtered_[k] * gaussian(wrapAngle(binYaw(k) - goal_yaw), goal_sigma);
    if (previous_heading_) value *= gaussian(wrapAngle(binYaw(k) - *previous_heading_), previous_sigma);
    if (value > best_value) best_value = value, best = k;
  }
  previous_heading_ = binYaw(best);
  return robot + params_.d_local * Eigen::Vector2d(std::cos(*previous_heading_), std::sin(*previous_heading_));
}

void LrnHeadingSelector::reset() {
  filtered_.assign(params_.n_bins, 1.0 / params_.n_bins);
  has_observation_ = false;
  previous_heading_.reset();
}

}  // namespace wildos
