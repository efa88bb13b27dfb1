#include "wildos_navgraph/navgraph_nodelet.h"

#include <sys/stat.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt64.h>
#include <visualization_msgs/MarkerArray.h>
#include <wildos_msgs/ComputeTime.h>
#include <wildos_msgs/NavGraph.h>

#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/util/atomic_file.h"
#include "wildos_core/util/compute_timer.h"
#include "wildos_core/util/stamp_range.h"
#include "wildos_navgraph/conversions.h"

namespace wildos_navgraph {
namespace {
constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period
}

void NavGraphNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();

  // The paper's symbols (Table "WildOS System Parameters", A).
  pnh.param("r_f_max", params_.r_f_max, params_.r_f_max);
  pnh.param("N_samples", params_.n_samples, params_.n_samples);
  pnh.param("r_trav", params_.r_trav, params_.r_trav);
  pnh.param("r_edge", params_.r_edge, params_.r_edge);
  pnh.param("edge_clearance", params_.edge_clearance, params_.edge_clearance);
  double threshold = params_.obstacle_threshold;
  pnh.param("obstacle_threshold", threshold, threshold);
  params_.obstacle_threshold = static_cast<float>(threshold);
  int seed = static_cast<int>(params_.seed);
  pnh.param("seed", seed, seed);
  params_.seed = static_cast<uint32_t>(seed);
  pnh.param("require_settled_free_radius", params_.require_settled_free_radius,
            params_.require_settled_free_radius);
  pnh.param("drop_frontiers_outside_map", params_.drop_frontiers_outside_map,
            params_.drop_frontiers_outside_map);
  pnh.param("revalidate_edges", params_.revalidate_edges, params_.revalidate_edges);

  pnh.param<std::string>("fixed_frame", fixed_frame_, "map");
  pnh.param<std::string>("robot_frame", robot_frame_, "base_link");
  pnh.param("tf_timeout", tf_timeout_, tf_timeout_);
  pnh.param("max_stamp_ahead", max_stamp_ahead_, max_stamp_ahead_);
  pnh.param("expected_resolution", expected_resolution_, expected_resolution_);
  double clock_jump_tolerance = map_order_.tolerance();
  pnh.param("clock_jump_tolerance", clock_jump_tolerance, clock_jump_tolerance);
  try {
    map_order_ = wildos::StampOrder(clock_jump_tolerance);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("%s; keeping %.1f s", e.what(), map_order_.tolerance());
  }
  double marker_rate = 2.0;
  pnh.param("marker_rate", marker_rate, marker_rate);
  marker_period_ = ros::WallDuration(marker_rate > 0 ? 1.0 / marker_rate : 0.5);
  pnh.param("explored_circle_range", marker_options_.explored_circle_range,
            marker_options_.explored_circle_range);
  pnh.param<std::string>("graph_file", graph_file_, "");
  std::string graph_dir;
  pnh.param<std::string>("graph_dir", graph_dir, "");
  policy_ = std::make_unique<GraphFilePolicy>(graph_file_, graph_dir);
  bool load_graph = false;
  pnh.param("load_graph", load_graph, load_graph);
  double autosave_period = 30.0;
  pnh.param("autosave_period", autosave_period, autosave_period);

  graph_ = std::make_unique<wildos::NavGraph>(params_);
  NODELET_INFO(
      "navigation graph: r_f_max %.2f m, N_samples %d, r_trav %.2f m, r_edge %.2f m, "
      "edge clearance %.2f m, obstacle below traversability %.2f, seed %u, fixed frame '%s'",
      params_.r_f_max, params_.n_samples, params_.r_trav, params_.r_edge, params_.edge_clearance,
      params_.obstacle_threshold, params_.seed, fixed_frame_.c_str());
  loadGraphFile(load_graph);
  createGraphFolder();

  tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  graph_pub_ = nh.advertise<wildos_msgs::NavGraph>("nav_graph", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("nav_graph_markers", 1, true);
  update_time_pub_ = pnh.advertise<std_msgs::Float64>("update_time", 10);
  memory_pub_ = pnh.advertise<std_msgs::UInt64>("memory_bytes", 10);  // NavGraph::memoryBytes()
  working_memory_pub_ = pnh.advertise<std_msgs::UInt64>("working_bytes", 10);  // NavGraph::workingBytes()
  compute_time_pub_ = pnh.advertise<wildos_msgs::ComputeTime>("compute_time", 10);
  save_srv_ = pnh.advertiseService("save_graph", &NavGraphNodelet::onSave, this);
  reset_srv_ = pnh.advertiseService("reset", &NavGraphNodelet::onReset, this);
  // Only the newest map matters: queue of one.
  marker_timer_ = nh.createWallTimer(marker_period_, &NavGraphNodelet::onMarkerTimer, this);
  // Wall time: a simulator's lockstep clock may stand still, a crash does not wait for it.
  if (autosave_period > 0.0 && !graph_file_.empty()) {
    const GraphFilePolicy::Target target = policy_->resolve("");
    if (target.ok) {
      autosave_ = true;
      autosave_timer_ = nh.createWallTimer(ros::WallDuration(autosave_period),
                                           &NavGraphNodelet::onAutosaveTimer, this);
      NODELET_INFO("autosave of the navigation graph to %s every %.1f s and at shutdown",
                   target.path.c_str(), autosave_period);
    } else if (!policy_->kept(graph_file_)) {  // a kept file was explained when loading
      NODELET_ERROR("no autosave of the navigation graph: %s", target.reason.c_str());
    }
  }
  map_sub_ = nh.subscribe("local_map", 1, &NavGraphNodelet::onLocalMap, this);
}

bool NavGraphNodelet::acceptable(const nav_msgs::OccupancyGrid& msg) {
  if (msg.info.width == 0 || msg.info.height == 0) {
    NODELET_ERROR_THROTTLE(kThrottle, "local map has zero size (%u x %u); skipping it",
                           msg.info.width, msg.info.height);
    return false;
  }
  const size_t declared = static_cast<size_t>(msg.info.width) * msg.info.height;
  if (msg.data.size() != declared) {
    NODELET_ERROR_THROTTLE(kThrottle,
                           "local map data has %zu cells but %u x %u = %zu were declared; "
                           "skipping it",
                           msg.data.size(), msg.info.width, msg.info.height, declared);
    return false;
  }
  if (!(msg.info.resolution > 0.0f) || !std::isfinite(msg.info.resolution)) {
    NODELET_ERROR_THROTTLE(kThrottle, "local map resolution %f is not a positive number; "
                           "skipping it", msg.info.resolution);
    return false;
  }
  if (expected_resolution_ <= 0.0) expected_resolution_ = msg.info.resolution;
  if (std::abs(msg.info.resolution - expected_resolution_) > 1e-6) {
    NODELET_ERROR_THROTTLE(kThrottle,
                           "local map resolution changed from %.3f m to %.3f m; skipping it "
                           "(set ~expected_resolution to accept another)",
                           expected_resolution_, msg.info.resolution);
    return false;
  }
  if (!wildos::stampUsable(msg.header.stamp.sec)) {
    NODELET_ERROR_THROTTLE(kThrottle, "local map stamp %u s is past 2038, where ROS durations overflow; "
                           "skipping it", msg.header.stamp.sec);
    return false;
  }
  // One map from the far future would make every later one "older than the last".
  const double now = ros::Time::now().toSec();
  if (wildos::stampFarAhead(msg.header.stamp.toSec(), now, max_stamp_ahead_)) {
    NODELET_ERROR_THROTTLE(kThrottle, "local map stamp %.3f is %.0f s ahead of the clock (%.3f; "
                           "~max_stamp_ahead %.0f s); skipping it", msg.header.stamp.toSec(),
                           msg.header.stamp.toSec() - now, now, max_stamp_ahead_);
    return false;
  }
  const double stamp = msg.header.stamp.toSec(), last = map_order_.last();
  switch (map_order_.check(stamp)) {
    case wildos::StampOrder::Verdict::kNew:
      break;
    case wildos::StampOrder::Verdict::kStale:
      NODELET_ERROR_THROTTLE(kThrottle,
                             "local map stamp %.3f is older than the last one processed (%.3f), by "
                             "less than clock_jump_tolerance (%.1f s): out of order; skipping it",
                             stamp, last, map_order_.tolerance());
      return false;
    case wildos::StampOrder::Verdict::kClockJumped:
      // Skipping these would stop the graph until the clock caught up: for good with a looped bag.
      NODELET_WARN_THROTTLE(kThrottle,
                            "local map stamped %.3f, %.1f s before the last one processed: the clock "
                            "jumped back (a bag loop or a restart); the graph carries on from this map "
                            "(call ~reset to start a new graph)", stamp, last - stamp);
      break;
  }
  return true;
}

void NavGraphNodelet::onLocalMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  const wildos::ComputeTimer timer;
  if (!acceptable(*msg)) return;
  geometry_msgs::TransformStamped fixed_from_grid;
  try {
    waitForTransform(msg->header.frame_id, msg->header.stamp);
    fixed_from_grid = tf_buffer_->lookupTransform(fixed_frame_, msg->header.frame_id,
                                                  msg->header.stamp);
  } catch (const tf2::TransformException& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "no transform from '%s' to '%s' at t = %.3f (%s); "
                           "skipping this local map",
                           msg->header.frame_id.c_str(), fixed_frame_.c_str(),
                           msg->header.stamp.toSec(), e.what());
    return;
  }
  const wildos::Pose2D origin = gridOriginInFixedFrame(fixed_from_grid.transform, msg->info.origin);
  wildos::LocalMap map;
  try {
    map = toLocalMap(*msg, origin, params_.obstacle_threshold);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "bad local map (%s); skipping it", e.what());
    return;
  }
  const Eigen::Vector2d map_centre = map.gridToWorld({0.5 * map.width(), 0.5 * map.height()});
  const Eigen::Vector2d robot = robotPosition(msg->header.stamp, map_centre);

  std::lock_guard<std::mutex> lock(mutex_);
  const wildos::NavGraphUpdateStats stats = graph_->update(map);
  ++changes_;
  map_order_.accept(msg->header.stamp.toSec());
  NODELET_DEBUG("graph update %.2f ms: +%d -%d nodes, %zu nodes, %zu edges", stats.total_ms,
                stats.nodes_added, stats.nodes_removed, graph_->numNodes(), graph_->numEdges());
  std_msgs::Float64 t;
  t.data = stats.total_ms;
  update_time_pub_.publish(t);
  if (memory_pub_.getNumSubscribers() > 0) {
    std_msgs::UInt64 bytes;
    bytes.data = graph_->memoryBytes();
    memory_pub_.publish(bytes);
  }
  if (working_memory_pub_.getNumSubscribers() > 0) {
    std_msgs::UInt64 bytes;
    bytes.data = graph_->workingBytes();
    working_memory_pub_.publish(bytes);
  }
  std_msgs::Header header;
  header.stamp = msg->header.stamp;
  header.frame_id = fixed_frame_;
  publish(header, robot);
  compute_time_pub_.publish(
      wildos::computeTimeMsg<wildos_msgs::ComputeTime>("navgraph", msg->header.stamp, timer.elapsed()));
}

