#include "wildos_core/planning/scored_graph_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wildos {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NodeIndex kNoParent = std::numeric_limits<NodeIndex>::max();
// [m] The first window round the goal reaches this far beyond the robot: the frontiers
// near the robot, which win almost every plan, get their d~ from it.
constexpr double kInitialSlack = 30.0;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("ScoredGraphPlanner: ") + what);
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution:
      return "exact solution";
    case PlanStatus::kApproximateSolution:
      return "approximate solution";
    case PlanStatus::kGoalReached:
      return "goal reached";
    case PlanStatus::kNoSolution:
      return "no solution";
    case PlanStatus::kExhausted:
      return "exhausted";
    case PlanStatus::kNoStart:
      return "no start";
    case PlanStatus::kInvalidGoal:
      return "invalid goal";
  }
  return "unknown";
}

CommitmentPolicy::CommitmentPolicy(const CommitmentParams& params) : params_(params) {
  if (!(params.cost_ratio >= 1.0))
    throw std::invalid_argument("CommitmentPolicy: cost_ratio must be >= 1");
}

Eigen::Vector2d pointAlongPath(const std::vector<Eigen::Vector2d>& path, double distance) {
  if (path.empty()) return Eigen::Vector2d::Zero();
  double left = std::max(0.0, distance);
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d step = path[k] - path[k - 1];
    const double length = step.norm();
    if (left <= length && length > 0.0) return path[k - 1] + step * (left / length);
    left -= length;
  }
  return path.back();
}

Eigen::Vector2d carrotAlongPath(const std::vector<Eigen::Vector2d>& path, double distance) {
  if (path.size() < 3) return pointAlongPath(path, distance);
  const Eigen::Vector2d& robot = path[0];
  const double to_start = (path[1] - robot).norm();
  const double window = to_start + std::max(0.0, distance);
  double best = std::numeric_limits<double>::infinity(), best_along = 0.0;
  bool before_start = true;
  double along = to_start;  // path length at path[k - 1]
  for (size_t k = 2; k < path.size() && along - to_start <= window; ++k) {
    const Eigen::Vector2d a = path[k - 1], step = path[k] - a;
    const double length = step.norm();
    const double t = length > 0.0 ? std::clamp((robot - a).dot(step) / (length * length), 0.0, 1.0) : 0.0;
    const double d = (robot - (a + t * step)).norm();
    if (d < best) {
      best = d;
      best_along = along + t * length;
      before_start = k == 2 && t == 0.0;
    }
    along += length;
  }
  // The robot is before the start node: the way to it is the way ahead.
  if (before_start) return pointAlongPath(path, distance);
  // Less the robot's offset from the path: the carrot stays within `distance` of it.
  return pointAlongPath(path, best_along + std::max(0.0, distance - best));
}

ScoredGraphPlanner::ScoredGraphPlanner(const ScoredGraphPlannerParams& params)
    : params_(params),
      blacklist_(params.blacklist.begin(), params.blacklist.end()),
      commitment_(params.commitment),
      grid_(params.coarse_grid) {
  require(params.alpha > 0.0 && std::isfinite(params.alpha), "alpha must be > 0");
  require(params.epsilon >= 0.0 && std::isfinite(params.epsilon), "epsilon must be >= 0");
  require(params.n_bins >= 1, "n_bins must be >= 1");
  require(params.s_def >= 0.0 && params.s_def <= 1.0, "s_def must lie in [0, 1]");
  require(params.d_local >= 0.0 && std::isfinite(params.d_local), "d_local must be >= 0");
  require(params.goal_radius >= 0.0 && std::isfinite(params.goal_radius),
          "goal_radius must be >= 0");
  require(params.goal_join_clearance >= 0.0, "goal_join_clearance must be >= 0");  // +inf allowed
  require(params.d_reach >= 0.0 && std::isfinite(params.d_reach), "d_reach must be >= 0");
  require(params.max_start_distance > 0.0, "max_start_distance must be > 0");
  require(!params.constant_z || (*params.constant_z > 0.0 && std::isfinite(*params.constant_z)),
          "constant_z must be > 0");
  require(params.commitment.radius >= 0.0 && std::isfinite(params.commitment.radius),
          "commitment radius must be >= 0");
  require(params.commitment.grace_plans >= 0, "commitment grace_plans must be >= 0");
  require(params.runner_up_separation >= 0.0, "runner_up_separation must be >= 0");
  require(params.bin_lookahead >= 0.0 && std::isfinite(params.bin_lookahead), "bin_lookahead must be >= 0");
  require(params.score_horizon > 0.0, "score_horizon must be > 0");  // +inf allowed
  require(params.distance_weight > 0.0 && std::isfinite(params.distance_weight),
          "distance_weight must be > 0");
  require(params.start_radius >= 0.0 && std::isfinite(params.start_radius), "start_radius must be >= 0");
  require(params.report_radius >= 0.0 && std::isfinite(params.report_radius), "report_radius must be >= 0");
  // The least z of any score in [0, 1] (z falls as s grows). The lazy exits bound a
  // frontier's cost from below by z_lb d~_lb, which needs the exit cost to grow with d~.
  z_lb_ = params.constant_z ? *params.constant_z : z(1.0);
}

