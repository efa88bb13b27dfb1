#include "wildos_planner/planner_nodelet.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <boost/make_shared.hpp>
#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <visualization_msgs/MarkerArray.h>
#include <wildos_msgs/ComputeTime.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/PlanningDecision.h>

#include "wildos_core/util/compute_timer.h"
#include "wildos_core/util/refused_cameras.h"
#include "wildos_core/util/stamp_range.h"
#include "wildos_navgraph/conversions.h"
#include "wildos_scoring/vision_maps_conversion.h"

namespace wildos_planner {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period
constexpr double kNearbyExitRadius = 15.0;  // [m] exits this near the robot go into its decision record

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
  std::vector<wildos::PlanningGraph::IdEdge> edges;
  edges.reserve(msg.edges.size());
  for (const auto& e : msg.edges) edges.push_back({e.source, e.target, e.cost});
  graph.addEdges(edges);  // edges naming an unknown node are skipped, as before
  return graph;
}

geometry_msgs::Point point(const Eigen::Vector2d& p, double z = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

// The plugin interface's status as the core's, for the goal supervisor.
wildos::PlanStatus corePlanStatus(PlannerStatus s) {
  switch (s) {
    case PlannerStatus::kExactSolution: return wildos::PlanStatus::kExactSolution;
    case PlannerStatus::kApproximateSolution: return wildos::PlanStatus::kApproximateSolution;
    case PlannerStatus::kGoalReached: return wildos::PlanStatus::kGoalReached;
    case PlannerStatus::kNoSolution: return wildos::PlanStatus::kNoSolution;
    case PlannerStatus::kExhausted: return wildos::PlanStatus::kExhausted;
    default: return wildos::PlanStatus::kNoStart;  // nothing to judge the goal by
  }
}

wildos_msgs::FrontierChoice choiceMsg(const wildos::FrontierChoice& c) {
  wildos_msgs::FrontierChoice m;
  m.id = c.id;
  m.position = point(c.position);
  m.bin = c.bin;
  m.score = c.score;
  m.z = c.z;
  m.safe_distance = c.safe_distance;
  m.path_cost = c.path_cost;
  m.cost = c.cost;
  return m;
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
  wildos::GoalSupervisorParams goals;
  pnh.param("goal_progress_timeout", goals.progress_timeout, goals.progress_timeout);
  pnh.param("goal_reach_radius", goals.reach_radius, goals.reach_radius);
  pnh.param("goal_dwell_timeout", goals.dwell_timeout, goals.dwell_timeout);
  pnh.param("goal_reject_radius", goals.reject_radius, goals.reject_radius);
  pnh.param("search_around_g0", goals.search_around_prior, goals.search_around_prior);
  pnh.param("search_start_radius", goals.search_start_radius, goals.search_start_radius);
  goals.progress_distance = progress_distance_;
  try {
    goals_.emplace(goals);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("%s; goal supervision with its defaults", e.what());
    goals_.emplace();
  }
  bool visual_layer = false, visual_cameras = true, visual_lidar = true;
  pnh.param("visual_layer", visual_layer, visual_layer);
  if (visual_layer) {
    wildos::VisualCostLayerParams v;
    pnh.param("visual_r_min", v.r_min, v.r_min);
    pnh.param("visual_r_max", v.r_max, v.r_max);
    pnh.param("visual_stride", v.stride, v.stride);
    pnh.param("visual_tau_block", v.tau_block, v.tau_block);
    pnh.param("visual_occlusion", v.occlusion, true);
    pnh.param("visual_window", v.window_size, v.window_size);
    pnh.param("coarse_cell_size", v.cell_size, v.cell_size);
    pnh.param<std::string>("visual_snapshot", visual_snapshot_, "");
    pnh.param("visual_cameras", visual_cameras, visual_cameras);
    pnh.param("visual_lidar", visual_lidar, visual_lidar);
    double threshold = obstacle_threshold_;
    pnh.param("obstacle_threshold", threshold, threshold);
    obstacle_threshold_ = static_cast<float>(threshold);
    pnh.param("tf_timeout", tf_timeout_, tf_timeout_);
    try {
      visual_layer_.emplace(v);
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR("%s; planning without the visual layer", e.what());
    }
  }
  std::string decision_log;
  pnh.param<std::string>("decision_log", decision_log, "");
  if (!decision_log.empty()) {
    decision_log_.open(decision_log, std::ios::app);
    if (!decision_log_)
      NODELET_ERROR("cannot open the decision log '%s'; decisions are only published", decision_log.c_str());
  }
  try {
    planner_ = loader_.createInstance(planner_name_);
    planner_->initialize(planner_name_, pnh);
  } catch (const std::exception& e) {  // pluginlib's, or parameters the planner refused
    // Refuse to plan rather than take the whole manager down.
    NODELET_FATAL("cannot load planner plugin '%s': %s; this nodelet will not plan",
                  planner_name_.c_str(), e.what());
    return;
  }
  NODELET_INFO("planner '%s' in frame '%s'; blacklist after %.0f s without %.1f m of progress",
               planner_name_.c_str(), fixed_frame_.c_str(), progress_timeout_, progress_distance_);
  startReconfigure(pnh);

  path_pub_ = nh.advertise<nav_msgs::Path>("global_path", 1, true);
  local_goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("local_goal", 1);
  status_pub_ = nh.advertise<wildos_msgs::PlannerStatus>("planner_status", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("planner_markers", 1, true);
  decision_pub_ = nh.advertise<wildos_msgs::PlanningDecision>("planning_decision", 10);
  given_up_pub_ = nh.advertise<geometry_msgs::PointStamped>("goal_given_up", 10);
  compute_time_pub_ = pnh.advertise<wildos_msgs::ComputeTime>("compute_time", 10);  // per message, every stage
  if (visual_layer_) {
    visual_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("visual_cost", 1, true);
    if (visual_cameras) vision_sub_ = nh.subscribe("vision_maps", 1, &PlannerNodelet::onVisionMaps, this);
    if (visual_lidar) {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
      local_map_sub_ = nh.subscribe("local_map", 1, &PlannerNodelet::onLocalMap, this);
    }
    NODELET_INFO("visual layer on %.0f m cells blocks d~: %s%s%s", visual_layer_->cellSize(),
                 visual_cameras ? "T_vis of the cameras beyond the local map" : "",
                 visual_cameras && visual_lidar ? ", " : "",
                 visual_lidar ? "obstacles of the local map" : "");
  }
  reset_srv_ = pnh.advertiseService("reset", &PlannerNodelet::onReset, this);
  hold_sub_ = pnh.subscribe("hold", 1, &PlannerNodelet::onHold, this);
  prior_sub_ = nh.subscribe("prior_goal", 1, &PlannerNodelet::onPriorGoal, this);
  estimate_sub_ = nh.subscribe("goal_estimate", 1, &PlannerNodelet::onGoalEstimate, this);
  // Latched by the triangulation; remapped beside goal_estimate (launch/wildos.launch).
  estimate_source_sub_ = nh.subscribe("goal_estimate/source", 1, &PlannerNodelet::onGoalEstimateSource, this);
  estimate_evidence_sub_ =
      nh.subscribe("goal_estimate/evidence", 1, &PlannerNodelet::onGoalEstimateEvidence, this);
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
  goals_->setPrior(g);
}

void PlannerNodelet::onGoalEstimate(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  const Eigen::Vector2d g(goal->pose.position.x, goal->pose.position.y);
  if (!finite(g)) {
    NODELET_ERROR_THROTTLE(kThrottle, "goal estimate is not finite; ignoring it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const wildos::SupervisedGoal before = goals_->goal();
  if (!goals_->setEstimate(g, estimate_source_)) {
    NODELET_INFO_THROTTLE(kThrottle, "goal estimate (%.1f, %.1f) lies within %.1f m of one given up; "
                          "ignoring it", g.x(), g.y(), goals_->params().reject_radius);
    return;
  }
  if (before.kind != wildos::GoalKind::kEstimate ||
      (before.position - g).norm() > goals_->params().reject_radius)
    goal_event_ = estimate_evidence_.empty() ? "goal estimate from " + estimate_source_ : estimate_evidence_;
}

void PlannerNodelet::onGoalEstimateSource(const std_msgs::String::ConstPtr& source) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (source->data != "none") {
    estimate_source_ = source->data;
    return;
  }
  if (goals_->goal().kind != wildos::GoalKind::kEstimate) return;
  const Eigen::Vector2d g = goals_->goal().position;
  goals_->withdrawEstimate();
  goal_event_ = "goal estimate withdrawn by the triangulation";
  NODELET_INFO("goal estimate (%.1f, %.1f) withdrawn by the triangulation; planning on %s again",
               g.x(), g.y(), goals_->goal().source.c_str());
}

void PlannerNodelet::onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_ground_) return;  // the robot's ground height comes with the first graph
  if (msg->header.frame_id != fixed_frame_) {
    NODELET_ERROR_THROTTLE(kThrottle, "vision maps in frame '%s', not '%s'; not in the visual layer",
                           msg->header.frame_id.c_str(), fixed_frame_.c_str());
    return;
  }
  std::vector<std::string> errors;
  const std::vector<wildos_scoring::CameraMaps> maps = wildos_scoring::toCameraMaps(*msg, errors);
  if (!errors.empty())  // one line naming every camera refused (the throttle is per call site)
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer: vision maps: %s; skipping those cameras",
                           wildos::refusedCameras(errors, msg->cameras.size()).c_str());
  if (maps.empty()) return;
  std::vector<wildos::TraversabilityView> views;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const wildos_scoring::CameraMaps& m : maps) {
    views.push_back({m.camera, &m.traversability});
    centre += m.camera.position().head<2>();
  }
  try {
    visual_layer_->integrate(views, centre / static_cast<double>(maps.size()), ground_height_);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer refused these vision maps (%s); skipping them", e.what());
  }
}

