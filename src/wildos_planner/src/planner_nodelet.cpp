#include "wildos_planner/planner_nodelet.h"

#include <chrono>
#include <cmath>

#include <boost/make_shared.hpp>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <visualization_msgs/MarkerArray.h>
#include <wildos_msgs/PlannerStatus.h>

namespace wildos_planner {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Throws std::invalid_argument on a malformed graph (duplicate ids, NaN positions).
wildos::PlanningGraph toPlanningGraph(const wildos_msgs::NavGraph& msg, int n_bins) {
  wildos::PlanningGraph graph(n_bins);
  graph.reserve(msg.nodes.size());
  for (const auto& n : msg.nodes) {
    std::vector<Eigen::Vector2f> points;
    points.reserve(n.frontier_points.size());
    for (const auto& p : n.frontier_points) points.emplace_back(p.x, p.y);
    graph.addNode(n.id, {n.position.x, n.position.y}, n.explored_radius, n.is_frontier,
                  std::move(points));
  }
  for (const auto& e : msg.edges)
    if (graph.indexOf(e.source) && graph.indexOf(e.target)) graph.addEdge(e.source, e.target, e.cost);
  return graph;
}

geometry_msgs::Point point(const Eigen::Vector2d& p, double z = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

}  // namespace

PlannerNodelet::PlannerNodelet() : loader_("wildos_planner", "wildos_planner::GlobalPlanner") {}

PlannerNodelet::~PlannerNodelet() { planner_.reset(); }  // before the loader unloads it

void PlannerNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  pnh.param<std::string>("planner_plugin", planner_name_, "wildos_planner/ScoredGraphPlanner");
  pnh.param<std::string>("fixed_frame", fixed_frame_, "map");
  pnh.param("max_planning_time", max_planning_time_, max_planning_time_);
  pnh.param("progress_timeout", progress_timeout_, progress_timeout_);
  pnh.param("progress_distance", progress_distance_, progress_distance_);
  pnh.param("blacklist_radius", blacklist_radius_, blacklist_radius_);
  pnh.param("max_goal_distance", max_goal_distance_, max_goal_distance_);
  pnh.param("prior_goal_search", search_enabled_, search_enabled_);
  wildos::PriorGoalSearchParams search;
  pnh.param("search_radius", search.search_radius, search.search_radius);
  pnh.param("search_spacing", search.spacing, search.spacing);
  pnh.param("search_reach_radius", search.reach_radius, search.reach_radius);
  pnh.param("search_waypoint_timeout", search.waypoint_timeout, search.waypoint_timeout);
  search.progress_distance = progress_distance_;
  try {
    search_.emplace(search);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("%s; searching around g0 is off", e.what());
    search_enabled_ = false;
  }
  try {
    planner_ = loader_.createInstance(planner_name_);
    planner_->initialize(planner_name_, pnh);
  } catch (const pluginlib::PluginlibException& e) {
    // Refuse to plan rather than take the whole manager down.
    NODELET_FATAL("cannot load planner plugin '%s': %s; this nodelet will not plan",
                  planner_name_.c_str(), e.what());
    return;
  }
  NODELET_INFO("planner '%s' in frame '%s'; blacklist after %.0f s without %.1f m of progress",
               planner_name_.c_str(), fixed_frame_.c_str(), progress_timeout_, progress_distance_);

