#include "wildos_planner/scored_graph_planner_plugin.h"

#include <pluginlib/class_list_macros.hpp>

namespace wildos_planner {

void ScoredGraphPlannerPlugin::initialize(const std::string&, const ros::NodeHandle& nh) {
  wildos::ScoredGraphPlannerParams p;
  nh.param("alpha", p.alpha, p.alpha);
  nh.param("epsilon", p.epsilon, p.epsilon);
  nh.param("N_bins", p.n_bins, p.n_bins);
  nh.param("s_def", p.s_def, p.s_def);
  nh.param("d_local", p.d_local, p.d_local);
  nh.param("goal_radius", p.goal_radius, p.goal_radius);
  nh.param("goal_join_clearance", p.goal_join_clearance, p.goal_join_clearance);
  nh.param("d_reach", p.d_reach, p.d_reach);
  nh.param("max_start_distance", p.max_start_distance, p.max_start_distance);
  nh.param("start_radius", p.start_radius, p.start_radius);
  nh.param("bin_lookahead", p.bin_lookahead, p.bin_lookahead);
  nh.param("distance_weight", p.distance_weight, p.distance_weight);
  double horizon = 0.0;  // 0: none, z d~ (Algorithm 9)
  if (nh.getParam("score_horizon", horizon) && horizon > 0.0) p.score_horizon = horizon;
  nh.param("coarse_cell_size", p.coarse_grid.cell_size, p.coarse_grid.cell_size);
  nh.param("coarse_margin", p.coarse_grid.margin, p.coarse_grid.margin);
  double z = 0.0;
  if (nh.getParam("constant_z", z) && z > 0.0) p.constant_z = z;
  nh.param("commitment", p.commitment.enabled, p.commitment.enabled);
  nh.param("commitment_cost_ratio", p.commitment.cost_ratio, p.commitment.cost_ratio);
  nh.param("commitment_radius", p.commitment.radius, p.commitment.radius);
  nh.param("commitment_grace_plans", p.commitment.grace_plans, p.commitment.grace_plans);
  // true: d~ of every frontier every plan, as before the lazy exits (same decisions, the
  // cost grows with the graph): for comparing, e.g. in a soak.
  nh.param("exhaustive", p.exhaustive, p.exhaustive);
  configure(p);
}

void ScoredGraphPlannerPlugin::configure(const wildos::ScoredGraphPlannerParams& params) {
  planner_.emplace(params);
}

std::optional<wildos::PlannerTuning> ScoredGraphPlannerPlugin::tuning() const {
  return wildos::plannerTuning(planner_ ? planner_->params() : wildos::ScoredGraphPlannerParams(), 0.0, 0.0);
}

void ScoredGraphPlannerPlugin::clear() {
  if (planner_) planner_->resetCommitment();
}

void ScoredGraphPlannerPlugin::tune(const wildos::PlannerTuning& tuning) {
  // Validated first (throws): a refused change leaves the running planner as it was. The
  // new planner starts without a held frontier: the hold was judged with the old costs.
  configure(wildos::tunedPlannerParams(planner_ ? planner_->params() : wildos::ScoredGraphPlannerParams(), tuning));
}

void ScoredGraphPlannerPlugin::setProblem(const PlanningProblem& problem) { problem_ = problem; }
void ScoredGraphPlannerPlugin::setProblem(PlanningProblem&& problem) { problem_ = std::move(problem); }

PlannerStatus ScoredGraphPlannerPlugin::solve(const TerminationCondition& done) {
  if (!planner_) configure({});
  if (done && done()) return PlannerStatus::kTimeout;
  planner_->setBlacklist(problem_.blacklist);
  planner_->setVisualCostLayer(problem_.visual_layer);
  try {
    result_ = planner_->plan(problem_.graph, problem_.robot, problem_.goal, problem_.goal_mode);
  } catch (const std::exception& e) {  // e.g. a goal so far away the coarse grid would not fit
    ROS_ERROR_THROTTLE(5.0, "ScoredGraphPlanner: cannot plan (%s)", e.what());
    result_ = wildos::PlanResult();
    result_.local_goal = problem_.robot;
    return PlannerStatus::kInvalidProblem;
  }
  switch (result_.status) {
    case wildos::PlanStatus::kExactSolution: return PlannerStatus::kExactSolution;
    case wildos::PlanStatus::kApproximateSolution: return PlannerStatus::kApproximateSolution;
    case wildos::PlanStatus::kGoalReached: return PlannerStatus::kGoalReached;
    case wildos::PlanStatus::kNoSolution: return PlannerStatus::kNoSolution;
    case wildos::PlanStatus::kExhausted: return PlannerStatus::kExhausted;
    case wildos::PlanStatus::kNoStart:
    case wildos::PlanStatus::kInvalidGoal: return PlannerStatus::kInvalidProblem;
  }
  return PlannerStatus::kInvalidProblem;
}

PlannerData ScoredGraphPlannerPlugin::plannerData() const {
  PlannerData data;
  for (const wildos::FrontierEdge& e : result_.frontier_edges) {
    const auto index = problem_.graph.indexOf(e.id);
    if (!index) continue;
    data.goal_edges.push_back({e.id, problem_.graph.node(*index).position, e.cost, e.score,
                               e.safe_distance});
  }
  if (result_.chosen_frontier) {
    data.has_chosen_frontier = true;
    data.chosen_frontier = *result_.chosen_frontier;
    if (const auto index = problem_.graph.indexOf(*result_.chosen_frontier))
      data.chosen_frontier_position = problem_.graph.node(*index).position;
  }
  data.cost = result_.cost;
  data.chosen = result_.chosen;
  data.runner_up = result_.runner_up;
  data.held_by_commitment = result_.held_by_commitment;
  data.visual_layer_ignored = result_.visual_layer_ignored;
  return data;
}

}  // namespace wildos_planner

PLUGINLIB_EXPORT_CLASS(wildos_planner::ScoredGraphPlannerPlugin, wildos_planner::GlobalPlanner)