void ScoredGraphPlanner::setBlacklist(const std::vector<NodeId>& ids) {
  params_.blacklist = ids;
  blacklist_ = std::unordered_set<NodeId>(ids.begin(), ids.end());
}

double ScoredGraphPlanner::z(double s) const {
  if (params_.constant_z) return *params_.constant_z;
  const double v = s + params_.epsilon;
  return v > 0.0 ? 1.0 - params_.alpha * std::log(v) : kInf;
}

double ScoredGraphPlanner::exitCost(double z, double safe_distance) const {
  // z = inf (a zero score with epsilon = 0) times d~ = 0 would be NaN.
  if (std::isinf(z) || std::isinf(safe_distance)) return kInf;
  const double w = params_.distance_weight;
  if (std::isinf(params_.score_horizon)) return (w - 1.0 + z) * safe_distance;
  return w * safe_distance + (z - 1.0) * std::min(safe_distance, params_.score_horizon);
}

double ScoredGraphPlanner::scoreOf(const PlanningGraph& graph, NodeIndex index, int bin) const {
  const float* s = graph.scores(index);
  if (s == nullptr || !std::isfinite(s[bin])) return params_.s_def;
  return std::clamp(static_cast<double>(s[bin]), 0.0, 1.0);
}

void ScoredGraphPlanner::addExitEdges(const PlanningGraph& graph, const Eigen::Vector2d& goal,
                                      GoalMode mode, PlanResult& result) {
  addExactExits(graph, goal, mode);
  const std::vector<NodeIndex>& frontiers = graph.frontierIndices();
  if (frontiers.empty()) return;
  // One search from the goal gives d~ of every frontier (DESIGN principle 6).
  grid_.build(graph);
  grid_.computeDistances(goal);
  // Vision is a preference, not a proof: when what it blocks leaves no frontier a way
  // to the goal (a false wall, or a barrier whose opening it has not seen), d~ falls
  // back to geometry alone rather than stop the robot.
  if (const VisualCostLayer* layer = grid_.visualCostLayer()) {
    bool any = false;
    for (NodeIndex i : frontiers) any = any || std::isfinite(grid_.safeDistance(graph, i));
    if (!any) {
      grid_.setVisualCostLayer(nullptr);
      grid_.build(graph);
      grid_.computeDistances(goal);
      grid_.setVisualCostLayer(layer);
      result.visual_layer_ignored = true;
    }
  }
  edges_.reserve(frontiers.size());
  for (NodeIndex i : frontiers) {
    const PlanningNode& v = graph.node(i);
    FrontierEdge e;
    e.id = v.id;
    Eigen::Vector2d heading = goal - v.position;
    // d~ and the route point in one pass over the frontier points (they search the
    // same cells): this loop runs over every frontier ever left open, so it grows with
    // the distance driven.
    if (!v.frontier_points.empty()) {
      const CoarseGrid::Way way = grid_.way(v.frontier_points, params_.bin_lookahead);
      if (way.route_point && (*way.route_point - v.position).norm() > 1e-6)
        heading = *way.route_point - v.position;
      e.safe_distance = way.distance;
    } else {
      e.safe_distance = grid_.safeDistance(graph, i);
    }
    e.bin = graph.headingBin(heading);
    e.score = scoreOf(graph, i, e.bin);
    e.z = z(e.score);
    e.blacklisted = isBlacklisted(v.id);
    e.cost = e.blacklisted ? kInf : exitCost(e.z, e.safe_distance);
    // A frontier node that joins the goal directly keeps that exact exit.
    if (!exact_exit_[i]) exit_cost_[i] = e.cost;
    edge_of_[i] = static_cast<int32_t>(edges_.size());
    edges_.push_back(e);
    edge_nodes_.push_back(i);
  }
}