void PlannerNodelet::onLocalMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  // roscpp throws from inside tf2 on a stamp past 2038 (wildos_core/util/stamp_range.h).
  if (!wildos::stampUsable(msg->header.stamp.sec)) {
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer: local map stamped %u s, beyond what ROS durations "
                           "hold; skipping it", msg->header.stamp.sec);
    return;
  }
  wildos::LocalMap map;
  try {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(tf_timeout_);
    while (!tf_buffer_->canTransform(fixed_frame_, msg->header.frame_id, msg->header.stamp) &&
           ros::WallTime::now() < deadline)
      ros::WallDuration(0.002).sleep();
    const geometry_msgs::TransformStamped fixed_from_grid =
        tf_buffer_->lookupTransform(fixed_frame_, msg->header.frame_id, msg->header.stamp);
    map = wildos_navgraph::toLocalMap(
        *msg, wildos_navgraph::gridOriginInFixedFrame(fixed_from_grid.transform, msg->info.origin),
        obstacle_threshold_);
  } catch (const tf2::TransformException& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer: no transform from '%s' to '%s' at t = %.3f (%s); "
                           "skipping this local map", msg->header.frame_id.c_str(), fixed_frame_.c_str(),
                           msg->header.stamp.toSec(), e.what());
    return;
  } catch (const std::invalid_argument& e) {  // sizes, values or origin
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer: bad local map (%s); skipping it", e.what());
    return;
  }
  if (map.width() == 0 || map.height() == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    visual_layer_->integrate(map);
  } catch (const std::invalid_argument& e) {  // a map far outside what the window can centre on
    NODELET_ERROR_THROTTLE(kThrottle, "visual layer refused this local map (%s); skipping it", e.what());
  }
}