  path_pub_ = nh.advertise<nav_msgs::Path>("global_path", 1, true);
  local_goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("local_goal", 1);
  status_pub_ = nh.advertise<wildos_msgs::PlannerStatus>("planner_status", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("planner_markers", 1, true);
  reset_srv_ = pnh.advertiseService("reset", &PlannerNodelet::onReset, this);
  prior_sub_ = nh.subscribe("prior_goal", 1, &PlannerNodelet::onPriorGoal, this);
  estimate_sub_ = nh.subscribe("goal_estimate", 1, &PlannerNodelet::onGoalEstimate, this);
  // Latched by the triangulation; remapped beside goal_estimate (launch/wildos.launch).
  estimate_source_sub_ = nh.subscribe("goal_estimate/source", 1, &PlannerNodelet::onGoalEstimateSource, this);
  // The scored graph (WildOS) or the bare navigation graph (geometric planners).
  bool scored = false;
  pnh.param("scored_graph", scored, scored);
  if (scored)
    graph_sub_ = nh.subscribe("scored_nav_graph", 1, &PlannerNodelet::onScoredGraph, this);
  else
    graph_sub_ = nh.subscribe("nav_graph", 1, &PlannerNodelet::onGraph, this);
}

void PlannerNodelet::onPriorGoal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  const Eigen::Vector2d g(goal->pose.position.x, goal->pose.position.y);
  if (!finite(g)) {
    NODELET_ERROR_THROTTLE(kThrottle, "prior goal g0 is not finite; ignoring it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  prior_goal_ = g;
  if (search_ && search_->active() && (search_->centre() - g).norm() > progress_distance_) {
    NODELET_INFO("new g0 (%.1f, %.1f): the search around the old one ends", g.x(), g.y());
    search_->stop();
    search_ended_ = false;
  }
}

void PlannerNodelet::onGoalEstimate(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  const Eigen::Vector2d g(goal->pose.position.x, goal->pose.position.y);
  if (!finite(g)) {
    NODELET_ERROR_THROTTLE(kThrottle, "goal estimate is not finite; ignoring it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  goal_estimate_ = g;
}

void PlannerNodelet::onGoalEstimateSource(const std_msgs::String::ConstPtr& source) {
  if (source->data != "none") return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!goal_estimate_) return;
  NODELET_INFO("goal estimate (%.1f, %.1f) withdrawn by the triangulation; planning on %s again",
               goal_estimate_->x(), goal_estimate_->y(), prior_goal_ ? "g0" : "no goal");
  goal_estimate_.reset();
}

bool PlannerNodelet::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  blacklist_.clear();
  blacklisted_regions_.clear();
  progress_time_ = ros::Time();
  if (search_) search_->stop();
  search_ended_ = false;
  NODELET_INFO("planner reset: blacklist cleared, no search around g0");
  return true;
}

void PlannerNodelet::onGraph(const wildos_msgs::NavGraph::ConstPtr& graph) {
  std::lock_guard<std::mutex> lock(mutex_);
  plan(*graph, {}, wildos::PlanningGraph::kDefaultNumBins);
}

void PlannerNodelet::onScoredGraph(const wildos_msgs::ScoredNavGraph::ConstPtr& scored) {
  std::lock_guard<std::mutex> lock(mutex_);
  plan(scored->graph, scored->scores, scored->n_bins > 0 ? static_cast<int>(scored->n_bins)
                                                         : wildos::PlanningGraph::kDefaultNumBins);
}

void PlannerNodelet::plan(const wildos_msgs::NavGraph& graph,
                          const std::vector<wildos_msgs::FrontierNodeScores>& scores, int n_bins) {
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Vector2d robot(graph.robot_position.x, graph.robot_position.y);
  wildos_msgs::PlannerStatus status;
  status.header = graph.header;
  status.planner = planner_name_;

  // The answer is always stamped with the graph's stamp: a lockstep simulator
  // waits for it, and a robot keeps its last goal when told to hold.
  geometry_msgs::PoseStamped local_goal;
  local_goal.header = graph.header;
  local_goal.header.frame_id = fixed_frame_;
  local_goal.pose.orientation.w = 1.0;
  local_goal.pose.position = point(robot);

  if (!goal_estimate_ && !prior_goal_) {
    NODELET_WARN_THROTTLE(kThrottle, "no goal yet (neither a goal estimate nor g0 on prior_goal)");
    status.status = "waiting_for_goal";
    publish(std::move(status), local_goal);
    return;
  }
  PlanningProblem problem;
  problem.goal_is_estimate = goal_estimate_.has_value();
  const double t = graph.header.stamp.toSec();
  problem.goal = goal_estimate_ ? *goal_estimate_ : priorGoalOrWaypoint(robot, t);
  problem.robot = robot;
  try {
    problem.graph = toPlanningGraph(graph, n_bins);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "malformed navigation graph (%s); holding", e.what());
    status.status = "invalid_problem";
    publish(std::move(status), local_goal);
    return;
  }
  size_t bad_scores = 0;
  for (const wildos_msgs::FrontierNodeScores& s : scores) {
    if (!problem.graph.indexOf(s.node_id) || static_cast<int>(s.scores.size()) != n_bins) {
      ++bad_scores;
      continue;
    }
    problem.graph.setScores(s.node_id, s.scores, s.distance);
  }
  if (bad_scores > 0)
    NODELET_WARN_THROTTLE(kThrottle, "%zu frontier scores name no node of the graph or have not %d "
                          "bins; those nodes plan with s_def", bad_scores, n_bins);
  problem.blacklist.assign(blacklist_.begin(), blacklist_.end());
  problem.blacklisted_regions = blacklisted_regions_;
  problem.blacklist_radius = blacklist_radius_;

  PlannerStatus result = PlannerStatus::kInvalidProblem;
  if (!finite(robot)) {
    NODELET_ERROR_THROTTLE(kThrottle, "the graph's robot position is not finite; holding");
  } else if ((problem.goal - robot).norm() > max_goal_distance_) {
    NODELET_ERROR_THROTTLE(kThrottle, "goal (%.0f, %.0f) is %.1f km away, beyond ~max_goal_distance "
                           "(%.1f km): a wrong frame or unit? holding",
                           problem.goal.x(), problem.goal.y(), (problem.goal - robot).norm() / 1e3,
                           max_goal_distance_ / 1e3);
  } else {
    result = solve(problem, max_planning_time_);
    if (!problem.goal_is_estimate) result = searchAroundPriorGoal(problem, result, t);
  }
  status.goal_source = problem.goal_is_estimate                         ? "estimate"
                       : search_ && search_->active() && !search_ended_ ? "g0_search"
                                                                         : "g0";
  status.goal = point(problem.goal);
  const PlannerData data = planner_->plannerData();
  status.status = statusName(result);
  status.cost = data.cost;
  status.has_chosen_frontier = data.has_chosen_frontier;
  status.chosen_frontier = data.chosen_frontier;
  status.frontier_nodes = static_cast<uint32_t>(problem.graph.numFrontierNodes());

  nav_msgs::Path path;
  path.header = local_goal.header;
  const bool moving =
      result == PlannerStatus::kExactSolution || result == PlannerStatus::kApproximateSolution;
  if (moving) {
    for (const Eigen::Vector2d& p : planner_->solutionPath()) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose.position = point(p);
      ps.pose.orientation.w = 1.0;
      path.poses.push_back(ps);
    }
    local_goal.pose.position = point(planner_->localGoal());
    updateBlacklist(data, robot, graph.header.stamp);
  } else if (result == PlannerStatus::kGoalReached) {
    local_goal.pose.position = point(problem.goal);
  } else {
    NODELET_WARN_THROTTLE(kThrottle, "planner '%s': %s (%u frontier nodes, %zu blacklisted); holding",
                          planner_name_.c_str(), status.status.c_str(), status.frontier_nodes,
                          blacklist_.size());
  }
  status.blacklisted.assign(blacklist_.begin(), blacklist_.end());
  status.planning_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (marker_pub_.getNumSubscribers() > 0) publishMarkers(path.header, data, problem.goal);
  path_pub_.publish(boost::make_shared<nav_msgs::Path>(std::move(path)));
  publish(std::move(status), local_goal);
}