// The queue is a 4-ary min-heap: half the depth of a binary heap, and the four
// children of an entry (16 bytes each) share one cache line.
void ScoredGraphPlanner::push(double d, NodeIndex node) {
  const QueueEntry e{d, node};
  size_t i = queue_.size();
  queue_.push_back(e);
  while (i > 0) {
    const size_t parent = (i - 1) / 4;
    if (!(e < queue_[parent])) break;
    queue_[i] = queue_[parent];
    i = parent;
  }
  queue_[i] = e;
}

ScoredGraphPlanner::QueueEntry ScoredGraphPlanner::pop() {
  const QueueEntry top = queue_.front();
  const QueueEntry last = queue_.back();
  queue_.pop_back();
  const size_t n = queue_.size();
  if (n == 0) return top;
  size_t i = 0;
  while (true) {
    const size_t first = 4 * i + 1;
    if (first >= n) break;
    size_t best = first;
    const size_t end = std::min(first + 4, n);
    for (size_t c = first + 1; c < end; ++c)
      if (queue_[c] < queue_[best]) best = c;
    if (!(queue_[best] < last)) break;
    queue_[i] = queue_[best];
    i = best;
  }
  queue_[i] = last;
  return top;
}

void ScoredGraphPlanner::settle(const PlanningGraph& graph, NodeIndex u, double d) {
  settled_[u] = 1;
  // No test for settled neighbours: with non-negative costs they never improve,
  // and the unpredictable branch would cost more than the comparison it saves.
  for (const PlanningEdge& e : graph.edges(u)) {
    const double nd = d + e.cost;
    if (nd < dist_[e.to]) {
      if (dist_[e.to] == kInf) touch(e.to);  // first reached: the next plan resets it
      dist_[e.to] = nd;
      parent_[e.to] = u;
      push(nd, e.to);
    }
  }
}

std::optional<NodeIndex> ScoredGraphPlanner::search(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                                    NodeIndex start) {
  const NodeIndex goal_node = static_cast<NodeIndex>(graph.numNodes());
  if (!lazy_) {
    dist_.assign(graph.numNodes(), kInf);
    parent_.assign(graph.numNodes(), kNoParent);
    settled_.assign(graph.numNodes(), 0);
  } else {
    for (NodeIndex i : touched_) {  // a search again after the window grew
      dist_[i] = kInf;
      parent_[i] = kNoParent;
      settled_[i] = 0;
    }
  }
  queue_.clear();
  // Every path to the auxiliary goal ends with an auxiliary edge, so a node at
  // distance d cannot lead to the goal for less than d + min_exit: the goal entry
  // is queued at its cost minus min_exit, and once popped no node left can beat it.
  // This keeps the search near the robot when the exits cost far more than the
  // way to them (z d~, with z from about 1 up to 139), and is exact.
  const double min_exit = min_exit_;
  if (std::isinf(min_exit)) return std::nullopt;
  double best = kInf;
  std::optional<NodeIndex> exit;
  touch(start);
  dist_[start] = 0.0;
  push(0.0, start);
  // With a start radius every node that near starts the search at its distance from the
  // robot: the way out no longer jumps when the nearest node changes as the robot moves
  // (two routes round a hedge traded places 60 times in one mission, the robot between).
  if (params_.start_radius > 0.0) {
    nearby_.clear();
    graph.nodesWithin(robot, params_.start_radius, nearby_);
    const double base = (graph.node(start).position - robot).norm();
    for (NodeIndex v : nearby_) {
      const double d = std::max(0.0, (graph.node(v).position - robot).norm() - base);
      if (d < dist_[v]) {
        touch(v);
        dist_[v] = d;
        push(d, v);
      }
    }
  }
  while (!queue_.empty()) {
    const QueueEntry e = pop();
    if (e.node == goal_node) return exit;
    if (settled_[e.node]) continue;  // lazy deletion of superseded entries
    const double through = e.d + exitOf(graph, e.node);
    if (through < best) {
      best = through;
      exit = e.node;
      push(through - min_exit, goal_node);
    }
    settle(graph, e.node, e.d);
  }
  return exit;
}

bool ScoredGraphPlanner::resumeUntil(const PlanningGraph& graph, NodeIndex node, double bound) {
  const NodeIndex goal_node = static_cast<NodeIndex>(graph.numNodes());
  auto done = [&] { return node < goal_node && settled_[node]; };
  while (!done() && !queue_.empty() && queue_.front().d <= bound) {
    const QueueEntry e = pop();
    if (e.node == goal_node || settled_[e.node]) continue;
    settle(graph, e.node, e.d);
  }
  return done();
}

