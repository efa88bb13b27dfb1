#include "wildos_sim/planning/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wildos_sim {
namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

PathFollower::PathFollower(const UnicycleLimits& limits, const PathFollowerConfig& config)
    : limits_(limits), config_(config) {}

void PathFollower::clear() {
  stretches_.clear();
  current_ = segment_ = 0;
  progress_ = 0.0;
  speed_ = 0.0;
  done_ = true;
  rotating_ = false;
}

void PathFollower::setPath(const std::vector<wildos::Pose2D>& path) {
  clear();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a(path[i].x, path[i].y), b(path[i + 1].x, path[i + 1].y);
    const Eigen::Vector2d d = b - a;
    if (d.norm() < 1e-9) continue;
    const Eigen::Vector2d heading(std::cos(path[i].yaw), std::sin(path[i].yaw));
    const bool reverse = d.dot(heading) < 0.0;
    if (stretches_.empty() || stretches_.back().reverse != reverse) {
      Stretch s;
      s.reverse = reverse;
      s.points.push_back(a);
      s.arc.push_back(0.0);
      stretches_.push_back(std::move(s));
    }
    Stretch& s = stretches_.back();
    s.arc.push_back(s.arc.back() + (b - s.points.back()).norm());
    s.points.push_back(b);
  }
  for (Stretch& s : stretches_) {
    s.turn.assign(s.points.size(), 0.0);
    for (size_t k = 1; k + 1 < s.points.size(); ++k) {
      const Eigen::Vector2d in = s.points[k] - s.points[k - 1];
      const Eigen::Vector2d out = s.points[k + 1] - s.points[k];
      s.turn[k] = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    }
  }
  done_ = stretches_.empty();
}

double PathFollower::bendSpeed(double window) const {
  const Stretch& s = stretches_[current_];
  double bend = 0.0;
  for (size_t k = segment_ + 1; k < s.points.size() && s.arc[k] <= progress_ + window; ++k)
    bend += s.turn[k];
  return bend > 1e-9 ? limits_.max_angular_speed * window / bend
                     : std::numeric_limits<double>::infinity();
}

void PathFollower::updateProgress(const Eigen::Vector2d& position) {
  const Stretch& s = stretches_[current_];
  double best = std::numeric_limits<double>::infinity();
  size_t best_segment = segment_;
  double best_arc = progress_;
  // Only segments within a lookahead of the current progress: the projection
  // must not jump to a later part of a path that passes close to itself.
  for (size_t k = segment_; k + 1 < s.points.size() && s.arc[k] <= progress_ + config_.lookahead;
       ++k) {
    const Eigen::Vector2d& a = s.points[k];
    const Eigen::Vector2d ab = s.points[k + 1] - a;
    const double len = s.arc[k + 1] - s.arc[k];
    const double t = std::clamp((position - a).dot(ab) / (len * len), 0.0, 1.0);
    const double arc = std::max(progress_, s.arc[k] + t * len);
    const double dist = (position - pointAt(arc)).norm();
    if (dist < best) {
      best = dist;
      best_segment = k;
      best_arc = arc;
    }
  }
  segment_ = best_segment;
  progress_ = best_arc;
}

Eigen::Vector2d PathFollower::pointAt(double arc_length) const {
  const Stretch& s = stretches_[current_];
  const size_t n = s.points.size();
  if (arc_length >= s.arc.back()) {
    const Eigen::Vector2d dir = (s.points[n - 1] - s.points[n - 2]).normalized();
    return s.points[n - 1] + (arc_length - s.arc.back()) * dir;
  }
  const size_t k = static_cast<size_t>(
      std::upper_bound(s.arc.begin(), s.arc.end(), arc_length) - s.arc.begin() - 1);
  const double t = (arc_length - s.arc[k]) / (s.arc[k + 1] - s.arc[k]);
  return s.points[k] + t * (s.points[k + 1] - s.points[k]);
}

VelocityCommand PathFollower::compute(const wildos::Pose2D& pose) {
  if (done_ || stretches_.empty()) return {};
  const Eigen::Vector2d position(pose.x, pose.y);

  // Finish the stretch (a cusp or the path end) once within tolerance of its end.
  double to_end = 0.0;
  while (true) {
    updateProgress(position);
    to_end = (stretches_[current_].points.back() - position).norm();
    if (to_end >= config_.goal_tolerance) break;
    if (current_ + 1 == stretches_.size()) {
      done_ = true;
      rotating_ = false;
      return {};
    }
    ++current_;
    segment_ = 0;
    progress_ = 0.0;
    speed_ = 0.0;
    rotating_ = false;
  }
  const Stretch& s = stretches_[current_];
  const size_t n = s.points.size();

  const double lookahead = std::clamp(config_.lookahead_time * speed_,
                                      std::min(config_.min_lookahead, config_.lookahead),
                                      config_.lookahead);
  Eigen::Vector2d target = pointAt(progress_ + lookahead);
  // Past the end of the stretch, aim at the end itself: the robot comes back to
  // it rather than chasing the extension.
  const Eigen::Vector2d end_dir = (s.points[n - 1] - s.points[n - 2]).normalized();
  if (progress_ >= s.arc.back() - 1e-9 && (position - s.points[n - 1]).dot(end_dir) > 0.0)
    target = s.points[n - 1];

  // Backwards the robot steers its rear: pursue with the heading turned around.
  const double heading = s.reverse ? wrapAngle(pose.yaw + M_PI) : pose.yaw;
  const Eigen::Vector2d d = target - position;
  const double lx = std::cos(heading) * d.x() + std::sin(heading) * d.y();
  const double ly = -std::sin(heading) * d.x() + std::cos(heading) * d.y();
  const double alpha = std::atan2(ly, lx);

  rotating_ = std::abs(alpha) > (rotating_ ? config_.rotate_resume : config_.rotate_threshold);
  if (rotating_) {
    speed_ = 0.0;
    return {0.0, limits_.clampAngular(config_.rotate_gain * alpha)};
  }

  const double top = s.reverse ? limits_.max_reverse_speed : limits_.max_forward_speed;
  const double curvature = 2.0 * std::sin(alpha) / std::max(d.norm(), 1e-6);
  double speed = top;
  if (std::abs(curvature) > 1e-9)
    speed = std::min(speed, limits_.max_angular_speed / std::abs(curvature));
  // Slow before a bend, not in it: the lookahead then shrinks with the speed
  // and the robot cuts the bend less.
  speed = std::min(speed, bendSpeed(config_.lookahead));
  const double remaining = std::max(s.arc.back() - progress_, to_end);
  const double ramp = top * remaining / std::max(config_.slowdown_distance, 1e-6);
  speed = std::min(speed, std::max(std::min(config_.min_speed, top), ramp));
  speed_ = speed;
  // The heading turns at speed * curvature whichever way the robot drives.
  return {s.reverse ? -speed : speed, limits_.clampAngular(speed * curvature)};
}

}  // namespace wildos_sim
