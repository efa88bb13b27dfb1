// GoalSupervisor: which goal the planner drives to, in which mode, and when a goal is
// given up — so that the robot never stands still at a goal it cannot reach.
//  - A goal estimate (triangulation or LiDAR) is the goal while there is one, unless it
//    lies within reject_radius of an estimate given up before.
//  - An estimate the robot has not closed in on by progress_distance for
//    progress_timeout, nor come closer to along the plan (its cost did not fall either:
//    the local planner cannot get there), or that the robot has stood
//    within reach_radius of for dwell_timeout without the search ending (nothing there),
//    is given up with its region, once; the search goes on.
//  - Without an estimate the goal is g0. g0 reached (or out of reach from near it)
//    without the object in view starts the search around it: the planner explores the
//    graph's frontiers nearest to g0 first (GoalMode::kSearchAround), with the graph's
//    own blacklisting of what it cannot reach. Not in the paper (g0 is coarse).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/planning/scored_graph_planner.h"

namespace wildos {

struct GoalSupervisorParams {
  double progress_timeout = 30.0;  // [s] without closing in on an estimate by ...
  double progress_distance = 1.0;  // [m] ... this much, it is given up
  double reach_radius = 2.0;       // [m] an estimate this close is where the robot stands
  double dwell_timeout = 15.0;     // [s] standing there this long without success: given up
  double reject_radius = 5.0;      // [m] estimates this close to a given-up one are ignored
  double search_start_radius = 25.0;  // [m] g0 out of reach from this near starts the search
  bool search_around_prior = true;
};

enum class GoalKind { kNone, kPrior, kPriorSearch, kEstimate };
const char* toString(GoalKind kind);

struct SupervisedGoal {
  GoalKind kind = GoalKind::kNone;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  GoalMode mode = GoalMode::kReach;
  std::string source;  // g0, g0_search, or the estimate's source (triangulation, lidar, ...)
};

class GoalSupervisor {
 public:
  // Throws std::invalid_argument on a negative or non-finite parameter.
  explicit GoalSupervisor(const GoalSupervisorParams& params = {});

  // Throws std::invalid_argument on a non-finite position. A new g0 ends the search.
  void setPrior(const Eigen::Vector2d& g0);
  // An estimate and its source; false (and ignored) within reject_radius of a given-up
  // estimate. Throws std::invalid_argument on a non-finite position.
  bool setEstimate(const Eigen::Vector2d& estimate, const std::string& source);
  void withdrawEstimate();  // the triangulation forgot it: back to g0
  void reset();             // forgets the search, the given-up goals, the estimate

  // The goal to plan to now.
  SupervisedGoal goal() const;
  // After planning to goal() at time t [s] with this status and total cost (+inf
  // without a plan): updates the progress, gives up or switches goals. Returns why the
  // goal changed ("" = it did not).
  std::string update(const Eigen::Vector2d& robot, double t, PlanStatus status, double cost);

  const std::vector<Eigen::Vector2d>& rejected() const { return rejected_; }
  bool isRejected(const Eigen::Vector2d& p) const;
  const GoalSupervisorParams& params() const { return params_; }

 private:
  void restartProgress();
  std::string giveUpEstimate(const char* why);

  GoalSupervisorParams params_;
  std::optional<Eigen::Vector2d> prior_, estimate_;
  std::string estimate_source_;
  bool searching_ = false;        // around g0
  bool search_exhausted_ = false;
  std::vector<Eigen::Vector2d> rejected_;
  // Progress toward the estimate.
  std::optional<double> progress_t_, dwell_t_;
  double best_distance_ = 0.0, best_cost_ = 0.0;
};

}  // namespace wildos