PlannerStatus PlannerNodelet::solve(const PlanningProblem& problem, double max_time) {
  planner_->setProblem(problem);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_time);
  return planner_->solve([deadline] { return std::chrono::steady_clock::now() > deadline; });
}

Eigen::Vector2d PlannerNodelet::priorGoalOrWaypoint(const Eigen::Vector2d& robot, double t) {
  if (!search_ || !search_->active()) return *prior_goal_;
  if (const auto waypoint = search_->update(robot, t)) return *waypoint;
  if (!search_ended_)
    NODELET_INFO("search around g0 ended (%zu waypoints visited, %zu out of reach) without the "
                 "object; back to g0", search_->visited(), search_->givenUp());
  search_ended_ = true;
  return *prior_goal_;
}

PlannerStatus PlannerNodelet::searchAroundPriorGoal(PlanningProblem& problem, PlannerStatus result, double t) {
  if (!search_enabled_ || search_ended_) return result;
  const bool out_of_reach = result == PlannerStatus::kExhausted || result == PlannerStatus::kNoSolution;
  if (result != PlannerStatus::kGoalReached && !out_of_reach) return result;
  if (!search_->active()) {
    // Far from g0, no frontier may be a passing state of the graph: only near it is g0 out of reach.
    if (out_of_reach && (problem.robot - *prior_goal_).norm() > search_->params().search_radius)
      return result;
    search_ended_ = false;
    search_->start(*prior_goal_);
    NODELET_INFO("g0 (%.1f, %.1f) %s without a goal estimate: searching %zu waypoints within %.0f m "
                 "of it", prior_goal_->x(), prior_goal_->y(),
                 result == PlannerStatus::kGoalReached ? "reached" : "out of reach",
                 search_->pending().size(), search_->params().search_radius);
  } else if (result != PlannerStatus::kGoalReached) {
    search_->giveUpCurrent();  // nothing leads there
  }
  problem.goal = priorGoalOrWaypoint(problem.robot, t);
  return solve(problem, max_planning_time_);
}

