// ScoredGraphPlanner: high-level planning on the scored navigation graph, the
// paper's Algorithm 9 (Sec. IV-F): an auxiliary goal node joined to every frontier
// node v_i with cost z(s_i^(j)) d~(v_i, p_goal), z(s) = 1 - alpha log(s + epsilon)
// (Eq. planning_scale_func), Dijkstra from the node nearest the robot, and a local
// goal d_local along the path. Constant z = 2 gives the Vanilla GraphNav baseline.
#pragma once

#include <limits>
#include <optional>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/planning/coarse_grid.h"
#include "wildos_core/planning/planning_graph.h"

namespace wildos {

// Hysteresis against the oscillation of the paper's limitation 1: the frontier
// chosen last time is kept while it is still a selectable frontier and its total
// cost stays within cost_ratio of the best one. Off here (the literal Algorithm 9);
// the shipped planner configs switch it on, as measured in docs/RESULTS.md (fewer
// reversals, 10/10 instead of 9/10 successes on fence_corridor and dead_end).
struct CommitmentParams {
  bool enabled = false;
  double cost_ratio = 1.2;  // >= 1; 1 keeps the frontier only on a tie
  // [m] The best frontier within this distance of where the held node was holds the
  // commitment with it: the held node may have been explored (a neighbour carries on
  // the same frontier), its flag may have flickered, or its d~ may have jumped as the
  // map or the visual layer changed under it. Without it the commitment
  // let go each time the robot explored what it drove to, and the next choice lay
  // behind it as often as ahead. The authors' hold uses 10 m. 0: the held node only.
  // While the held node is still a frontier farther than d_local from the robot, it
  // keeps the commitment itself against its neighbours (within cost_ratio).
  double radius = 0.0;
  // Plans for which the last plan's path is kept when the commitment lets go (not for a
  // blacklisted frontier): a switch must win this many plans in a row. The graph adds
  // the next frontier ahead a few graphs after the robot explored the held one, and a
  // frontier's d~ or score jumps for a plan as the map changes; meanwhile the best
  // frontier elsewhere (often behind the robot) won for one cycle — a reversal each
  // time. 0: none.
  int grace_plans = 0;
};

class CommitmentPolicy {
 public:
  // Throws std::invalid_argument when cost_ratio < 1.
  explicit CommitmentPolicy(const CommitmentParams& params = CommitmentParams());

  const CommitmentParams& params() const { return params_; }
  // The frontier to hold on to, if the policy is enabled and one was recorded.
  std::optional<NodeId> held() const { return params_.enabled ? held_ : std::nullopt; }
  // Where the held frontier node was when it was recorded.
  const Eigen::Vector2d& heldPosition() const { return held_position_; }
  // The largest total cost at which the held frontier is still kept when the
  // best alternative costs best_cost.
  double keepBound(double best_cost) const { return params_.cost_ratio * best_cost; }
  bool keep(double held_cost, double best_cost) const { return held_cost <= keepBound(best_cost); }
  // Records the frontier chosen by a plan (none: nothing to hold any more).
  void record(std::optional<NodeId> chosen_frontier,
              const Eigen::Vector2d& position = Eigen::Vector2d::Zero()) {
    held_ = chosen_frontier;
    held_position_ = position;
  }
  void reset() { held_.reset(); }