void PlannerNodelet::publishVisualLayer(const std_msgs::Header& header) {
  // At most once a second: the grid is 400 x 400 cells.
  // In seconds, not ros::Duration, which throws when the stamps are ~68 years apart.
  if (!visual_published_.isZero() && header.stamp >= visual_published_ &&
      header.stamp.toSec() - visual_published_.toSec() < 1.0)
    return;
  visual_published_ = header.stamp;
  auto grid = boost::make_shared<nav_msgs::OccupancyGrid>();
  grid->header = header;
  grid->header.frame_id = fixed_frame_;
  const wildos::VisualCostLayer& layer = *visual_layer_;
  const int n = layer.windowCells();
  grid->info.resolution = static_cast<float>(layer.cellSize());
  grid->info.width = grid->info.height = static_cast<uint32_t>(n);
  grid->info.origin.position = point(layer.windowOrigin());
  grid->info.origin.orientation.w = 1.0;
  grid->data.resize(size_t(n) * size_t(n), -1);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      if (layer.observationsAt(ix, iy) == 0) continue;  // unknown
      const double p = 1.0 / (1.0 + std::exp(-layer.logOddsAt(ix, iy)));
      grid->data[size_t(iy) * n + ix] = layer.blockedAt(ix, iy) ? 100 : static_cast<int8_t>(std::lround(90.0 * p));
    }
  visual_pub_.publish(grid);
}