// Waits on the wall clock, not on ROS time: under a simulator's lockstep clock,
// ROS time stands still until this very node has answered, so tf2's own timed
// wait would never end.
void NavGraphNodelet::waitForTransform(const std::string& frame, const ros::Time& stamp) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(tf_timeout_);
  while (!tf_buffer_->canTransform(fixed_frame_, frame, stamp) && ros::WallTime::now() < deadline)
    ros::WallDuration(0.002).sleep();
}

// The robot's pose at the map's stamp may arrive after the map: wait for it as for
// the map's frame. Without it, fall back to the map's centre — only roughly the robot
// (a rolling map recentres in steps), so say so: planning from a wrong position once
// sent the local goal back onto the robot 5 m short of the goal.
Eigen::Vector2d NavGraphNodelet::robotPosition(const ros::Time& stamp,
                                               const Eigen::Vector2d& fallback) {
  try {
    waitForTransform(robot_frame_, stamp);
    const auto t = tf_buffer_->lookupTransform(fixed_frame_, robot_frame_, stamp);
    return {t.transform.translation.x, t.transform.translation.y};
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(kThrottle, "no transform from '%s' to '%s' at t = %.3f (%s); taking the "
                          "local map's centre as the robot's position", robot_frame_.c_str(),
                          fixed_frame_.c_str(), stamp.toSec(), e.what());
    return fallback;
  }
}