 private:
  CommitmentParams params_;
  std::optional<NodeId> held_;
  Eigen::Vector2d held_position_ = Eigen::Vector2d::Zero();
};

struct ScoredGraphPlannerParams {
  double alpha = 20.0;  // alpha: heuristic scaling factor (parameter table)
  // epsilon of z(s) = 1 - alpha log(s + epsilon). The authors use none, so a zero
  // score costs +inf and silently blacklists the frontier. We keep the paper's
  // small constant: a zero-scored frontier costs z = 1 + 20 ln(1000) = 139 times
  // its distance, a last resort that stays selectable, so the robot does not stop
  // while a reachable frontier remains; hard exclusion is the blacklist's job.
  // 1e-3 is the constant the authors use for the same purpose elsewhere (the image
  // step cost, the triangulation weights). epsilon = 0 reproduces the authors'.
  double epsilon = 1e-3;
  int n_bins = PlanningGraph::kDefaultNumBins;  // N_bins: must match the graph's
  double s_def = 0.3;                // s_def: score of an unscored frontier (or of a NaN score)
  double d_local = 5.0;              // d_local [m]: local goal distance along the path
  double goal_radius = 3.0;          // [m] nodes this close to the goal join it directly ...
  // ... when the goal also lies within their explored (free) disc plus this much: beyond
  // it there may be a wall between them (a goal 2.7 m from a node, across a wall 1.5 m
  // thick, held the robot at the wall). 1 m leaves room for the half-width of an object
  // whose centre is the goal; +inf joins every node within goal_radius.
  double goal_join_clearance = 1.0;  // [m]
  double d_reach = 0.5;              // d_reach [m]: goal acceptance radius
  double max_start_distance = 10.0;  // [m] (r_max): farther from every node = no start
  // [m] nodes this near the robot start the search too, at their distance beyond the
  // nearest node's (0: the nearest node alone, Algorithm 9).
  double start_radius = 0.0;
  // The heading bin j of a frontier's score. Algorithm 9 takes the straight heading to
  // the goal. Where d~ goes round a barrier, that heading looks at the barrier (a low
  // score) from beside it and at open ground (a high score) from far behind it, and the
  // robot turned back to where the goal only looked open. > 0: the heading to the point
  // this far along the frontier's own way to the goal (d~'s). 0: the straight heading.
  double bin_lookahead = 0.0;  // [m]
  // [m] (H) how far z(s) weighs d~: exit cost w d~ + (z - 1) min(d~, H). A score judges
  // what the cameras saw just beyond the frontier, not the 100 m after it; with all of
  // d~ scaled, a score change of 0.05 moved a far goal's cost by 100 m, more than any
  // way through the graph, and the robot crossed the map for it. +inf: z d~ (Alg. 9).
  double score_horizon = std::numeric_limits<double>::infinity();
  // (w) d~'s weight of its own: exit cost w d~ + (z - 1) min(d~, H). 1 with H = +inf is
  // Algorithm 9's z d~; 2 weighs the way to the goal as Vanilla GraphNav does (z = 2), so
  // that with equal scores WildOS plans as Vanilla does and the scores only add to it.
  double distance_weight = 1.0;
  CoarseGridParams coarse_grid;      // 1 m cells, 10 m margin
  // When set, z(s) = constant_z for every frontier: 2.0 is Vanilla GraphNav.
  std::optional<double> constant_z;
  std::vector<NodeId> blacklist;  // nodes never taken as the exit to the goal
  CommitmentParams commitment;
  // [m] The runner-up of a plan (for the decision trace) is the best exit at least
  // this far from the chosen one: its neighbours on the same frontier are no choice.
  double runner_up_separation = 10.0;
  // [m] Frontiers this near the robot or the chosen frontier always get their auxiliary
  // edge in PlanResult::frontier_edges (the nodelet's decision record lists those within
  // 15 m of the robot, its blacklist those within blacklist_radius, 5 m, of the chosen one).
  double report_radius = 15.0;
  // true: d~ of every frontier from one grid over the whole graph, every plan (the
  // reference of the equivalence tests and benchmarks). false: the same decisions with
  // d~ only of the frontiers that can still win (a grid window round the goal, grown
  // when a frontier outside it might win), so that a plan's cost does not grow with the
  // graph left behind the robot (issues 21, 25).
  bool exhaustive = false;
};

// What the goal is to the plan. kReach: drive to it (Algorithm 9). kSearchAround: the
// goal was reached without the object (g0 is coarse), so nothing joins it directly and
// the frontiers around it are explored, nearest (by path and z d~ to it) first.
enum class GoalMode { kReach, kSearchAround };

enum class PlanStatus {
  kExactSolution,        // the path reaches the goal through a node that joins it
  kApproximateSolution,  // the path ends at a frontier node
  kGoalReached,          // the robot is within d_reach of the goal
  kNoSolution,           // neither the goal nor any frontier can be reached
  kExhausted,            // no frontier node is left and the goal is not near the graph
  kNoStart,              // the robot is farther than max_start_distance from every node
  kInvalidGoal,          // the goal is NaN or infinite
};
const char* toString(PlanStatus status);

// The auxiliary edge e_goal(v_i) of one frontier node, for visualisation.
struct FrontierEdge {
  NodeId id = 0;
  int bin = 0;                 // j: the heading bin from the node toward the goal
  double score = 0.0;          // s_i^(j) used (s_def when unscored)
  double z = 0.0;              // z(s_i^(j))
  double safe_distance = 0.0;  // d~(v_i, p_goal)
  double cost = 0.0;           // z d~; +inf when blacklisted or unreachable
  bool blacklisted = false;
};

// A frontier node as an exit of the plan: the chosen one or the runner-up.
struct FrontierChoice {
  NodeId id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the node's
  int bin = 0;
  double score = 0.0, z = 0.0, safe_distance = 0.0;
  double path_cost = 0.0;  // [m] through the graph from the start node
  double cost = 0.0;       // path_cost + z d~
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoSolution;
  std::vector<NodeId> node_path;  // start node ... exit node
  // Robot position, node positions, then the goal (exact solution) or the mean of
  // the chosen frontier's points (approximate solution).
  std::vector<Eigen::Vector2d> path;
  // d_local along `path` (its end when shorter); the robot position when there is
  // no path, the goal when it is reached.
  Eigen::Vector2d local_goal = Eigen::Vector2d::Zero();
  std::optional<NodeId> start_node;
  std::optional<NodeId> chosen_frontier;     // the exit node of an approximate solution
  // Total cost to the auxiliary goal node; +inf without a path, 0 at the goal.
  double cost = std::numeric_limits<double>::infinity();
  bool held_by_commitment = false;           // the commitment kept the previous frontier
  // The visual layer left no frontier a way to the goal: d~ of this plan is geometry's.
  bool visual_layer_ignored = false;
  std::optional<FrontierChoice> chosen;      // the exit frontier, with its terms
  // The best exit at least runner_up_separation from the chosen one (a frontier or the
  // goal itself), among those costing up to twice as much; none beyond that.
  std::optional<FrontierChoice> runner_up;
  // In node order; empty when planning stopped before the search (invalid goal, goal
  // reached, no start). Exhaustive: one per frontier node of the graph. Otherwise every
  // frontier whose d~ the plan needed, and every one within report_radius of the robot
  // or the chosen frontier (d~ and cost +inf for those of them the window did not reach:
  // their d~ exceeds |robot - goal| + 30 m).
  std::vector<FrontierEdge> frontier_edges;
};

class ScoredGraphPlanner {
 public:
  // Throws std::invalid_argument on parameters outside their domain.
  explicit ScoredGraphPlanner(const ScoredGraphPlannerParams& params = ScoredGraphPlannerParams());

