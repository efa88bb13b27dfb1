#include "wildos_core/triangulation/estimate_confirmation.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace wildos {
namespace {

Eigen::Vector3d meanPosition(const std::vector<CameraSight>& cameras) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const CameraSight& c : cameras) centre += c.camera.position();
  return centre / static_cast<double>(cameras.size());
}

// Whether p lies within the camera's columns, in front of it: close by, the object
// may reach above or below the image, so p is taken at the camera's height.
bool faces(const PinholeCamera& camera, const Eigen::Vector3d& p) {
  Eigen::Vector3d level = p;
  level.z() = camera.position().z();
  const std::optional<Eigen::Vector2d> uv = camera.project(level);
  return uv && uv->x() >= 0.0 && uv->x() < camera.width();
}

}  // namespace

void validate(const EstimateConfirmationParams& p) {
  if (!std::isfinite(p.confirm_min_range) || !std::isfinite(p.confirm_range) ||
      !(p.confirm_min_range >= 0.0) || !(p.confirm_min_range < p.confirm_range))
    throw std::invalid_argument("need 0 <= confirm_min_range < confirm_range");
  if (p.confirm_misses < 1) throw std::invalid_argument("confirm_misses is below 1");
  if (!std::isfinite(p.reject_radius) || !(p.reject_radius >= 0.0))
    throw std::invalid_argument("reject_radius is negative or not finite");
  if (!std::isfinite(p.footprint_radius) || !(p.footprint_radius >= 0.0))
    throw std::invalid_argument("footprint_radius is negative or not finite");
  if (!std::isfinite(p.approach_progress) || !(p.approach_progress >= 0.0))
    throw std::invalid_argument("approach_progress is negative or not finite");
}

const char* toString(ConfirmationResult result) {
  switch (result) {
    case ConfirmationResult::kNotViewed: return "not viewed";
    case ConfirmationResult::kSeen: return "seen";
    case ConfirmationResult::kApproaching: return "approaching";
    case ConfirmationResult::kMiss: return "miss";
    case ConfirmationResult::kRejected: return "rejected";
  }
  return "?";
}

EstimateConfirmation::EstimateConfirmation(const EstimateConfirmationParams& params) : params_(params) {
  validate(params_);
}

bool EstimateConfirmation::views(const PinholeCamera& camera, const Eigen::Vector3d& p) const {
  const double range = (p - camera.position()).norm();
  if (!(range >= params_.confirm_min_range && range <= params_.confirm_range)) return false;
  return camera.projectToPixel(p).has_value();  // in front of the camera and inside its image
}

void EstimateConfirmation::startCount(const Eigen::Vector3d& estimate) {
  misses_ = 0;
  closest_ = INFINITY;
  counted_at_ = estimate;
}

bool EstimateConfirmation::closingIn(const Eigen::Vector3d& estimate, const std::vector<CameraSight>& cameras) {
  const double distance = (estimate - meanPosition(cameras)).head<2>().norm();
  if (!(distance < closest_ - params_.approach_progress)) return false;
  closest_ = distance;
  return params_.approach_progress > 0.0;
}

ConfirmationResult EstimateConfirmation::update(const Eigen::Vector3d& estimate,
                                                const std::vector<CameraSight>& cameras) {
  if (!estimate.allFinite() || cameras.empty()) return ConfirmationResult::kNotViewed;
  if (!((estimate - counted_at_).head<2>().norm() <= params_.reject_radius))
    startCount(estimate);  // misses of another place say nothing about this one
  const bool closing_in = closingIn(estimate, cameras);
  bool viewed = false, any_mask = false, standing_on_it = false;
  for (const CameraSight& c : cameras) {
    any_mask = any_mask || (c.mask_pixels > 0 && faces(c.camera, estimate));
    standing_on_it = standing_on_it || (estimate - c.camera.position()).head<2>().norm() < params_.confirm_min_range;
    if (!views(c.camera, estimate)) continue;
    if (c.mask_pixels > 0) {
      misses_ = 0;
      return ConfirmationResult::kSeen;
    }
    viewed = true;
  }
  // A robot that reached the estimate and sees the object in no camera facing it is
  // not at it (it may have come too close too fast for the views from 2-8 m to
  // count). A mask in a camera looking elsewhere is another thing.
  if (standing_on_it) {
    if (any_mask) {
      misses_ = 0;
      return ConfirmationResult::kSeen;
    }
    viewed = true;
  }
  if (!viewed) return ConfirmationResult::kNotViewed;
  if (closing_in) return ConfirmationResult::kApproaching;
  if (++misses_ < params_.confirm_misses) return ConfirmationResult::kMiss;
  rejected_.push_back(estimate);
  startCount(Eigen::Vector3d::Constant(NAN));
  return ConfirmationResult::kRejected;
}

bool EstimateConfirmation::underfoot(const Eigen::Vector3d& estimate,
                                     const std::vector<CameraSight>& cameras) const {
  if (cameras.empty() || params_.footprint_radius <= 0.0 || !estimate.allFinite()) return false;
  return (estimate - meanPosition(cameras)).head<2>().norm() < params_.footprint_radius;
}

void EstimateConfirmation::clear() {
  restart();
  rejected_.clear();
}

bool EstimateConfirmation::isRejected(const Eigen::Vector3d& p) const {
  for (const Eigen::Vector3d& r : rejected_)
    if ((p - r).head<2>().norm() <= params_.reject_radius) return true;
  return false;
}

}  // namespace wildos