void NavGraphNodelet::publish(const std_msgs::Header& header, const Eigen::Vector2d& robot) {
  // Published as a shared pointer and never touched again: zero copy in a manager.
  boost::shared_ptr<wildos_msgs::NavGraph> msg(new wildos_msgs::NavGraph);
  msg->header = header;
  toMsg(*graph_, robot, *msg);
  graph_pub_.publish(msg);
  last_header_ = header;
  last_robot_ = robot;
  markers_pending_ = true;
  const ros::WallTime now = ros::WallTime::now();
  if (now - last_marker_time_ >= marker_period_) publishMarkers();
}

// Markers cost more than the graph message: at most marker_rate per second, and
// the last graph is always drawn (onMarkerTimer catches up).
void NavGraphNodelet::publishMarkers() {
  markers_pending_ = false;
  last_marker_time_ = ros::WallTime::now();
  if (marker_pub_.getNumSubscribers() == 0) return;
  marker_pub_.publish(graphMarkers(*graph_, last_robot_, last_header_, marker_options_));
}

void NavGraphNodelet::onMarkerTimer(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (markers_pending_) publishMarkers();
}

bool NavGraphNodelet::onSave(wildos_msgs::SaveNavGraph::Request& req,
                             wildos_msgs::SaveNavGraph::Response& res) {
  const GraphFilePolicy::Target target = policy_->resolve(req.path);
  if (!target.ok) {
    res.success = false;
    res.message = target.reason;
    NODELET_ERROR("could not save the navigation graph: %s", res.message.c_str());
    return true;
  }
  res.success = saveTo(target.path, "save_graph", res.message);  // a failure is logged there
  if (res.success) NODELET_INFO("%s", res.message.c_str());
  return true;
}

// A graph file that failed to load (or that was not to be loaded) holds a graph
// this run does not have: it is kept as it is, saves must name another file.
void NavGraphNodelet::loadGraphFile(bool load_graph) {
  if (graph_file_.empty()) return;
  std::error_code error;
  const bool missing = !std::filesystem::exists(graph_file_, error) && !error;
  if (!load_graph) {
    if (missing) return;
    policy_->keep(graph_file_);
    NODELET_WARN("%s exists and ~load_graph is false: it is kept as it is, save_graph and "
                 "autosave will not overwrite it (load it, move it away, or save to another path)",
                 graph_file_.c_str());
    return;
  }
  if (missing) {
    NODELET_INFO("no navigation graph at %s yet: starting with an empty graph, saved there",
                 graph_file_.c_str());
    return;
  }
  try {
    wildos::loadNavGraph(*graph_, graph_file_);
    // Its age: after a crash, what the graph lacks (mapped since then, to be mapped again).
    struct stat st {};
    const double age_s =
        ::stat(graph_file_.c_str(), &st) == 0 ? std::difftime(std::time(nullptr), st.st_mtime) : NAN;
    NODELET_INFO("loaded navigation graph from %s: %zu nodes, %zu edges (saved %.0f s ago)",
                 graph_file_.c_str(), graph_->numNodes(), graph_->numEdges(), age_s);
  } catch (const std::exception& e) {
    policy_->keep(graph_file_);
    const std::string bak = wildos::backupPath(graph_file_);
    const std::string hint =
        std::filesystem::exists(bak, error) ? " (its previous version is " + bak + ")" : "";
    NODELET_ERROR("could not load the navigation graph (%s); starting with an empty graph. %s is "
                  "kept as it is: save_graph and autosave will not overwrite it, give save_graph "
                  "another path%s",
                  e.what(), graph_file_.c_str(), hint.c_str());
  }
}