  // Algorithm 9. Not const: it keeps the commitment state and reuses its scratch.
  // Throws std::invalid_argument when graph.numBins() != params.n_bins and
  // std::length_error when the graph is too large for the coarse grid.
  PlanResult plan(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                  const Eigen::Vector2d& goal, GoalMode mode = GoalMode::kReach);

  // z(s) of Eq. planning_scale_func (or the constant); +inf for s + epsilon <= 0.
  double z(double s) const;
  // The auxiliary edge's cost: z d~ within the score horizon, d~ beyond it.
  double exitCost(double z, double safe_distance) const;

  const ScoredGraphPlannerParams& params() const { return params_; }
  void setBlacklist(const std::vector<NodeId>& ids);
  bool isBlacklisted(NodeId id) const { return blacklist_.count(id) != 0; }
  const CommitmentPolicy& commitment() const { return commitment_; }
  void resetCommitment() { commitment_.reset(); }
  // The grid of the last plan that needed one (for visualisation and tests).
  const CoarseGrid& coarseGrid() const { return grid_; }
  // Long-range visual evidence for d~ (not owned, must outlive the plans; nullptr: none).
  void setVisualCostLayer(const VisualCostLayer* layer) { grid_.setVisualCostLayer(layer); }

 private:
  struct QueueEntry {
    double d;
    NodeIndex node;  // numNodes() stands for the auxiliary goal node
    bool operator<(const QueueEntry& o) const { return d < o.d || (d == o.d && node < o.node); }
  };
  double scoreOf(const PlanningGraph& graph, NodeIndex index, int bin) const;
  void addExitEdges(const PlanningGraph& graph, const Eigen::Vector2d& goal, GoalMode mode,
                    PlanResult& result);
  // The exit the commitment keeps instead of `exit`, if any.
  std::optional<NodeIndex> heldExit(const PlanningGraph& graph, const Eigen::Vector2d& robot, NodeIndex exit);
  FrontierChoice choiceOf(const PlanningGraph& graph, const PlanResult& result, NodeIndex exit) const;
  void findRunnerUp(const PlanningGraph& graph, NodeIndex exit, PlanResult& result);
  // The lazy (windowed) exits, params.exhaustive false: see scored_graph_planner.cpp.
  std::optional<NodeIndex> chooseExit(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                      const Eigen::Vector2d& goal, GoalMode mode, NodeIndex start,
                                      PlanResult& result);
  void addExactExits(const PlanningGraph& graph, const Eigen::Vector2d& goal, GoalMode mode);
  void openWindow(const PlanningGraph& graph);
  bool growWindow(const PlanningGraph& graph);
  void evaluateFrontier(const PlanningGraph& graph, NodeIndex i, const Eigen::Vector2d& goal);
  double exitOf(const PlanningGraph& graph, NodeIndex i) const;
  void resolveForCommitment(const PlanningGraph& graph, NodeIndex exit);
  void findRunnerUpLazy(const PlanningGraph& graph, NodeIndex exit, PlanResult& result);
  void reportNear(const PlanningGraph& graph, const Eigen::Vector2d& p, const Eigen::Vector2d& goal);
  void resetScratch(size_t n);
  void finishEdges(const PlanningGraph& graph, PlanResult& result);
  void touch(NodeIndex i) {
    if (!touched_mark_[i]) {
      touched_mark_[i] = 1;
      touched_.push_back(i);
    }
  }
  // Dijkstra from `start` to the auxiliary goal node; returns the exit node (the
  // last graph node of the best path) or none. Leaves the queue for resumeUntil.
  std::optional<NodeIndex> search(const PlanningGraph& graph, const Eigen::Vector2d& robot, NodeIndex start);
  // Continues the search until `node` is settled or the queue's next cost exceeds
  // `bound`; returns whether `node` is settled.
  bool resumeUntil(const PlanningGraph& graph, NodeIndex node, double bound);
  void push(double d, NodeIndex node);
  QueueEntry pop();
  void settle(const PlanningGraph& graph, NodeIndex u, double d);
  void finishPath(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                  const Eigen::Vector2d& goal, NodeIndex exit, PlanResult& result) const;

