#include "wildos_core/planning/goal_supervisor.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace wildos {
namespace {

void requireFinite(const Eigen::Vector2d& p, const char* what) {
  if (!p.allFinite()) throw std::invalid_argument(std::string("GoalSupervisor: ") + what + " is not finite");
}

std::string at(const char* what, const Eigen::Vector2d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s (%.1f, %.1f)", what, p.x(), p.y());
  return buf;
}

}  // namespace

const char* toString(GoalKind kind) {
  switch (kind) {
    case GoalKind::kNone: return "none";
    case GoalKind::kPrior: return "g0";
    case GoalKind::kPriorSearch: return "g0_search";
    case GoalKind::kEstimate: return "estimate";
  }
  return "unknown";
}

GoalSupervisor::GoalSupervisor(const GoalSupervisorParams& p) : params_(p) {
  for (double v : {p.progress_timeout, p.progress_distance, p.reach_radius, p.dwell_timeout,
                   p.reject_radius, p.search_start_radius})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("GoalSupervisor: timeouts and distances must be finite and >= 0");
}

void GoalSupervisor::setPrior(const Eigen::Vector2d& g0) {
  requireFinite(g0, "g0");
  if (prior_ && (*prior_ - g0).norm() > params_.progress_distance) {
    searching_ = false;
    search_exhausted_ = false;
  }
  prior_ = g0;
}

bool GoalSupervisor::isRejected(const Eigen::Vector2d& p) const {
  for (const Eigen::Vector2d& r : rejected_)
    if ((r - p).norm() <= params_.reject_radius) return true;
  return false;
}

bool GoalSupervisor::setEstimate(const Eigen::Vector2d& estimate, const std::string& source) {
  requireFinite(estimate, "goal estimate");
  if (isRejected(estimate)) return false;
  if (!estimate_ || (*estimate_ - estimate).norm() > params_.reject_radius) restartProgress();
  estimate_ = estimate;
  estimate_source_ = source.empty() ? "estimate" : source;
  return true;
}

void GoalSupervisor::withdrawEstimate() {
  estimate_.reset();
  restartProgress();
}

void GoalSupervisor::reset() {
  estimate_.reset();
  searching_ = search_exhausted_ = false;
  rejected_.clear();
  restartProgress();
}

void GoalSupervisor::restartProgress() {
  progress_t_.reset();
  dwell_t_.reset();
}

SupervisedGoal GoalSupervisor::goal() const {
  SupervisedGoal g;
  if (estimate_) {
    g.kind = GoalKind::kEstimate;
    g.position = *estimate_;
    g.source = estimate_source_;
  } else if (prior_) {
    const bool search = searching_ && !search_exhausted_;
    g.kind = search ? GoalKind::kPriorSearch : GoalKind::kPrior;
    g.position = *prior_;
    g.mode = search ? GoalMode::kSearchAround : GoalMode::kReach;
    g.source = toString(g.kind);
  }
  return g;
}

std::string GoalSupervisor::giveUpEstimate(const char* why) {
  const std::string event = at("goal estimate", *estimate_) + " given up: " + why;
  rejected_.push_back(*estimate_);
  estimate_.reset();
  restartProgress();
  return event;
}

std::string GoalSupervisor::update(const Eigen::Vector2d& robot, double t, PlanStatus status,
                                   double cost) {
  if (!robot.allFinite() || !std::isfinite(t)) return "";
  const SupervisedGoal g = goal();
  const bool out_of_reach = status == PlanStatus::kNoSolution || status == PlanStatus::kExhausted;
  if (g.kind == GoalKind::kEstimate) {
    // Closing in on it, or along a detour to it (the plan's cost falls).
    const double d = (robot - g.position).norm();
    const double c = std::isfinite(cost) ? cost : std::numeric_limits<double>::infinity();
    if (!progress_t_ || d < best_distance_ - params_.progress_distance ||
        c < best_cost_ - params_.progress_distance || t < *progress_t_) {
      progress_t_ = t;
      best_distance_ = d;
      best_cost_ = c;
    }
    const bool there = d <= params_.reach_radius || status == PlanStatus::kGoalReached;
    if (!there) dwell_t_.reset();
    else if (!dwell_t_ || t < *dwell_t_) dwell_t_ = t;
    if (dwell_t_ && t - *dwell_t_ >= params_.dwell_timeout)
      return giveUpEstimate("the robot stood at it without finding the object");
    if (!there && t - *progress_t_ >= params_.progress_timeout)
      return giveUpEstimate("no progress toward it");
    return "";
  }
  if (g.kind == GoalKind::kPrior && params_.search_around_prior && !searching_) {
    const bool reached = status == PlanStatus::kGoalReached;
    if (reached || (out_of_reach && (robot - g.position).norm() <= params_.search_start_radius)) {
      searching_ = true;
      return at("g0", g.position) + (reached ? " reached" : " out of reach") +
             " without the object: exploring the frontiers around it";
    }
  }
  if (g.kind == GoalKind::kPriorSearch && out_of_reach) {
    search_exhausted_ = true;
    return at("search around g0", g.position) + " exhausted: no frontier left";
  }
  return "";
}

}  // namespace wildos