// A robot's first start with graph_file:=/data/wildos/graph.txt: the folder may not exist
// yet, and every save would fail. It is made once here (only the graph folder, which is
// the only one saves may write into).
void NavGraphNodelet::createGraphFolder() {
  if (graph_file_.empty() || policy_->folder().empty()) return;
  std::error_code error;
  if (std::filesystem::exists(policy_->folder(), error) || error) return;
  if (std::filesystem::create_directories(policy_->folder(), error))
    NODELET_INFO("created the navigation graph's folder %s", policy_->folder().c_str());
  else
    NODELET_ERROR("cannot create the navigation graph's folder %s (%s): saves there will fail",
                  policy_->folder().c_str(), error.message().c_str());
}

// The graph is copied to text under the graph's lock and written outside it; one
// save at a time, so that an older copy never overwrites a newer one. A failure is
// logged through save_log_: a full disk or a read-only folder makes every save fail
// alike, and one line per kind of failure says it (plus one when saves work again).
bool NavGraphNodelet::saveTo(const std::string& path, const char* what, std::string& message) {
  std::lock_guard<std::mutex> save_lock(save_mutex_);
  std::string text;
  size_t nodes = 0;
  uint64_t changes = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    text = wildos::navGraphText(*graph_);
    nodes = graph_->numNodes();
    changes = changes_;
  }
  try {
    wildos::saveNavGraphText(text, path);
  } catch (const std::exception& e) {
    message = e.what();
    if (save_log_.failed(message, ros::WallTime::now().toSec()))
      NODELET_ERROR("%s of the navigation graph failed: %s. The file there is kept as it was; "
                    "saves go on and this is logged again for another reason or after %.0f s "
                    "(%zu failed so far)",
                    what, message.c_str(), kSaveFailureRepeat, save_log_.failures());
    return false;
  }
  message = "saved " + std::to_string(nodes) + " nodes to " + path;
  const GraphFilePolicy::Target graph_file = policy_->resolve("");
  if (graph_file.ok && graph_file.path == path) {
    saved_changes_ = changes;
    if (const size_t failed = save_log_.succeeded())
      NODELET_INFO("saving the navigation graph to %s works again (%s, after %zu failed saves)",
                   path.c_str(), what, failed);
  }
  return true;
}

void NavGraphNodelet::onAutosaveTimer(const ros::WallTimerEvent&) { autosave("periodic"); }

void NavGraphNodelet::autosave(const char* when) {
  if (!autosave_ || changes_ == saved_changes_) return;  // nothing new since the last save
  const GraphFilePolicy::Target target = policy_->resolve("");
  if (!target.ok) {
    NODELET_ERROR_THROTTLE(kSaveFailureRepeat, "autosave (%s) of the navigation graph refused: %s",
                           when, target.reason.c_str());
    return;
  }
  std::string message;
  const std::string what = std::string("autosave (") + when + ")";
  if (saveTo(target.path, what.c_str(), message)) NODELET_DEBUG("%s: %s", what.c_str(), message.c_str());
}

// The last autosave: a clean shutdown loses nothing.
NavGraphNodelet::~NavGraphNodelet() {
  autosave_timer_.stop();
  map_sub_.shutdown();
  if (graph_) autosave("at shutdown");
}

bool NavGraphNodelet::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  graph_ = std::make_unique<wildos::NavGraph>(params_);
  ++changes_;
  map_order_.reset();
  NODELET_INFO("navigation graph reset");
  return true;
}

}  // namespace wildos_navgraph

PLUGINLIB_EXPORT_CLASS(wildos_navgraph::NavGraphNodelet, nodelet::Nodelet)