std::optional<NodeIndex> ScoredGraphPlanner::heldExit(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                                      NodeIndex exit) {
  const std::optional<NodeId> held = commitment_.held();
  // Commitment applies to exploration only: a path to the goal itself always wins.
  if (!held || exact_exit_[exit] || graph.node(exit).id == *held) return std::nullopt;
  const double radius = commitment_.params().radius;
  nearby_.clear();
  held_let_go_ = false;
  const std::optional<NodeIndex> h = graph.indexOf(*held);
  if (radius > 0.0) {
    // The best choice carries on the held frontier. Two of its nodes on either side of
    // the robot traded places plan after plan (a reversal each time), so the held node
    // itself is kept while it is still a frontier that costs little more. Within the
    // local goal's reach the best neighbour carries on, unless it lies on the robot's
    // other side: at a start among a few nodes all within d_local, two of them traded
    // places five times in 1.4 s.
    if ((graph.node(exit).position - commitment_.heldPosition()).norm() <= radius) {
      if (!h || !graph.node(*h).is_frontier || exact_exit_[*h] || !std::isfinite(exit_cost_[*h]))
        return std::nullopt;
      const Eigen::Vector2d to_held = graph.node(*h).position - robot;
      const bool behind = to_held.dot(graph.node(exit).position - robot) < 0.0;
      if (to_held.norm() <= params_.d_reach || (to_held.norm() <= params_.d_local && !behind))
        return std::nullopt;
      const double best = dist_[exit] + exit_cost_[exit];
      if (resumeUntil(graph, *h, commitment_.keepBound(best) - exit_cost_[*h]) &&
          commitment_.keep(dist_[*h] + exit_cost_[*h], best))
        return *h;
      return std::nullopt;
    }
    // The held node's neighbours carry its frontier on too, whether it went (explored)
    // or stayed but got dear (its d~ jumped as the layer or the map changed under it).
    graph.nodesWithin(commitment_.heldPosition(), radius, nearby_);
  }
  if (h && graph.node(*h).is_frontier) nearby_.push_back(*h);
  const double best = dist_[exit] + exit_cost_[exit];
  // Where the last plan was taking the robot. A neighbour behind the robot does not carry
  // the held frontier on: when the held node is explored under the robot, the way on lies
  // ahead (its next node is often not added yet; the grace keeps the last path until it
  // is), and the one behind turns it round (fence_gate: a node 8 m back took over).
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();
  if (last_.path.size() >= 2) {
    std::vector<Eigen::Vector2d> way = last_.path;
    way.front() = robot;
    heading = carrotAlongPath(way, params_.d_local) - robot;
  }
  std::optional<NodeIndex> kept;
  double kept_cost = kInf;
  for (NodeIndex c : nearby_) {
    // Still a frontier, not blacklisted, with a finite d~, not behind; searched on only
    // as far as it could still be kept.
    if (exact_exit_[c] || !std::isfinite(exit_cost_[c]) ||
        (c != h && (graph.node(c).position - robot).dot(heading) < 0.0) ||
        !resumeUntil(graph, c, commitment_.keepBound(best) - exit_cost_[c]))
      continue;
    if (dist_[c] + exit_cost_[c] < kept_cost) {
      kept = c;
      kept_cost = dist_[c] + exit_cost_[c];
    }
  }
  if (kept && commitment_.keep(kept_cost, best)) return kept;
  // Let go: the grace keeps the last path a few plans more, against frontiers that
  // flicker — the next one ahead not added yet, or the held one dear for a moment as the
  // map changed under it. Not when the held node was blacklisted, nor when it is not in
  // this graph at all: the last path may not lie on it (the fuzzer's stack replayed a
  // path of the graph before a reset).
  held_let_go_ = h && !isBlacklisted(graph.node(*h).id);
  return std::nullopt;
}

FrontierChoice ScoredGraphPlanner::choiceOf(const PlanningGraph& graph, const PlanResult& result,
                                            NodeIndex exit) const {
  FrontierChoice c;
  c.id = graph.node(exit).id;
  c.position = graph.node(exit).position;
  c.path_cost = dist_[exit];
  c.cost = dist_[exit] + exit_cost_[exit];
  (void)result;
  if (edge_of_[exit] >= 0) {
    const FrontierEdge& e = edges_[static_cast<size_t>(edge_of_[exit])];
    c.bin = e.bin;
    c.score = e.score;
    c.z = e.z;
    c.safe_distance = e.safe_distance;
  }
  return c;
}