void PlannerNodelet::writeVisualSnapshot(const ros::Time& stamp) {
  if (!visual_written_.isZero() && stamp >= visual_written_ && stamp.toSec() - visual_written_.toSec() < 5.0) return;
  visual_written_ = stamp;
  const wildos::VisualCostLayer& layer = *visual_layer_;
  const int n = layer.windowCells();
  std::ofstream out(visual_snapshot_ + ".tmp", std::ios::binary);
  out << "P5\n# origin " << layer.windowOrigin().x() << " " << layer.windowOrigin().y() << " cell "
      << layer.cellSize() << "\n" << n << " " << n << "\n255\n";
  std::vector<unsigned char> row(static_cast<size_t>(n));
  for (int iy = n - 1; iy >= 0; --iy) {  // the image's top row is the window's north edge
    for (int ix = 0; ix < n; ++ix) {
      const double p = 1.0 / (1.0 + std::exp(-layer.logOddsAt(ix, iy)));
      row[size_t(ix)] = layer.blockedAt(ix, iy) ? 255 : layer.observationsAt(ix, iy) == 0
                                                      ? 128
                                                      : static_cast<unsigned char>(std::lround(200.0 * p));
    }
    out.write(reinterpret_cast<const char*>(row.data()), n);
  }
  out.close();
  if (out) std::rename((visual_snapshot_ + ".tmp").c_str(), visual_snapshot_.c_str());
}

void PlannerNodelet::onGoalEstimateEvidence(const std_msgs::String::ConstPtr& evidence) {
  std::lock_guard<std::mutex> lock(mutex_);
  estimate_evidence_ = evidence->data;
}

bool PlannerNodelet::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  blacklist_.clear();
  blacklisted_regions_.clear();
  progress_time_ = ros::Time();
  goals_->reset();
  trace_.reset();
  if (planner_) planner_->clear();
  NODELET_INFO("planner reset: blacklist, given-up goals and commitment cleared, no search around g0");
  return true;
}

namespace {

void toConfig(const wildos::PlannerTuning& t, PlannerConfig& c) {
  c.alpha = t.alpha;
  c.epsilon = t.epsilon;
  c.commitment = t.commitment;
  c.commitment_cost_ratio = t.commitment_cost_ratio;
  c.d_local = t.d_local;
  c.progress_timeout = t.progress_timeout;
  c.blacklist_radius = t.blacklist_radius;
}

wildos::PlannerTuning fromConfig(const PlannerConfig& c) {
  wildos::PlannerTuning t;
  t.alpha = c.alpha;
  t.epsilon = c.epsilon;
  t.commitment = c.commitment;
  t.commitment_cost_ratio = c.commitment_cost_ratio;
  t.d_local = c.d_local;
  t.progress_timeout = c.progress_timeout;
  t.blacklist_radius = c.blacklist_radius;
  return t;
}

}  // namespace

