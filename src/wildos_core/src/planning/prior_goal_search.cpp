#include "wildos_core/planning/prior_goal_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wildos {

void validate(const PriorGoalSearchParams& p) {
  const bool finite = std::isfinite(p.search_radius) && std::isfinite(p.spacing) &&
                      std::isfinite(p.reach_radius) && std::isfinite(p.waypoint_timeout) &&
                      std::isfinite(p.progress_distance);
  if (!finite || !(p.search_radius > 0.0) || !(p.spacing > 0.0) || p.reach_radius < 0.0 ||
      p.waypoint_timeout < 0.0 || p.progress_distance < 0.0)
    throw std::invalid_argument(
        "PriorGoalSearch: search_radius and spacing must be > 0, reach_radius, waypoint_timeout "
        "and progress_distance >= 0, all finite");
}

std::vector<Eigen::Vector2d> searchRings(const Eigen::Vector2d& centre, const PriorGoalSearchParams& p) {
  validate(p);
  std::vector<Eigen::Vector2d> waypoints{centre};
  const int rings = static_cast<int>(std::ceil(p.search_radius / p.spacing - 1e-9));
  for (int k = 1; k <= rings; ++k) {
    const double r = p.search_radius * k / rings;
    const int n = static_cast<int>(std::ceil(2.0 * M_PI * r / p.spacing - 1e-9));
    const double step = 2.0 * M_PI / n;
    const double offset = (k % 2 == 0) ? 0.5 * step : 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = offset + i * step;
      waypoints.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return waypoints;
}

PriorGoalSearch::PriorGoalSearch(const PriorGoalSearchParams& params) : params_(params) {
  validate(params_);
}

void PriorGoalSearch::start(const Eigen::Vector2d& g0) {
  active_ = true;
  centre_ = g0;
  pending_ = searchRings(g0, params_);
  current_.reset();
  visited_ = given_up_ = 0;
}

void PriorGoalSearch::stop() {
  active_ = false;
  pending_.clear();
  current_.reset();
}

void PriorGoalSearch::drop(size_t index) {
  pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(index));
  if (!current_) return;
  if (*current_ == index)
    current_.reset();
  else if (*current_ > index)
    --*current_;
}

void PriorGoalSearch::giveUpCurrent() {
  if (!current_) return;
  drop(*current_);
  ++given_up_;
}

std::optional<Eigen::Vector2d> PriorGoalSearch::update(const Eigen::Vector2d& robot, double t) {
  if (!active_) return std::nullopt;
  for (size_t i = pending_.size(); i-- > 0;) {
    if ((pending_[i] - robot).norm() <= params_.reach_radius) {
      drop(i);
      ++visited_;
    }
  }
  if (current_) {
    const double d = (pending_[*current_] - robot).norm();
    if (d <= best_distance_ - params_.progress_distance || t < progress_time_) {
      best_distance_ = d;
      progress_time_ = t;
    } else if (t - progress_time_ > params_.waypoint_timeout) {
      giveUpCurrent();
    }
  }
  if (!current_ && !pending_.empty()) {
    const auto nearest = std::min_element(pending_.begin(), pending_.end(), [&](const auto& a, const auto& b) {
      return (a - robot).squaredNorm() < (b - robot).squaredNorm();
    });
    current_ = static_cast<size_t>(nearest - pending_.begin());
    best_distance_ = (*nearest - robot).norm();
    progress_time_ = t;
  }
  if (!current_) return std::nullopt;
  return pending_[*current_];
}

}  // namespace wildos