void ScoredGraphPlanner::findRunnerUp(const PlanningGraph& graph, NodeIndex exit, PlanResult& result) {
  const double bound = 2.0 * result.cost;
  resumeUntil(graph, static_cast<NodeIndex>(graph.numNodes()), bound);
  const Eigen::Vector2d& chosen = graph.node(exit).position;
  std::optional<NodeIndex> best;
  double best_cost = kInf;
  for (NodeIndex i : graph.frontierIndices()) {
    if (!settled_[i] || exact_exit_[i] ||
        (graph.node(i).position - chosen).norm() < params_.runner_up_separation)
      continue;
    const double cost = dist_[i] + exit_cost_[i];
    if (cost <= bound && cost < best_cost) {
      best = i;
      best_cost = cost;
    }
  }
  if (best) result.runner_up = choiceOf(graph, result, *best);
}

void ScoredGraphPlanner::finishPath(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                    const Eigen::Vector2d& goal, NodeIndex exit,
                                    PlanResult& result) const {
  std::vector<NodeIndex> chain;
  for (NodeIndex v = exit; v != kNoParent; v = parent_[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  result.node_path.reserve(chain.size());
  result.path.reserve(chain.size() + 2);
  result.path.push_back(robot);
  for (NodeIndex v : chain) {
    result.node_path.push_back(graph.node(v).id);
    result.path.push_back(graph.node(v).position);
  }
  if (exact_exit_[exit]) {
    result.path.push_back(goal);
  } else if (!graph.node(exit).frontier_points.empty()) {
    // As the authors do: end where the frontier is, not at the node that sees it.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2f& p : graph.node(exit).frontier_points) mean += p.cast<double>();
    result.path.push_back(mean / static_cast<double>(graph.node(exit).frontier_points.size()));
  }
  result.local_goal = carrotAlongPath(result.path, params_.d_local);
}

PlanResult ScoredGraphPlanner::plan(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                    const Eigen::Vector2d& goal, GoalMode mode) {
  if (graph.numBins() != params_.n_bins)
    throw std::invalid_argument("ScoredGraphPlanner: the graph has " +
                                std::to_string(graph.numBins()) + " heading bins, N_bins is " +
                                std::to_string(params_.n_bins));
  PlanResult result;
  result.local_goal = robot;
  if (!goal.allFinite()) {
    result.status = PlanStatus::kInvalidGoal;
    return result;
  }
  if (mode == GoalMode::kReach && robot.allFinite() && (robot - goal).norm() <= params_.d_reach) {
    result.status = PlanStatus::kGoalReached;
    result.cost = 0.0;
    result.path = {robot, goal};
    result.local_goal = goal;
    commitment_.record(std::nullopt);
    return result;
  }
  const std::optional<NodeIndex> start = graph.nearestNode(robot);
  if (!start || (graph.node(*start).position - robot).norm() > params_.max_start_distance) {
    result.status = PlanStatus::kNoStart;
    return result;
  }
  result.start_node = graph.node(*start).id;

  std::optional<NodeIndex> exit = chooseExit(graph, robot, goal, mode, *start, result);
  if (!exit) {
    const bool exhausted = graph.numFrontierNodes() == 0 && near_goal_.empty();
    result.status = exhausted ? PlanStatus::kExhausted : PlanStatus::kNoSolution;
    commitment_.record(std::nullopt);
    finishEdges(graph, result);
    return result;
  }
  resolveForCommitment(graph, *exit);
  held_let_go_ = false;
  if (const std::optional<NodeIndex> held = heldExit(graph, robot, *exit)) {
    exit = held;
    result.held_by_commitment = true;
  } else if (held_let_go_ && grace_left_ > 0 && last_.path.size() >= 2) {
    // Keep on along the last plan's path: a switch must win grace_plans plans in a row.
    --grace_left_;
    result.status = PlanStatus::kApproximateSolution;
    result.node_path = last_.node_path;
    result.path = last_.path;
    result.path.front() = robot;
    result.local_goal = carrotAlongPath(result.path, params_.d_local);
    result.chosen_frontier = last_.chosen_frontier;
    result.chosen = last_.chosen;
    result.cost = last_.cost;
    result.held_by_commitment = true;
    finishEdges(graph, result);
    return result;
  }

  result.cost = dist_[*exit] + exit_cost_[*exit];
  if (exact_exit_[*exit]) {
    result.status = PlanStatus::kExactSolution;
  } else {
    result.status = PlanStatus::kApproximateSolution;
    result.chosen_frontier = graph.node(*exit).id;
    result.chosen = choiceOf(graph, result, *exit);
  }
  commitment_.record(result.chosen_frontier, graph.node(*exit).position);
  finishPath(graph, robot, goal, *exit, result);
  if (lazy_)
    findRunnerUpLazy(graph, *exit, result);
  else
    findRunnerUp(graph, *exit, result);
  finishEdges(graph, result);
  grace_left_ = params_.commitment.grace_plans;
  last_.node_path = result.node_path;
  last_.path = result.path;
  last_.chosen_frontier = result.chosen_frontier;
  last_.chosen = result.chosen;
  last_.cost = result.cost;
  return result;
}

// ---- Lazy exits (params.exhaustive false) ----------------------------------------------
// Algorithm 9 needs d~ only of the frontiers that can still win. d~ of a frontier is at
// least the straight line from its nearest point to the goal, and a grid window of radius
// R round the goal gives every d~ <= R exactly (CoarseGrid::buildWindow). A frontier the
// window does not resolve has d~ > R, so it costs more than z_lb R (unresolved_bound_):
// the search runs with that bound for it, and a frontier outside the window that would
// win on its bound grows the window (doubling the slack beyond |robot - goal|) and
// searches again. The chosen frontier, path and costs are then those of the exhaustive
// plan (test_scored_graph_planner_lazy), while a plan's work is the window's, not the
// graph's: on a long drive the graph left behind lies outside it.

void ScoredGraphPlanner::resetScratch(size_t n) {
  if (scratch_dirty_ || !lazy_) {
    dist_.assign(n, kInf);
    parent_.assign(n, kNoParent);
    settled_.assign(n, 0);
    exit_cost_.assign(n, kInf);
    exact_exit_.assign(n, 0);
    edge_of_.assign(n, -1);
    resolved_.assign(n, 0);
    touched_mark_.assign(n, 0);
    touched_.clear();
    scratch_dirty_ = !lazy_;
  } else {
    for (NodeIndex i : touched_) {
      dist_[i] = kInf;
      parent_[i] = kNoParent;
      settled_[i] = 0;
      exit_cost_[i] = kInf;
      exact_exit_[i] = 0;
      edge_of_[i] = -1;
      resolved_[i] = 0;
      touched_mark_[i] = 0;
    }
    touched_.clear();
    if (dist_.size() < n) {
      dist_.resize(n, kInf);
      parent_.resize(n, kNoParent);
      settled_.resize(n, 0);
      exit_cost_.resize(n, kInf);
      exact_exit_.resize(n, 0);
      edge_of_.resize(n, -1);
      resolved_.resize(n, 0);
      touched_mark_.resize(n, 0);
    }
  }
  edges_.clear();
  edge_nodes_.clear();
}

void ScoredGraphPlanner::addExactExits(const PlanningGraph& graph, const Eigen::Vector2d& goal, GoalMode mode) {
  near_goal_.clear();
  if (mode == GoalMode::kReach) graph.nodesWithin(goal, params_.goal_radius, near_goal_);
  for (NodeIndex i : near_goal_) {
    const PlanningNode& v = graph.node(i);
    const double d = (v.position - goal).norm();
    if (isBlacklisted(v.id) || d > v.explored_radius + params_.goal_join_clearance) continue;
    touch(i);
    exit_cost_[i] = d;
    exact_exit_[i] = 1;
    resolved_[i] = 1;
  }
}

std::optional<NodeIndex> ScoredGraphPlanner::chooseExit(const PlanningGraph& graph, const Eigen::Vector2d& robot,
                                                        const Eigen::Vector2d& goal, GoalMode mode,
                                                        NodeIndex start, PlanResult& result) {
  const auto exhaustive = [&] {
    lazy_ = false;
    resetScratch(graph.numNodes());
    addExitEdges(graph, goal, mode, result);
    min_exit_ = kInf;
    for (double c : exit_cost_) min_exit_ = std::min(min_exit_, c);
    return search(graph, robot, start);
  };
  // The bound needs an exit cost that grows with d~ (w + z - 1 > 0: always so for the
  // shipped and the paper's parameters).
  if (params_.exhaustive || !(params_.distance_weight - 1.0 + z_lb_ > 0.0) || !std::isfinite(z_lb_))
    return exhaustive();
  lazy_ = true;
  resetScratch(graph.numNodes());
  robot_ = robot;
  goal_ = goal;
  resolved_frontiers_ = 0;
  any_finite_ = false;
  addExactExits(graph, goal, mode);
  if (graph.frontierIndices().empty()) {  // no grid, as addExitEdges
    unresolved_bound_ = kInf;
    min_exit_ = kInf;
    for (NodeIndex i : near_goal_) min_exit_ = std::min(min_exit_, exit_cost_[i]);
    return search(graph, robot, start);
  }
  window_slack_ = kInitialSlack;
  openWindow(graph);
  // Whether the visual layer leaves any frontier a way is known once one has a finite d~;
  // when none has on the whole grid, the exhaustive plan falls back to geometry.
  if (grid_.visualCostLayer()) {
    while (!any_finite_ && growWindow(graph)) {
    }
    if (!any_finite_) return exhaustive();
  }
  for (;;) {
    const std::optional<NodeIndex> exit = search(graph, robot, start);
    if (!exit || resolved_[*exit]) return exit;
    // A frontier outside the window won on its bound: its d~ is needed.
    growWindow(graph);  // (a window over the whole grid resolves every frontier)
  }
}

void ScoredGraphPlanner::openWindow(const PlanningGraph& graph) {
  grid_.buildWindow(graph, goal_, (robot_ - goal_).norm() + window_slack_);
  grid_.computeDistances(goal_);
  const double exact = grid_.exactRadius();
  unresolved_bound_ = std::isinf(exact) ? kInf : exitCost(z_lb_, exact);
  window_nodes_.clear();
  if (std::isinf(exact)) {
    window_nodes_ = graph.frontierIndices();
  } else {
    // A frontier with a point within `exact` of the goal has its node this near.
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(exact + graph.maxFrontierReach() + 1.0);
    graph.nodesInBox(goal_ - reach, goal_ + reach, window_nodes_);
  }
  min_exit_ = kInf;
  for (NodeIndex i : near_goal_)
    if (exact_exit_[i]) min_exit_ = std::min(min_exit_, exit_cost_[i]);
  for (NodeIndex i : window_nodes_) {
    if (!graph.node(i).is_frontier) continue;
    if (edge_of_[i] < 0) evaluateFrontier(graph, i, goal_);
    if (resolved_[i]) min_exit_ = std::min(min_exit_, exit_cost_[i]);
  }
  if (resolved_frontiers_ < graph.numFrontierNodes()) min_exit_ = std::min(min_exit_, unresolved_bound_);
}

bool ScoredGraphPlanner::growWindow(const PlanningGraph& graph) {
  if (std::isinf(grid_.exactRadius())) return false;
  window_slack_ *= 2.0;
  openWindow(graph);
  return true;
}

void ScoredGraphPlanner::evaluateFrontier(const PlanningGraph& graph, NodeIndex i, const Eigen::Vector2d& goal) {
  // addExitEdges' loop body, for one frontier.
  const PlanningNode& v = graph.node(i);
  FrontierEdge e;
  e.id = v.id;
  Eigen::Vector2d heading = goal - v.position;
  if (!v.frontier_points.empty()) {
    const CoarseGrid::Way way = grid_.way(v.frontier_points, params_.bin_lookahead);
    if (way.route_point && (*way.route_point - v.position).norm() > 1e-6)
      heading = *way.route_point - v.position;
    e.safe_distance = way.distance;
  } else {
    e.safe_distance = grid_.safeDistance(graph, i);
  }
  if (!(e.safe_distance <= grid_.exactRadius())) return;  // beyond the window: > unresolved_bound_
  e.bin = graph.headingBin(heading);
  e.score = scoreOf(graph, i, e.bin);
  e.z = z(e.score);
  e.blacklisted = isBlacklisted(v.id);
  e.cost = e.blacklisted ? kInf : exitCost(e.z, e.safe_distance);
  touch(i);
  if (!exact_exit_[i]) exit_cost_[i] = e.cost;
  resolved_[i] = 1;
  edge_of_[i] = static_cast<int32_t>(edges_.size());
  edges_.push_back(e);
  edge_nodes_.push_back(i);
  ++resolved_frontiers_;
  any_finite_ = any_finite_ || std::isfinite(e.safe_distance);
}

double ScoredGraphPlanner::exitOf(const PlanningGraph& graph, NodeIndex i) const {
  if (!lazy_ || resolved_[i]) return exit_cost_[i];
  const PlanningNode& v = graph.node(i);
  if (!v.is_frontier || isBlacklisted(v.id)) return kInf;
  if (std::isinf(grid_.exactRadius())) return kInf;  // (never: a whole grid resolves all)
  // Its bin needs d~'s way, but no bin scores more than the node's best: a bound far
  // tighter than z_lb's where scores are low (z = 139 at s = 0).
  double s_max = params_.s_def;
  if (graph.hasScores(i)) {
    s_max = 0.0;
    for (int k = 0; k < params_.n_bins; ++k) s_max = std::max(s_max, scoreOf(graph, i, k));
  }
  return exitCost(std::max(z_lb_, z(s_max)), grid_.exactRadius());
}

void ScoredGraphPlanner::resolveForCommitment(const PlanningGraph& graph, NodeIndex exit) {
  // heldExit reads the exit costs of the held node and of the nodes within the commitment
  // radius of where it was. One the window has not resolved reads +inf there, which is
  // its true cost's verdict when that cost exceeds the keep bound; otherwise grow.
  const std::optional<NodeId> held = commitment_.held();
  if (!lazy_ || !held) return;
  for (;;) {
    if (unresolved_bound_ > commitment_.keepBound(dist_[exit] + exit_cost_[exit])) return;
    nearby_.clear();
    if (commitment_.params().radius > 0.0)
      graph.nodesWithin(commitment_.heldPosition(), commitment_.params().radius, nearby_);
    if (const std::optional<NodeIndex> h = graph.indexOf(*held)) nearby_.push_back(*h);
    bool resolved = true;
    for (NodeIndex c : nearby_) {
      const PlanningNode& v = graph.node(c);
      if (v.is_frontier && !resolved_[c] && !isBlacklisted(v.id)) resolved = false;
    }
    if (resolved || !growWindow(graph)) return;
  }
}

void ScoredGraphPlanner::findRunnerUpLazy(const PlanningGraph& graph, NodeIndex exit, PlanResult& result) {
  // findRunnerUp's answer: the least (cost, node index) of the frontiers, not exact exits,
  // at least runner_up_separation from the chosen one, costing at most twice the plan
  // (every exit cost is >= 0, so each such node lies within the bound and is settled
  // there). The search goes on only while a node left could still cost less.
  const double bound = 2.0 * result.cost;
  const Eigen::Vector2d chosen = graph.node(exit).position;
  const NodeIndex goal_node = static_cast<NodeIndex>(graph.numNodes());
  for (;;) {
    std::optional<NodeIndex> best;
    double best_cost = kInf, pending = kInf;
    const auto consider = [&](NodeIndex i) {
      const PlanningNode& v = graph.node(i);
      if (!v.is_frontier || exact_exit_[i] || (v.position - chosen).norm() < params_.runner_up_separation)
        return;
      if (!resolved_[i]) {  // costs more than this
        pending = std::min(pending, dist_[i] + exitOf(graph, i));
        return;
      }
      const double cost = dist_[i] + exit_cost_[i];
      if (cost <= bound && (cost < best_cost || (cost == best_cost && i < *best))) {
        best = i;
        best_cost = cost;
      }
    };
    const size_t touched = touched_.size();
    for (size_t k = 0; k < touched; ++k)
      if (settled_[touched_[k]]) consider(touched_[k]);
    while (!queue_.empty()) {
      const QueueEntry& front = queue_.front();
      if (front.node == goal_node || settled_[front.node]) {
        pop();
        continue;
      }
      if (front.d + min_exit_ > std::min(best_cost, bound)) break;
      const QueueEntry e = pop();
      settle(graph, e.node, e.d);
      consider(e.node);
    }
    if (!(pending <= std::min(best_cost, bound)) || !growWindow(graph)) {
      if (best) result.runner_up = choiceOf(graph, result, *best);
      return;
    }
  }
}

void ScoredGraphPlanner::reportNear(const PlanningGraph& graph, const Eigen::Vector2d& p,
                                    const Eigen::Vector2d& goal) {
  nearby_.clear();
  graph.nodesWithin(p, params_.report_radius, nearby_);
  for (NodeIndex i : nearby_) {
    const PlanningNode& v = graph.node(i);
    if (!v.is_frontier || edge_of_[i] >= 0) continue;
    // Not resolved by the window: its d~ is more than the window's radius.
    FrontierEdge e;
    e.id = v.id;
    e.bin = graph.headingBin(goal - v.position);
    e.score = scoreOf(graph, i, e.bin);
    e.z = z(e.score);
    e.blacklisted = isBlacklisted(v.id);
    e.safe_distance = kInf;
    e.cost = kInf;
    touch(i);
    edge_of_[i] = static_cast<int32_t>(edges_.size());
    edges_.push_back(e);
    edge_nodes_.push_back(i);
  }
}

void ScoredGraphPlanner::finishEdges(const PlanningGraph& graph, PlanResult& result) {
  if (lazy_) {
    reportNear(graph, robot_, goal_);
    if (result.chosen) reportNear(graph, result.chosen->position, goal_);
  }
  std::vector<size_t> order(edges_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return edge_nodes_[a] < edge_nodes_[b]; });
  result.frontier_edges.clear();
  result.frontier_edges.reserve(order.size());
  for (size_t k : order) result.frontier_edges.push_back(edges_[k]);
}

}  // namespace wildos