  ScoredGraphPlannerParams params_;
  std::unordered_set<NodeId> blacklist_;
  CommitmentPolicy commitment_;
  CoarseGrid grid_;
  // Per-plan scratch sized to the graph, kept to avoid reallocation.
  std::vector<double> dist_;
  std::vector<double> exit_cost_;  // auxiliary edge cost per node (+inf: none)
  std::vector<uint8_t> exact_exit_;
  std::vector<NodeIndex> parent_;
  std::vector<uint8_t> settled_;
  std::vector<NodeIndex> near_goal_;
  std::vector<NodeIndex> nearby_;
  std::vector<int32_t> edge_of_;  // per node: its index in edges_ or -1
  std::vector<FrontierEdge> edges_;  // this plan's frontier edges, as they were evaluated
  std::vector<NodeIndex> edge_nodes_;  // the node of each of edges_
  // Lazy exits. resolved_: the node's exit cost in exit_cost_ is exact (an exact exit, or a
  // frontier whose d~ the window holds). A frontier not resolved costs more than
  // unresolved_bound_ (z's least value times the window's exact radius).
  bool lazy_ = false;
  double z_lb_ = 0.0;           // the least z any score gives
  double window_slack_ = 0.0;   // [m] window radius beyond |robot - goal|
  double unresolved_bound_ = 0.0;
  double min_exit_ = 0.0;       // the least exit cost any node can have
  bool any_finite_ = false;     // a resolved frontier has a finite d~
  Eigen::Vector2d robot_ = Eigen::Vector2d::Zero(), goal_ = Eigen::Vector2d::Zero();
  size_t resolved_frontiers_ = 0;
  std::vector<uint8_t> resolved_;
  std::vector<NodeIndex> window_nodes_;
  // Every node whose scratch entries this plan wrote: the next resets only those.
  std::vector<NodeIndex> touched_;
  std::vector<uint8_t> touched_mark_;
  bool scratch_dirty_ = true;  // an exhaustive plan wrote every entry
  // The commitment let go of a frontier that was not blacklisted (set by heldExit).
  bool held_let_go_ = false;
  int grace_left_ = 0;
  PlanResult last_;  // the last plan that chose a frontier afresh, for the grace
  std::vector<QueueEntry> queue_;
};

// The point `distance` metres along a polyline (its last point when shorter).
Eigen::Vector2d pointAlongPath(const std::vector<Eigen::Vector2d>& path, double distance);

// The local goal (carrot): `distance` along a plan's path (path[0] = the robot) beyond
// the path's point nearest the robot. The path runs through the start node, which may
// lie behind the robot; walking from the robot itself spends the first metres going
// back and, where the path then passes the robot again, lands on the robot (a robot
// 5 m short of the goal stood still). The nearest point is sought only within the
// first |robot - start node| + distance of the path, so that a path that later comes
// back near the robot (round a fence) is not cut short. A robot before the start
// node walks from itself. The carrot is never farther than `distance` from the robot.
Eigen::Vector2d carrotAlongPath(const std::vector<Eigen::Vector2d>& path, double distance);

}  // namespace wildos