// When the robot has not moved progress_distance within progress_timeout, the
// frontier it is heading for is blacklisted with the frontier nodes around it:
// the local planner could not reach it. Measured on the robot, not per frontier,
// so that a planner switching between two unreachable frontiers is caught too.
// As shared pointers, never touched again: subscribers in the manager get these very
// objects (a message published by value is serialised even within the process).
void PlannerNodelet::publish(wildos_msgs::PlannerStatus status, const geometry_msgs::PoseStamped& local_goal) {
  status_pub_.publish(boost::make_shared<wildos_msgs::PlannerStatus>(std::move(status)));
  local_goal_pub_.publish(boost::make_shared<geometry_msgs::PoseStamped>(local_goal));
}

void PlannerNodelet::updateBlacklist(const PlannerData& data, const Eigen::Vector2d& robot,
                                     const ros::Time& now) {
  if (progress_time_.isZero() || (robot - progress_position_).norm() >= progress_distance_ ||
      now < progress_time_) {
    progress_position_ = robot;
    progress_time_ = now;
    return;
  }
  if ((now - progress_time_).toSec() < progress_timeout_ || !data.has_chosen_frontier) return;
  blacklisted_regions_.push_back(data.chosen_frontier_position);
  size_t added = blacklist_.insert(data.chosen_frontier).second;
  for (const PlannerData::GoalEdge& e : data.goal_edges) {
    if ((e.position - data.chosen_frontier_position).norm() <= blacklist_radius_)
      added += blacklist_.insert(e.node).second;
  }
  NODELET_WARN("no progress for %.0f s toward frontier node %u: blacklisted %zu frontier nodes "
               "(%zu in all)", progress_timeout_, data.chosen_frontier, added, blacklist_.size());
  progress_time_ = now;
}

void PlannerNodelet::publishMarkers(const std_msgs::Header& header, const PlannerData& data,
                                   const Eigen::Vector2d& goal) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  auto make = [&](const std::string& ns, int type, double scale, float r, float g, float b) {
    Marker m;
    m.header = header;
    m.header.frame_id = fixed_frame_;
    m.ns = ns;
    m.type = type;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = scale;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0f;
    return m;
  };
  Marker path = make("global_path", Marker::LINE_STRIP, 0.25, 0.1f, 0.9f, 0.2f);
  for (const Eigen::Vector2d& p : planner_->solutionPath()) path.points.push_back(point(p, 0.3));
  Marker edges = make("goal_edges", Marker::LINE_LIST, 0.03, 0.8f, 0.5f, 0.9f);
  for (const auto& e : data.goal_edges) {
    if (!std::isfinite(e.cost)) continue;
    edges.points.push_back(point(e.position, 0.2));
    edges.points.push_back(point(goal, 0.2));
  }
  Marker search = make("g0_search", Marker::POINTS, 0.6, 1.0f, 0.2f, 0.8f);
  if (search_ && search_->active())
    for (const Eigen::Vector2d& w : search_->pending()) search.points.push_back(point(w, 0.3));
  Marker chosen = make("chosen_frontier", Marker::SPHERE, 1.0, 1.0f, 0.8f, 0.0f);
  chosen.pose.position = point(data.chosen_frontier_position, 0.5);
  for (Marker* m : {&path, &edges, &search}) {
    if (m->points.empty()) m->action = Marker::DELETE;
    out.markers.push_back(*m);
  }
  if (!data.has_chosen_frontier) chosen.action = Marker::DELETE;
  out.markers.push_back(chosen);
  marker_pub_.publish(out);
}

}  // namespace wildos_planner

PLUGINLIB_EXPORT_CLASS(wildos_planner::PlannerNodelet, nodelet::Nodelet)