void PlannerNodelet::startReconfigure(ros::NodeHandle& pnh) {
  // The values in force: the plugin's (the launch's rosparams), else the rosparams as given.
  if (const std::optional<wildos::PlannerTuning> t = planner_->tuning()) {
    tuning_ = *t;
  } else {
    pnh.param("alpha", tuning_.alpha, tuning_.alpha);
    pnh.param("epsilon", tuning_.epsilon, tuning_.epsilon);
    pnh.param("commitment", tuning_.commitment, tuning_.commitment);
    pnh.param("commitment_cost_ratio", tuning_.commitment_cost_ratio, tuning_.commitment_cost_ratio);
    pnh.param("d_local", tuning_.d_local, tuning_.d_local);
  }
  tuning_.progress_timeout = progress_timeout_;
  tuning_.blacklist_radius = blacklist_radius_;
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<PlannerConfig>>(reconfigure_mutex_, pnh);
  // The server starts from the rosparams and Planner.cfg's defaults for any missing: tell it
  // the values in force first, so that its first callback changes nothing.
  PlannerConfig config = PlannerConfig::__getDefault__();
  toConfig(tuning_, config);
  reconfigure_->updateConfig(config);
  reconfigure_->setCallback([this](auto& config, uint32_t level) { onReconfigure(config, level); });
}

void PlannerNodelet::onReconfigure(PlannerConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  const wildos::PlannerTuning wanted = fromConfig(config);
  const wildos::ReconfigureChanges changed = wildos::changes(tuning_, wanted);
  if (changed.empty()) return;
  try {
    wildos::validateBlacklistTuning(wanted);
    if (wildos::plannerFieldsDiffer(tuning_, wanted)) planner_->tune(wanted);  // validates, then applies
  } catch (const std::exception& e) {
    NODELET_ERROR("reconfigure refused (%s): %s; keeping the values in force", changed.str().c_str(), e.what());
    // The server publishes (and rqt shows) what this callback leaves in config.
    toConfig(tuning_, config);
    return;
  }
  tuning_ = wanted;
  progress_timeout_ = wanted.progress_timeout;
  blacklist_radius_ = wanted.blacklist_radius;
  NODELET_INFO("reconfigured: %s (from the next plan)", changed.str().c_str());
}

void PlannerNodelet::onHold(const std_msgs::Bool::ConstPtr& hold) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (hold->data != hold_) NODELET_INFO("%s", hold->data ? "holding: the robot's pose is the local goal" : "planning again");
  hold_ = hold->data;
}

void PlannerNodelet::onGraph(const wildos_msgs::NavGraph::ConstPtr& graph) {
  const wildos::ComputeTimer timer;
  std::lock_guard<std::mutex> lock(mutex_);
  plan(*graph, {}, wildos::PlanningGraph::kDefaultNumBins);
  compute_time_pub_.publish(
      wildos::computeTimeMsg<wildos_msgs::ComputeTime>("planner", graph->header.stamp, timer.elapsed()));
}

void PlannerNodelet::onScoredGraph(const wildos_msgs::ScoredNavGraph::ConstPtr& scored) {
  const wildos::ComputeTimer timer;
  std::lock_guard<std::mutex> lock(mutex_);
  plan(scored->graph, scored->scores, scored->n_bins > 0 ? static_cast<int>(scored->n_bins)
                                                         : wildos::PlanningGraph::kDefaultNumBins);
  compute_time_pub_.publish(wildos::computeTimeMsg<wildos_msgs::ComputeTime>(
      "planner", scored->graph.header.stamp, timer.elapsed()));
}

