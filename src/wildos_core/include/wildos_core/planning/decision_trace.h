// DecisionTrace: every planning decision explained. One DecisionRecord per planning
// cycle says what the planner chose and why (the chosen frontier with the terms of its
// cost, the runner-up, whether the commitment held, the goal and its source, the
// blacklist's changes); the trace compares it with the record before and marks the
// turning points: the first choice, a switch of frontier, a change of goal (with its
// cause) and a reversal of the local goal's direction — the oscillation of the
// paper's limitation 1, counted as the simulator counts it (GoalReversalCounter).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/planning/scored_graph_planner.h"

namespace wildos {

struct DecisionRecord {
  double stamp = 0.0;  // [s] of the graph planned on
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  Eigen::Vector2d local_goal = Eigen::Vector2d::Zero();
  std::string goal_source;  // g0, g0_search, triangulation, lidar, ... ("" = no goal)
  std::string status;       // the planner's status name
  std::optional<FrontierChoice> chosen, runner_up;
  // The exits near the robot (the frontiers it could carry on with), with the terms of
  // their auxiliary edge: why it chose to go elsewhere when it turned back.
  struct NearbyExit {
    NodeId id = 0;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double score = 0.0, safe_distance = 0.0, exit_cost = 0.0;
  };
  std::vector<NearbyExit> nearby;
  bool held_by_commitment = false;
  bool visual_layer_ignored = false;  // it left no way to the goal this cycle
  std::vector<NodeId> blacklisted;                 // frontier nodes blacklisted this cycle
  std::vector<Eigen::Vector2d> rejected_goals;     // goals given up this cycle
  std::string goal_event;   // why the goal changed this cycle, when the caller knows
  double planning_time_ms = 0.0;

  // Set by DecisionTrace::add.
  bool first = false;            // the first record with a goal
  bool frontier_switch = false;  // another frontier than last cycle's (not its neighbour)
  bool goal_switch = false;      // another goal or goal source than last cycle's
  bool reversal = false;         // the local goal points back the way the robot was sent
  std::string why;               // the cause of a switch, in words

  bool turningPoint() const { return first || frontier_switch || goal_switch || reversal; }
};

struct DecisionTraceParams {
  double reversal_angle_deg = 120.0;  // as the simulator's reversal count
  double min_local_goal_distance = 1.0;  // [m] nearer local goals have no direction
  double goal_move_distance = 2.0;    // [m] a goal that moved less is the same goal
  double frontier_separation = 10.0;  // [m] a frontier this close to the last is no switch
};

class DecisionTrace {
 public:
  // Throws std::invalid_argument on a negative or non-finite parameter.
  explicit DecisionTrace(const DecisionTraceParams& params = {});

  // Marks `record`'s turning points against the previous record and keeps it.
  void add(DecisionRecord& record);
  void reset();
  size_t reversals() const { return reversals_; }

 private:
  DecisionTraceParams params_;
  std::optional<DecisionRecord> last_;
  std::optional<Eigen::Vector2d> last_direction_;
  size_t reversals_ = 0;
};

// One line of decisions.jsonl (no newline); NaN and infinite values are null.
std::string toJsonLine(const DecisionRecord& record);

}  // namespace wildos
