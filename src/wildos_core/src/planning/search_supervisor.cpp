#include "wildos_core/planning/search_supervisor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wildos {
namespace {

void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(std::string("search supervisor: ") + name + " must be positive and finite");
}

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

const char* toString(SearchPhase phase) {
  switch (phase) {
    case SearchPhase::kApproachingEstimate: return "approaching_estimate";
    case SearchPhase::kApproachingLidarFix: return "approaching_lidar_fix";
    case SearchPhase::kSearchingAroundG0: return "searching_around_g0";
    default: return "exploring";
  }
}

const char* toString(SearchOutcome outcome) {
  switch (outcome) {
    case SearchOutcome::kReached: return "reached";
    case SearchOutcome::kNotFound: return "not_found";
    case SearchOutcome::kTimeLimit: return "time_limit";
    case SearchOutcome::kStuck: return "stuck";
    case SearchOutcome::kAborted: return "aborted";
    default: return "running";
  }
}

SearchSupervisor::SearchSupervisor(const SearchSupervisorParams& params) : params_(params) {
  requirePositive(params.reach_distance, "reach_distance");
  requirePositive(params.stuck_timeout, "stuck_timeout");
  requirePositive(params.stuck_distance, "stuck_distance");
  requirePositive(params.not_found_timeout, "not_found_timeout");
  requirePositive(params.planner_timeout, "planner_timeout");
}

void SearchSupervisor::start(double t, double reach_distance, double time_limit) {
  if (!std::isfinite(t) || !std::isfinite(reach_distance) || !std::isfinite(time_limit))
    throw std::invalid_argument("search supervisor: start time, reach distance and time limit must be finite");
  active_ = true;
  start_ = t;
  reach_distance_ = reach_distance > 0.0 ? reach_distance : params_.reach_distance;
  time_limit_ = time_limit > 0.0 ? time_limit : 0.0;
  planner_.reset();
  last_report_time_ = t;
  exhausted_since_.reset();
  // The estimate's source stays: the triangulation says when it forgets its estimate.
  // The robot's position stays too (it is where the robot is); distance counts from here.
  distance_ = 0.0;
  progress_position_ = robot_.value_or(Eigen::Vector2d::Zero());
  progress_time_ = t;
  outcome_ = SearchOutcome::kRunning;
  reason_.clear();
}

void SearchSupervisor::onPlanner(const PlannerReport& report) {
  if (!std::isfinite(report.stamp) || !report.goal.allFinite()) return;
  if (active_ && report.stamp < start_) return;  // planned for the goal before
  planner_ = report;
  last_report_time_ = std::max(last_report_time_, report.stamp);
  const bool on_estimate = report.goal_source == "estimate";
  if (report.status == "exhausted" && !on_estimate) {
    if (!exhausted_since_) exhausted_since_ = report.stamp;
  } else {
    exhausted_since_.reset();
  }
}

void SearchSupervisor::onEstimateSource(const std::string& source) {
  estimate_source_ = source == "none" ? "" : source;
}

bool SearchSupervisor::onRobot(double t, const Eigen::Vector2d& robot) {
  if (!std::isfinite(t) || !robot.allFinite()) return false;
  if (active_) {
    if (robot_) distance_ += (robot - *robot_).norm();
    else progress_position_ = robot;  // the first pose of this search
    if ((robot - progress_position_).norm() >= params_.stuck_distance || t < progress_time_) {
      progress_position_ = robot;
      progress_time_ = t;  // a clock that jumped back restarts the watch
    }
  }
  robot_ = robot;
  return true;
}

SearchPhase SearchSupervisor::phase() const {
  if (!planner_) return SearchPhase::kExploring;
  if (planner_->goal_source == "estimate")
    return estimate_source_ == "lidar" ? SearchPhase::kApproachingLidarFix : SearchPhase::kApproachingEstimate;
  if (planner_->goal_source == "g0_search") return SearchPhase::kSearchingAroundG0;
  return SearchPhase::kExploring;
}

SearchOutcome SearchSupervisor::finish(SearchOutcome outcome, std::string reason) {
  active_ = false;
  outcome_ = outcome;
  reason_ = std::move(reason);
  return outcome;
}

SearchOutcome SearchSupervisor::update(double t) {
  if (!active_) return outcome_;
  if (planner_ && planner_->goal_source == "estimate" && robot_) {
    const double d = (*robot_ - planner_->goal).norm();
    if (d <= reach_distance_)
      return finish(SearchOutcome::kReached,
                    format("the robot stands %.1f m from the object's estimate (reach distance %.1f m)", d,
                           reach_distance_));
  }
  if (time_limit_ > 0.0 && t - start_ >= time_limit_)
    return finish(SearchOutcome::kTimeLimit, format("time limit of %.0f s reached without the object", time_limit_));
  if (exhausted_since_ && planner_ && planner_->stamp - *exhausted_since_ >= params_.not_found_timeout)
    return finish(SearchOutcome::kNotFound,
                  format("no frontier left to explore for %.0f s and no estimate of the object",
                         planner_->stamp - *exhausted_since_));
  if (t - last_report_time_ >= params_.planner_timeout)
    return finish(SearchOutcome::kAborted,
                  format("no planner status for %.0f s: is the planner running (planner_status)?",
                         t - last_report_time_));
  if (!robot_ && t - start_ >= params_.planner_timeout)
    return finish(SearchOutcome::kAborted,
                  format("no robot pose for %.0f s: no transform from the robot frame to the fixed frame?",
                         t - start_));
  if (robot_ && t - progress_time_ >= params_.stuck_timeout)
    return finish(SearchOutcome::kStuck, format("the robot has not moved %.1f m in %.0f s", params_.stuck_distance,
                                                t - progress_time_));
  return SearchOutcome::kRunning;
}

}  // namespace wildos