void PlannerNodelet::plan(const wildos_msgs::NavGraph& graph,
                          const std::vector<wildos_msgs::FrontierNodeScores>& scores, int n_bins) {
  // Its stamp goes into every answer and into the blacklist's clock: past 2038 ROS
  // durations overflow (and throw) in whatever subtracts it.
  if (!wildos::stampUsable(graph.header.stamp.sec)) {
    NODELET_ERROR_THROTTLE(kThrottle, "graph stamped %u s, past 2038 (ROS durations overflow); "
                           "skipping it", graph.header.stamp.sec);
    return;
  }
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

  if (hold_) {  // the stack owns no cmd_vel: any local planner holds on its own pose
    status.status = "holding";
    auto empty = boost::make_shared<nav_msgs::Path>();
    empty->header = local_goal.header;
    path_pub_.publish(empty);
    publish(std::move(status), local_goal);
    return;
  }
  const wildos::SupervisedGoal goal = goals_->goal();
  if (goal.kind == wildos::GoalKind::kNone) {
    NODELET_WARN_THROTTLE(kThrottle, "no goal yet (neither a goal estimate nor g0 on prior_goal)");
    status.status = "waiting_for_goal";
    publish(std::move(status), local_goal);
    return;
  }
  PlanningProblem problem;
  problem.goal_is_estimate = goal.kind == wildos::GoalKind::kEstimate;
  problem.goal = goal.position;
  problem.goal_mode = goal.mode;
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
    try {
      problem.graph.setScores(s.node_id, s.scores, s.distance);
    } catch (const std::invalid_argument&) {  // unknown node, wrong bin count, NaN or inf
      ++bad_scores;
    }
  }
  if (bad_scores > 0)
    NODELET_WARN_THROTTLE(kThrottle, "%zu frontier scores name no node of the graph, have not %d "
                          "bins or are not finite; those nodes plan with s_def", bad_scores, n_bins);
  problem.blacklist.assign(blacklist_.begin(), blacklist_.end());
  problem.blacklisted_regions = blacklisted_regions_;
  if (std::isfinite(graph.robot_position.z)) {
    ground_height_ = graph.robot_position.z;
    have_ground_ = true;
  }
  if (visual_layer_) {
    visual_layer_->contradict(problem.graph);  // geometry wins where the graph has been
    problem.visual_layer = &*visual_layer_;
    if (visual_pub_.getNumSubscribers() > 0) publishVisualLayer(graph.header);
    if (!visual_snapshot_.empty()) writeVisualSnapshot(graph.header.stamp);
  }
  problem.blacklist_radius = blacklist_radius_;

  // What the status needs of the problem after solve() has taken its graph over.
  const Eigen::Vector2d problem_goal = problem.goal;
  const size_t frontier_nodes = problem.graph.numFrontierNodes();
  PlannerStatus result = PlannerStatus::kInvalidProblem;
  if (!finite(robot)) {
    NODELET_ERROR_THROTTLE(kThrottle, "the graph's robot position is not finite; holding");
  } else if ((problem.goal - robot).norm() > max_goal_distance_) {
    NODELET_ERROR_THROTTLE(kThrottle, "goal (%.0f, %.0f) is %.1f km away, beyond ~max_goal_distance "
                           "(%.1f km): a wrong frame or unit? holding",
                           problem.goal.x(), problem.goal.y(), (problem.goal - robot).norm() / 1e3,
                           max_goal_distance_ / 1e3);
  } else {
    result = solve(std::move(problem), max_planning_time_);
  }
  status.goal_source = wildos::toString(goal.kind);  // the estimate's own source is in the decision
  status.goal = point(problem_goal);
  const PlannerData data = planner_->plannerData();
  status.status = statusName(result);
  status.cost = data.cost;
  status.has_chosen_frontier = data.has_chosen_frontier;
  status.chosen_frontier = data.chosen_frontier;
  status.frontier_nodes = static_cast<uint32_t>(frontier_nodes);

  wildos::DecisionRecord decision;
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
    decision.blacklisted = updateBlacklist(data, robot, graph.header.stamp);
  } else if (result == PlannerStatus::kGoalReached) {
    local_goal.pose.position = point(problem_goal);
  } else {
    NODELET_WARN_THROTTLE(kThrottle, "planner '%s': %s (%u frontier nodes, %zu blacklisted); holding",
                          planner_name_.c_str(), status.status.c_str(), status.frontier_nodes,
                          blacklist_.size());
  }
  // The supervisor's verdict on this goal applies from the next cycle on.
  const size_t rejected_before = goals_->rejected().size();
  const std::string verdict = goals_->update(robot, graph.header.stamp.toSec(), corePlanStatus(result),
                                             moving ? data.cost : std::numeric_limits<double>::infinity());
  if (!verdict.empty()) {
    NODELET_WARN("%s", verdict.c_str());
    goal_event_ = goal_event_.empty() ? verdict : goal_event_ + "; " + verdict;
  }
  for (size_t k = rejected_before; k < goals_->rejected().size(); ++k) {
    decision.rejected_goals.push_back(goals_->rejected()[k]);
    auto place = boost::make_shared<geometry_msgs::PointStamped>();  // the triangulation forgets it too
    place->header = local_goal.header;
    place->point = point(goals_->rejected()[k]);
    given_up_pub_.publish(place);
  }
  status.blacklisted.assign(blacklist_.begin(), blacklist_.end());
  status.planning_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  decision.robot = robot;
  decision.goal = problem_goal;
  decision.local_goal = Eigen::Vector2d(local_goal.pose.position.x, local_goal.pose.position.y);
  decision.goal_source = goal.source;
  decision.status = status.status;
  decision.planning_time_ms = status.planning_time_ms;
  recordDecision(decision, data, graph.header);
  if (marker_pub_.getNumSubscribers() > 0) publishMarkers(path.header, data, problem_goal, decision);
  path_pub_.publish(boost::make_shared<nav_msgs::Path>(std::move(path)));
  publish(std::move(status), local_goal);
}

