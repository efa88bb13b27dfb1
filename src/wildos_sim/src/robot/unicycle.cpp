#include "wildos_sim/robot/unicycle.h"

#include <cmath>

namespace wildos_sim {
namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Moves value toward target by at most max_change.
double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

}  // namespace

Unicycle::Unicycle(const UnicycleLimits& limits, const Footprint& footprint)
    : limits_(limits), footprint_(footprint) {}

void Unicycle::reset(const wildos::Pose2D& pose) {
  pose_ = pose;
  pose_.yaw = wrapAngle(pose.yaw);
  v_ = omega_ = distance_ = 0.0;
}

void Unicycle::stop() { v_ = omega_ = 0.0; }

void Unicycle::step(double v, double omega, double dt) {
  if (!(dt > 0.0)) return;
  const double dv_max = limits_.max_linear_acceleration * dt;
  const double dw_max = limits_.max_angular_acceleration * dt;
  const double v_new = approach(v_, limits_.clampLinear(v), dv_max);
  const double w_new = approach(omega_, limits_.clampAngular(omega), dw_max);
  // Each velocity ramps at its limit until it meets the command, then holds:
  // the ramp lasts the fraction |change| / max_change of the step.
  const double v_ramp = dv_max > 0.0 ? std::abs(v_new - v_) / dv_max : 0.0;
  const double w_ramp = dw_max > 0.0 ? std::abs(w_new - omega_) / dw_max : 0.0;
  const double v_mean = v_new - 0.5 * (v_new - v_) * v_ramp;
  const double w_mean = w_new - 0.5 * (w_new - omega_) * w_ramp;
  // The mean velocities give the exact displacement along a line and the exact
  // arc while both are steady; while they ramp together the arc is close.
  const double dyaw = w_mean * dt;
  if (std::abs(dyaw) > 1e-9) {
    const double r = v_mean / w_mean;
    pose_.x += r * (std::sin(pose_.yaw + dyaw) - std::sin(pose_.yaw));
    pose_.y -= r * (std::cos(pose_.yaw + dyaw) - std::cos(pose_.yaw));
  } else {
    pose_.x += v_mean * dt * std::cos(pose_.yaw);
    pose_.y += v_mean * dt * std::sin(pose_.yaw);
  }
  pose_.yaw = wrapAngle(pose_.yaw + dyaw);
  // Integral of |v|: where the ramp crosses zero it splits in two triangles.
  const double ramp_time = v_ramp * dt;
  if ((v_ >= 0.0) == (v_new >= 0.0) || ramp_time <= 0.0) {
    distance_ += std::abs(v_mean) * dt;
  } else {
    distance_ += 0.5 * (v_ * v_ + v_new * v_new) / std::abs(v_new - v_) * ramp_time +
                 std::abs(v_new) * (dt - ramp_time);
  }
  v_ = v_new;
  omega_ = w_new;
}

bool Unicycle::collides(const WorldRaster& raster, const wildos::Pose2D& pose) const {
  const double res = raster.resolution();
  const Eigen::Vector2d centre((pose.x - raster.origin().x()) / res,
                               (pose.y - raster.origin().y()) / res);
  const bool clear = footprint_.forEachCell(centre, pose.yaw, res, [&](int ix, int iy) {
    return raster.inside(ix, iy) && !raster.blocked(ix, iy);
  });
  return !clear;
}

}  // namespace wildos_sim
