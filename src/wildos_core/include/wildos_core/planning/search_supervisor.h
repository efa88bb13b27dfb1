// SearchSupervisor: where one object search (a FindObject goal) stands and when it is
// over, from what the stack already says: the planner's status (its goal and goal source
// every cycle), the triangulation's estimate and the robot's position. ROS-free; the
// FindObjectServer nodelet feeds it and turns its verdict into the action's result.
//  - Phase: the planner's goal source. "estimate" is approaching the estimate, or the
//    LiDAR fix when the triangulation says its estimate comes from LiDAR; "g0_search" is
//    the search around g0; anything else (g0, no goal yet) is exploring.
//  - Reached: the planner plans to an estimate and the robot stands within the reach
//    distance of it (the object's centre: an obstacle the robot cannot stand on).
//  - Not found: the planner reports no frontier left (exhausted) without an estimate to go
//    to, for not_found_timeout (a cycle or two of "exhausted" happen while the graph grows).
//  - Time limit: time_limit [s] since start (<= 0: none).
//  - Stuck: the robot has not moved stuck_distance for stuck_timeout.
//  - Aborted: no planner status (a planner that is not running) for planner_timeout.
// Times are seconds of one clock (ROS time); planner reports stamped before the start
// belong to the goal before and are ignored.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

namespace wildos {

struct SearchSupervisorParams {
  double reach_distance = 3.0;     // [m] default, when a goal gives none
  double stuck_timeout = 60.0;     // [s] without ...
  double stuck_distance = 1.0;     // [m] ... of robot motion: stuck
  double not_found_timeout = 10.0; // [s] the planner exhausted this long: not found
  double planner_timeout = 10.0;   // [s] without a planner status: aborted
};

enum class SearchPhase { kExploring, kApproachingEstimate, kApproachingLidarFix, kSearchingAroundG0 };
enum class SearchOutcome { kRunning, kReached, kNotFound, kTimeLimit, kStuck, kAborted };
const char* toString(SearchPhase phase);
const char* toString(SearchOutcome outcome);

// One planner status, as the search needs it.
struct PlannerReport {
  double stamp = 0.0;          // [s] the graph's it planned on
  std::string status;          // exact_solution | ... | exhausted | waiting_for_goal | holding
  std::string goal_source;     // g0 | estimate | g0_search | ""
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

class SearchSupervisor {
 public:
  // Throws std::invalid_argument on a non-positive or non-finite parameter.
  explicit SearchSupervisor(const SearchSupervisorParams& params = {});

  // A new search at time t: forgets the last one. reach_distance <= 0: the default;
  // time_limit <= 0: none. Throws std::invalid_argument on a non-finite value.
  void start(double t, double reach_distance, double time_limit);
  bool active() const { return active_; }
  void stop() { active_ = false; }  // cancelled or replaced: no verdict any more

  void onPlanner(const PlannerReport& report);
  // The triangulation's estimate and its source (triangulation, lidar); "none" forgets it.
  void onEstimateSource(const std::string& source);
  // Non-finite positions are ignored (false).
  bool onRobot(double t, const Eigen::Vector2d& robot);

  // The verdict at time t (kRunning while the search goes on, and when not active). The
  // first verdict other than kRunning ends the search (active() false) and stays.
  SearchOutcome update(double t);

  SearchPhase phase() const;
  const std::string& reason() const { return reason_; }
  double distanceTravelled() const { return distance_; }
  double elapsed(double t) const { return t - start_; }
  double reachDistance() const { return reach_distance_; }
  const std::optional<PlannerReport>& planner() const { return planner_; }
  const std::optional<Eigen::Vector2d>& robot() const { return robot_; }
  const SearchSupervisorParams& params() const { return params_; }

 private:
  SearchOutcome finish(SearchOutcome outcome, std::string reason);

  SearchSupervisorParams params_;
  bool active_ = false;
  double start_ = 0.0, reach_distance_ = 0.0, time_limit_ = 0.0;
  std::optional<PlannerReport> planner_;
  double last_report_time_ = 0.0;           // [s] of the last report (start: the start)
  std::optional<double> exhausted_since_;   // [s] planner exhausted without an estimate
  std::string estimate_source_;
  std::optional<Eigen::Vector2d> robot_;
  double distance_ = 0.0;
  Eigen::Vector2d progress_position_ = Eigen::Vector2d::Zero();
  double progress_time_ = 0.0;
  SearchOutcome outcome_ = SearchOutcome::kRunning;
  std::string reason_;
};

}  // namespace wildos