void PlannerNodelet::recordDecision(wildos::DecisionRecord& d, const PlannerData& data,
                                    const std_msgs::Header& header) {
  d.stamp = header.stamp.toSec();
  d.chosen = data.chosen;
  d.runner_up = data.runner_up;
  for (const PlannerData::GoalEdge& e : data.goal_edges)
    if ((e.position - d.robot).norm() <= kNearbyExitRadius)
      d.nearby.push_back({e.node, e.position, e.score, e.safe_distance, e.cost});
  d.held_by_commitment = data.held_by_commitment;
  d.visual_layer_ignored = data.visual_layer_ignored;
  if (d.visual_layer_ignored)
    NODELET_WARN_THROTTLE(30.0, "the visual layer leaves no frontier a way to the goal; planning on "
                          "geometry alone while it does");
  d.goal_event = goal_event_;
  goal_event_.clear();
  trace_.add(d);
  if (decision_log_.is_open()) decision_log_ << wildos::toJsonLine(d) << '\n' << std::flush;
  if (d.turningPoint()) NODELET_INFO("decision: %s", d.why.c_str());
  auto m = boost::make_shared<wildos_msgs::PlanningDecision>();
  m->header = header;
  m->header.frame_id = fixed_frame_;
  m->robot = point(d.robot);
  m->goal = point(d.goal);
  m->local_goal = point(d.local_goal);
  m->goal_source = d.goal_source;
  m->status = d.status;
  m->has_chosen = d.chosen.has_value();
  if (d.chosen) m->chosen = choiceMsg(*d.chosen);
  m->has_runner_up = d.runner_up.has_value();
  if (d.runner_up) m->runner_up = choiceMsg(*d.runner_up);
  m->held_by_commitment = d.held_by_commitment;
  m->blacklisted.assign(d.blacklisted.begin(), d.blacklisted.end());
  for (const Eigen::Vector2d& g : d.rejected_goals) m->rejected_goals.push_back(point(g));
  m->first = d.first;
  m->frontier_switch = d.frontier_switch;
  m->goal_switch = d.goal_switch;
  m->reversal = d.reversal;
  m->why = d.why;
  decision_pub_.publish(m);
}

