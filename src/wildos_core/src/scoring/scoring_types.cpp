#include "wildos_core/scoring/scoring_types.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace wildos {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ScoringParams: " + what);
}

void checkMap(const cv::Mat* map, const char* name, const PinholeCamera& camera, size_t index) {
  const std::string where = std::string(name) + " of camera " + std::to_string(index);
  if (map == nullptr || map->empty()) throw std::invalid_argument(where + " is empty");
  if (map->type() != CV_32FC1)
    throw std::invalid_argument(where + " is not CV_32FC1 (type " + std::to_string(map->type()) +
                                ")");
  if (map->rows != camera.height() || map->cols != camera.width())
    throw std::invalid_argument(where + " is " + std::to_string(map->rows) + " x " +
                                std::to_string(map->cols) + ", the camera is " +
                                std::to_string(camera.height()) + " x " +
                                std::to_string(camera.width()));
}

}  // namespace

void validateScoringParams(const ScoringParams& p) {
  require(p.n_bins >= 1, "N_bins must be >= 1");
  require(std::isfinite(p.d_score_max) && p.d_score_max > 0.0, "d_score_max must be > 0");
  require(p.tau_trav >= 0.0f && p.tau_trav < 1.0f, "tau_trav must be in [0, 1)");
  require(std::isfinite(p.epsilon) && p.epsilon > 0.0f, "epsilon must be > 0");
  require(p.tau_front >= 0.0f && p.tau_front < 1.0f, "tau_front must be in [0, 1)");
  require(p.tau_front_trav >= 0.0f && p.tau_front_trav <= 1.0f,
          "tau_front_trav must be in [0, 1]");
  require(p.frontier_opening >= 0 && p.frontier_opening <= 255,
          "frontier_opening must be in [0, 255] px");
  require(std::isfinite(p.downscale) && p.downscale > 0.0 && p.downscale <= 1.0,
          "downscale must be in (0, 1]");
  require(std::isfinite(p.gap_tolerance) && p.gap_tolerance >= 0.0f, "gap_tolerance must be >= 0");
  require(std::isfinite(p.footprint_radius) && p.footprint_radius >= 0.0,
          "footprint_radius must be >= 0");
  const double block = std::round(1.0 / p.downscale);
  require(std::abs(block * p.downscale - 1.0) < 1e-9, "downscale must be 1 / an integer");
}

std::optional<Pixel> sourcePixel(const PinholeCamera& camera, const Eigen::Vector3d& node,
                                 const Eigen::Vector3d& robot, const ScoringParams& params) {
  if (const auto px = camera.projectToPixel(node)) return px;
  if ((node - robot).head<2>().norm() > params.footprint_radius) return std::nullopt;
  return Pixel{camera.height() - 1, camera.width() / 2};
}

Eigen::Vector2d binHeading(int k, int n_bins) {
  const double yaw = 2.0 * M_PI * k / n_bins;
  return {std::cos(yaw), std::sin(yaw)};
}

void validateScoringInput(const std::vector<CameraFrame>& cameras,
                          const std::vector<FrontierNode>& nodes, const Eigen::Vector3d& robot) {
  if (!robot.allFinite()) throw std::invalid_argument("scoring: the robot position is not finite");
  for (size_t i = 0; i < cameras.size(); ++i) {
    checkMap(cameras[i].T_vis, "T_vis", cameras[i].camera, i);
    checkMap(cameras[i].F_vis, "F_vis", cameras[i].camera, i);
  }
  for (const FrontierNode& v : nodes)
    if (!v.position.allFinite() || !v.frontier_heading.allFinite())
      throw std::invalid_argument("scoring: frontier node " + std::to_string(v.id) +
                                  " has a non-finite position or heading");
}

}  // namespace wildos
