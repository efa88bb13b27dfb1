// GlobalPlanner: the plugin interface every WildOS global planner implements
// (pluginlib base class), shaped like OMPL's planners: a problem is set, solve()
// runs until done or until the termination condition fires and returns a status,
// and the solution path and the planner data are read back for execution and
// visualisation. It does not subclass ompl::base::Planner: that class plans in a
// sampled state space (SpaceInformation, StateValidityChecker), whereas these
// planners search a graph that arrives as a message; a fake state space would add
// machinery without meaning (README, "Planner plugins").
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ros/node_handle.h>

#include "wildos_core/planning/planner_reconfigure.h"
#include "wildos_core/planning/planning_graph.h"
#include "wildos_core/planning/scored_graph_planner.h"

namespace wildos_planner {

// The problem (OMPL: ProblemDefinition): the current (scored) graph, the robot,
// the goal (the triangulated estimate when there is one, else the prior g0).
struct PlanningProblem {
  wildos::PlanningGraph graph;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  bool goal_is_estimate = false;
  // kSearchAround: the goal (g0) was reached without the object; explore around it.
  wildos::GoalMode goal_mode = wildos::GoalMode::kReach;
  std::vector<wildos::NodeId> blacklist;  // frontier nodes the robot could not reach
  // Where the robot could not get to (the chosen frontier's position each time the
  // nodelet blacklisted): planners whose frontiers are not graph nodes avoid
  // frontiers within blacklist_radius of these.
  std::vector<Eigen::Vector2d> blacklisted_regions;
  double blacklist_radius = 5.0;
  // Long-range visual traversability for d~ (the nodelet's, alive while it plans; none:
  // geometry only). Planners that have no use for it ignore it.
  const wildos::VisualCostLayer* visual_layer = nullptr;
};

// OMPL: PlannerStatus, plus what exploration adds.
enum class PlannerStatus {
  kExactSolution,        // a path to the goal through the graph
  kApproximateSolution,  // a path to the most promising frontier
  kNoSolution,           // frontiers exist but none is reachable (or all blacklisted)
  kExhausted,            // nothing left to explore and the goal is not in the graph
  kGoalReached,          // the robot is within d_reach of the goal
  kInvalidProblem,       // no start node near the robot, a NaN goal, an empty graph
  kTimeout               // the termination condition fired first
};
const char* statusName(PlannerStatus status);

// OMPL: PlannerTerminationCondition — true when the planner must stop.
using TerminationCondition = std::function<bool()>;

// OMPL: PlannerData, for rviz: the auxiliary goal edges and the chosen frontier.
struct PlannerData {
  struct GoalEdge {
    wildos::NodeId node;
    Eigen::Vector2d position;
    double cost;  // the auxiliary edge: z(s) d~ (+inf when unreachable)
    double score = 0.0, safe_distance = 0.0;  // s and d~ of it
  };
  std::vector<GoalEdge> goal_edges;
  bool has_chosen_frontier = false;
  wildos::NodeId chosen_frontier = 0;
  Eigen::Vector2d chosen_frontier_position = Eigen::Vector2d::Zero();
  double cost = 0.0;
  // For the decision trace: the chosen exit's cost terms, the runner-up, the commitment.
  std::optional<wildos::FrontierChoice> chosen, runner_up;
  bool held_by_commitment = false;
  bool visual_layer_ignored = false;  // it left no way to the goal: geometry alone planned
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  // Reads the planner's parameters from its private namespace.
  virtual void initialize(const std::string& name, const ros::NodeHandle& private_nh) = 0;
  virtual void setProblem(const PlanningProblem& problem) = 0;
  // The same, taking the problem over: the nodelet hands each plan's graph to the
  // planner this way rather than copy it a second time (docs/soak-2km.md).
  virtual void setProblem(PlanningProblem&& problem) { setProblem(static_cast<const PlanningProblem&>(problem)); }
  virtual PlannerStatus solve(const TerminationCondition& done) = 0;
  // Robot position first; empty without a solution.
  virtual const std::vector<Eigen::Vector2d>& solutionPath() const = 0;
  // The point d_local along the solution path (the robot's position without one).
  virtual Eigen::Vector2d localGoal() const = 0;
  virtual PlannerData plannerData() const = 0;

  // Live tuning (dynamic_reconfigure's Planner.cfg). The planner's tunable fields now
  // (alpha, epsilon, commitment, its cost ratio, d_local; the blacklisting is the
  // nodelet's), or none for a planner without them.
  virtual std::optional<wildos::PlannerTuning> tuning() const { return std::nullopt; }
  // Forgets what the plugin keeps from plan to plan (a commitment, the grace's last path):
  // the nodelet's ~reset calls it, so that the next plan depends on the next graph only.
  virtual void clear() {}
  // Applies them from the next solve(); throws std::invalid_argument with the reason, and
  // changes nothing, when they are refused.
  virtual void tune(const wildos::PlannerTuning&) {
    throw std::invalid_argument("this planner plugin takes no live tuning of alpha, epsilon, commitment or d_local");
  }

 protected:
  GlobalPlanner() = default;
};

}  // namespace wildos_planner