PlannerStatus PlannerNodelet::solve(PlanningProblem&& problem, double max_time) {
  planner_->setProblem(std::move(problem));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_time);
  return planner_->solve([deadline] { return std::chrono::steady_clock::now() > deadline; });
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

std::vector<wildos::NodeId> PlannerNodelet::updateBlacklist(const PlannerData& data,
                                                            const Eigen::Vector2d& robot,
                                                            const ros::Time& now) {
  std::vector<wildos::NodeId> added;
  if (progress_time_.isZero() || (robot - progress_position_).norm() >= progress_distance_ ||
      now < progress_time_) {
    progress_position_ = robot;
    progress_time_ = now;
    return added;
  }
  if (now.toSec() - progress_time_.toSec() < progress_timeout_ || !data.has_chosen_frontier) return added;
  blacklisted_regions_.push_back(data.chosen_frontier_position);
  if (blacklist_.insert(data.chosen_frontier).second) added.push_back(data.chosen_frontier);
  for (const PlannerData::GoalEdge& e : data.goal_edges) {
    if ((e.position - data.chosen_frontier_position).norm() <= blacklist_radius_ &&
        blacklist_.insert(e.node).second)
      added.push_back(e.node);
  }
  NODELET_WARN("no progress for %.0f s toward frontier node %u: blacklisted %zu frontier nodes "
               "(%zu in all)", progress_timeout_, data.chosen_frontier, added.size(), blacklist_.size());
  progress_time_ = now;
  return added;
}

void PlannerNodelet::publishMarkers(const std_msgs::Header& header, const PlannerData& data,
                                    const Eigen::Vector2d& goal, const wildos::DecisionRecord& decision) {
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
  // The search around g0: the goal it explores around.
  Marker search = make("g0_search", Marker::POINTS, 0.6, 1.0f, 0.2f, 0.8f);
  if (decision.goal_source == "g0_search") search.points.push_back(point(goal, 0.3));
  // The decision at the chosen frontier, as text (s, z, d~, cost; the runner-up).
  Marker text = make("decision", Marker::TEXT_VIEW_FACING, 0.8, 1.0f, 1.0f, 1.0f);
  if (decision.chosen) {
    const wildos::FrontierChoice& c = *decision.chosen;
    char buf[256];
    int n = std::snprintf(buf, sizeof buf, "s %.2f z %.1f d~ %.0f m cost %.0f%s", c.score, c.z,
                          c.safe_distance, c.cost, decision.held_by_commitment ? " (held)" : "");
    if (decision.runner_up && n > 0 && n < static_cast<int>(sizeof buf))
      std::snprintf(buf + n, sizeof buf - n, "\nrunner-up %u: %.0f", decision.runner_up->id,
                    decision.runner_up->cost);
    text.text = buf;
    text.pose.position = point(c.position, 2.0);
  } else {
    text.action = Marker::DELETE;
  }
  Marker chosen = make("chosen_frontier", Marker::SPHERE, 1.0, 1.0f, 0.8f, 0.0f);
  chosen.pose.position = point(data.chosen_frontier_position, 0.5);
  for (Marker* m : {&path, &edges, &search}) {
    if (m->points.empty()) m->action = Marker::DELETE;
    out.markers.push_back(*m);
  }
  if (!data.has_chosen_frontier) chosen.action = Marker::DELETE;
  out.markers.push_back(chosen);
  out.markers.push_back(text);
  marker_pub_.publish(out);
}

}  // namespace wildos_planner

PLUGINLIB_EXPORT_CLASS(wildos_planner::PlannerNodelet, nodelet::Nodelet)
