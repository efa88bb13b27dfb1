// wildos_sim node: runs a Simulation and publishes what the paper's robot would
// (local traversability map, three cameras with CameraInfo, LiDAR, odometry, TF
// map -> odom -> base_link -> sensors, /clock), takes the stack's local goal,
// and at the end writes results.json and mission.png. In lockstep mode (the
// default) simulated time advances only once the stack has answered the latest
// local map, so a mission does not depend on how busy the machine is. It publishes the
// operator's query (the goal object's name; ~goal_object asks for another object of the
// world) and records the goal estimates against the true object (results.json).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <geometry_msgs/Twist.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/synthetic/synthetic_scene.h"
#include "wildos_sim/mission/fault_schedule.h"
#include "wildos_sim/mission/goal_estimate_track.h"
#include "wildos_sim/mission/simulation.h"
#include "lockstep.h"
#include "malformed_messages.h"
#include "mission_output.h"
#include "oracle_vision_publisher.h"
#include "ros_images.h"
#include "world_from_params.h"

using namespace wildos_sim;

namespace {

geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& t, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped out = tf2::eigenToTransform(t);
  out.header.stamp = stamp;
  out.header.frame_id = parent;
  out.child_frame_id = child;
  return out;
}

Eigen::Isometry3d planar(const wildos::Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace

class SimNode {
 public:
  SimNode() : pnh_("~") {}

  int run() {
    std::string out_dir, planner_name;
    pnh_.param<std::string>("out_dir", out_dir, "");
    pnh_.param<std::string>("planner", planner_name, "");
    pnh_.param("lockstep", lockstep_, true);
    double ack_timeout = 30.0;
    pnh_.param("ack_timeout", ack_timeout, ack_timeout);
    lockstep_wait_ = std::make_unique<Lockstep>(ack_timeout);
    pnh_.param("realtime_factor", realtime_factor_, 1.0);
    pnh_.param("progress_period", progress_period_, 10.0);
    pnh_.param<std::string>("fixed_frame", fixed_frame_, "map");
    pnh_.param("publish_ground_truth", ground_truth_, true);
    int seed = 0;
    pnh_.param("seed", seed, seed);

    SimulationConfig config;
    pnh_.param("camera_width", config.rig.width, 480);
    pnh_.param("camera_height", config.rig.height, 270);
    pnh_.param("cameras", config.cameras, config.cameras);
    pnh_.param("lidar", config.lidar, config.lidar);
    pnh_.param("dt", config.dt, config.dt);
    pnh_.param("stuck_timeout", config.stuck_timeout, config.stuck_timeout);
    pnh_.param("external_control", config.external_control, config.external_control);
    pnh_.param("collision_guard", config.collision_guard, config.collision_guard);
    config.local_planner.seed = static_cast<uint32_t>(seed) * 7919u + 17u;
    // Lockstep missions are reproducible only if the local planner stops at its
    // iteration bound, not at a wall-clock budget that depends on the machine's load.
    pnh_.param("local_planner_time_budget", config.local_planner.time_budget,
               lockstep_ ? 30.0 : config.local_planner.time_budget);

    World world;
    try {
      world = worldFromParams(pnh_, static_cast<uint32_t>(seed));
    } catch (const std::exception& e) {
      ROS_FATAL("wildos_sim: cannot make the world: %s", e.what());
      return 1;
    }
    ROS_INFO("wildos_sim: world '%s' (%.0f x %.0f m, %zu obstacles), start (%.1f, %.1f, %.0f deg), "
             "goal '%s' at (%.1f, %.1f), g0 (%.1f, %.1f), %s",
             world.name.c_str(), world.max.x() - world.min.x(), world.max.y() - world.min.y(),
             world.obstacles.size(), world.mission.start.x(), world.mission.start.y(),
             world.mission.start_yaw * 180.0 / M_PI, world.mission.goal_object.c_str(),
             world.goalPosition().x(), world.goalPosition().y(), world.mission.prior_goal.x(),
             world.mission.prior_goal.y(), lockstep_ ? "lockstep" : "real time");
    track_ = std::make_unique<GoalEstimateTrack>(world.goalPosition());
    // The simulation rasterises the world: a bad config (a resolution too fine for the extent)
    // or a machine short of memory gives one line and a clean exit, not a core dump.
    try {
      sim_ = std::make_unique<Simulation>(std::move(world), config);
    } catch (const std::exception& e) {
      ROS_FATAL("wildos_sim: cannot start the simulation: %s", e.what());
      return 1;
    }

    if (!readFaults()) return 1;

    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("local_map", 1);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    g0_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("prior_goal", 1, true);
    path_pub_ = nh_.advertise<nav_msgs::Path>("sim/local_path", 1);
    outcome_pub_ = nh_.advertise<std_msgs::String>("sim/outcome", 1, true);
    // With external_control the robot obeys cmd_vel; else it reports the command
    // its built-in local planner executes.
    if (config.external_control)
      cmd_sub_ = nh_.subscribe("cmd_vel", 1, &SimNode::onCommand, this);
    else
      cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    update_time_sub_ = nh_.subscribe("navgraph/update_time", 100, &SimNode::onGraphUpdateTime, this);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("lidar/points", 1);
    for (size_t i = 0; i < sim_->rig().size(); ++i) {
      const std::string cam = "camera_" + sim_->rig().mount(i).name;
      CameraPubs pubs;
      pubs.frame = cam + "_optical";
      pubs.image = nh_.advertise<sensor_msgs::Image>(cam + "/image_raw", 1);
      pubs.info = nh_.advertise<sensor_msgs::CameraInfo>(cam + "/camera_info", 1);
      if (ground_truth_) {
        pubs.depth = nh_.advertise<sensor_msgs::Image>(cam + "/ground_truth/depth", 1);
        pubs.label = nh_.advertise<sensor_msgs::Image>(cam + "/ground_truth/labels", 1);
        pubs.traversability = nh_.advertise<sensor_msgs::Image>(cam + "/ground_truth/traversability", 1);
        pubs.frontier = nh_.advertise<sensor_msgs::Image>(cam + "/ground_truth/frontiers", 1);
        pubs.object = nh_.advertise<sensor_msgs::Image>(cam + "/ground_truth/object_mask", 1);
      }
      cameras_.push_back(pubs);
    }
    // Oracle vision: the vision maps from the ground truth, degraded by a preset
    // (none | mild | strong | correlated), or off when a vision model publishes them.
    std::string oracle_level;
    pnh_.param<std::string>("oracle_vision", oracle_level, "none");
    if (config.cameras && oracle_level != "off") {
      std::vector<std::string> optical_frames;
      for (const CameraPubs& pubs : cameras_) optical_frames.push_back(pubs.frame);
      try {
        oracle_ = std::make_unique<OracleVisionPublisher>(
            nh_, OracleVisionParams::preset(oracle_level, static_cast<uint32_t>(seed)), fixed_frame_,
            optical_frames);
      } catch (const std::invalid_argument& e) {
        ROS_FATAL("wildos_sim: %s", e.what());
        return 1;
      }
    }
    // Which vision runs, for results.json: with the oracle off, a model publishes the vision
    // maps ("explorfm"), unless no stage reads them and none was started ("none").
    vision_.oracle_level = oracle_level;
    pnh_.param<std::string>("vision", vision_.source, oracle_level == "off" ? "explorfm" : "oracle");
    if (!config.cameras) vision_.source = "none";  // no cameras, no vision maps
    else if (oracle_) vision_.source = "oracle";   // the oracle's maps, whatever was said
    pnh_.param<std::string>("explorfm_model", vision_.explorfm_model, "");
    const bool model_vision = config.cameras && oracle_level == "off" && vision_.source != "none";
    // Lockstep: the vision maps are waited for only from a vision model (oracle off).
    pnh_.param("wait_for_graph", lockstep_wait_->graph.wanted, true);
    pnh_.param("wait_for_local_goal", lockstep_wait_->local_goal.wanted, true);
    pnh_.param("wait_for_vision_maps", lockstep_wait_->vision_maps.wanted, model_vision);
    goal_sub_ = nh_.subscribe("local_goal", 1, &SimNode::onLocalGoal, this);
    graph_sub_ = nh_.subscribe("nav_graph", 1, &SimNode::onGraph, this);
    // Heard also when not waited for (real time), to count the model's answers.
    if (lockstep_wait_->vision_maps.wanted || model_vision)
      vision_sub_ = nh_.subscribe("vision_maps", 1, &SimNode::onVisionMaps, this);
    // The operator's text query: the name of the mission's goal object (latched), unless
    // someone else (a test, an operator) publishes it. The oracle vision and the rendered
    // object mask follow the latest query heard, as a vision model would.
    bool publish_query = true;
    pnh_.param("publish_query", publish_query, publish_query);
    query_sub_ = nh_.subscribe("query", 1, &SimNode::onQuery, this);
    if (publish_query) {
      query_pub_ = nh_.advertise<std_msgs::String>("query", 1, true);
      std_msgs::String query;
      query.data = sim_->world().mission.goal_object;
      query_pub_.publish(query);
      query_ = query.data;
    }
    // The mission's goal object by name, for a client that sends it as a FindObject goal
    // (mission.launch via_action:=true).
    goal_object_pub_ = nh_.advertise<std_msgs::String>("sim/goal_object", 1, true);
    std_msgs::String object;
    object.data = sim_->world().mission.goal_object;
    goal_object_pub_.publish(object);
    // The triangulation's estimates and the planner's goal, for results.json.
    estimate_sub_ = nh_.subscribe("goal_estimate", 10, &SimNode::onGoalEstimate, this);
    status_sub_ = nh_.subscribe("planner_status", 10, &SimNode::onPlannerStatus, this);
    publishStatic();

    ros::AsyncSpinner spinner(2);
    spinner.start();
    loop();
    finish(out_dir, planner_name, seed);
    bool linger = false;  // keep serving (latched outcome, TF) until shut down: for tests
    pnh_.param("linger", linger, linger);
    if (linger) ros::waitForShutdown();
    spinner.stop();
    return 0;
  }

 private:
  struct CameraPubs {
    std::string frame;
    ros::Publisher image, info, depth, label, traversability, frontier, object;
  };

  void onLocalGoal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_goal_ = Vec2(goal->pose.position.x, goal->pose.position.y);
    lockstep_wait_->local_goal.heard(goal->header.stamp);
  }
  void onCommand(const geometry_msgs::Twist::ConstPtr& cmd) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_command_ = VelocityCommand{cmd->linear.x, cmd->angular.z};
  }
  void onGraphUpdateTime(const std_msgs::Float64::ConstPtr& ms) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++graph_updates_;
    graph_update_ms_ += (ms->data - graph_update_ms_) / graph_updates_;
  }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& graph) {
    std::lock_guard<std::mutex> lock(mutex_);
    graph_ = graph;
    lockstep_wait_->graph.heard(graph->header.stamp);
  }
  void onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& maps) {
    std::lock_guard<std::mutex> lock(mutex_);
    lockstep_wait_->vision_maps.heard(maps->header.stamp);
  }
  void onQuery(const std_msgs::String::ConstPtr& query) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (query->data == query_) return;
    query_ = query->data;
    if (!sim_->world().object(query_))
      ROS_WARN("wildos_sim: query '%s' names no object of world '%s'; the oracle vision sees no "
               "object", query_.c_str(), sim_->world().name.c_str());
    else
      ROS_INFO("wildos_sim: query '%s'", query_.c_str());
  }
  // Queued for the simulation thread, which knows where the robot is.
  void onGoalEstimate(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    const Vec2 p(goal->pose.position.x, goal->pose.position.y);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || goal->header.frame_id != fixed_frame_) {
      ROS_WARN_THROTTLE(5.0, "wildos_sim: goal_estimate (%.1f, %.1f) in frame '%s' is not a finite "
                        "point in '%s'; not recorded", p.x(), p.y(), goal->header.frame_id.c_str(),
                        fixed_frame_.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    pending_estimates_.push_back(p);
  }
  void onPlannerStatus(const wildos_msgs::PlannerStatus::ConstPtr& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_sources_.push_back(status->goal_source == "estimate");
  }
  void trackEstimates();
  bool readFaults();
  void announceFaults(double from, double to);
  ros::Time stackTime() const { return ros::Time(sim_->time() - faults_.clockLag(sim_->time())); }
  Corruption nextCorruption() { return FaultSchedule::corruption(malformed_count_++); }

  void publishStatic();
  void loop();
  void publishClock();
  void publishPose(const ros::Time& stamp);
  void publishLocalMap(const ros::Time& stamp);
  void publishCameras(const ros::Time& stamp);
  void publishLidar(const ros::Time& stamp);
  void offerSensorsAgain(bool cameras);
  void finish(const std::string& out_dir, const std::string& planner, int seed);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<Simulation> sim_;
  bool lockstep_ = true, ground_truth_ = true;
  std::unique_ptr<OracleVisionPublisher> oracle_;
  VisionRecord vision_;
  double realtime_factor_ = 1.0, progress_period_ = 10.0;
  std::string fixed_frame_;
  ros::Publisher clock_pub_, map_pub_, odom_pub_, g0_pub_, path_pub_, cloud_pub_, outcome_pub_;
  std::vector<CameraPubs> cameras_;
  ros::Subscriber goal_sub_, graph_sub_, cmd_sub_, update_time_sub_;
  ros::Publisher cmd_pub_;
  std::optional<VelocityCommand> pending_command_;
  double graph_update_ms_ = 0.0;
  int graph_updates_ = 0;
  std::unique_ptr<Lockstep> lockstep_wait_;  // its Acks are guarded by mutex_
  ros::Subscriber vision_sub_, query_sub_, estimate_sub_, status_sub_;
  // The latest camera images and infos, offered again while the vision maps are awaited.
  std::vector<std::pair<sensor_msgs::ImageConstPtr, sensor_msgs::CameraInfoConstPtr>> last_camera_set_;
  ros::Publisher query_pub_, goal_object_pub_;
  std::string query_;  // the latest query heard (or published)
  std::unique_ptr<GoalEstimateTrack> track_;
  std::vector<Vec2> pending_estimates_;
  std::vector<bool> pending_sources_;  // planned on an estimate?
  tf2_ros::StaticTransformBroadcaster static_tf_;
  tf2_ros::TransformBroadcaster tf_;
  std::mutex mutex_;
  std::optional<Vec2> pending_goal_;
  wildos_msgs::NavGraph::ConstPtr graph_;
  nav_msgs::OccupancyGridConstPtr last_map_;
  FaultSchedule faults_;  // ~fault: what to withhold or break, and when
  uint64_t malformed_count_ = 0;
};

// ~fault (FaultSchedule's spec; "none" by default): faults injected into what the simulator
// publishes, at mission times. A spec that does not parse stops the node with its reason.
bool SimNode::readFaults() {
  std::string spec;
  pnh_.param<std::string>("fault", spec, "none");
  try {
    faults_ = FaultSchedule::parse(spec);
    std::vector<std::string> cameras;
    for (size_t i = 0; i < sim_->rig().size(); ++i) cameras.push_back(sim_->rig().mount(i).name);
    faults_.checkCameras(cameras);
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("wildos_sim: ~fault refused: %s", e.what());
    return false;
  }
  for (const Fault& f : faults_.faults())
    ROS_INFO("wildos_sim: fault injection planned: %s", FaultSchedule::describe(f).c_str());
  return true;
}

// One line per fault start and end; at a jump of the clock, the lockstep awaits answers at
// the new, earlier stamps.
void SimNode::announceFaults(double from, double to) {
  for (const std::string& line : faults_.transitions(from, to))
    ROS_WARN("[sim %6.1f s] wildos_sim: fault injection: %s", to, line.c_str());
  if (faults_.clockLag(to) > faults_.clockLag(from)) {
    std::lock_guard<std::mutex> lock(mutex_);
    lockstep_wait_->restartClock();
  }
}

void SimNode::publishStatic() {
  std::vector<geometry_msgs::TransformStamped> t;
  const ros::Time stamp(0.0);
  t.push_back(toTransform(Eigen::Isometry3d::Identity(), fixed_frame_, "odom", stamp));
  for (size_t i = 0; i < sim_->rig().size(); ++i)
    t.push_back(toTransform(sim_->rig().opticalInBase(i), "base_link", cameras_[i].frame, stamp));
  if (sim_->hasLidar())
    t.push_back(toTransform(sim_->lidar().sensorInBase(), "base_link", "lidar", stamp));
  static_tf_.sendTransform(t);
  const Vec2 g0 = sim_->world().mission.prior_goal;
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = fixed_frame_;
  goal.pose.position.x = g0.x();
  goal.pose.position.y = g0.y();
  goal.pose.orientation.w = 1.0;
  g0_pub_.publish(goal);
}

void SimNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = stackTime();
  clock_pub_.publish(c);
}

void SimNode::publishPose(const ros::Time& stamp) {
  const wildos::Pose2D& p = sim_->pose();
  if (!faults_.tfMissing(sim_->time()))
    tf_.sendTransform(toTransform(planar(p), "odom", "base_link", stamp));
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position.x = p.x;
  odom.pose.pose.position.y = p.y;
  odom.pose.pose.orientation.z = std::sin(0.5 * p.yaw);
  odom.pose.pose.orientation.w = std::cos(0.5 * p.yaw);
  odom.twist.twist.linear.x = sim_->linearVelocity();
  odom.twist.twist.angular.z = sim_->angularVelocity();
  odom_pub_.publish(odom);
}

void SimNode::publishLocalMap(const ros::Time& stamp) {
  const wildos::LocalMap& map = sim_->senseLocalMap();
  nav_msgs::OccupancyGridPtr grid(new nav_msgs::OccupancyGrid);
  grid->header.stamp = stamp;
  grid->header.frame_id = "odom";  // odom == map here: the simulator localises perfectly
  grid->info.map_load_time = stamp;
  grid->info.resolution = static_cast<float>(map.resolution());
  grid->info.width = static_cast<uint32_t>(map.width());
  grid->info.height = static_cast<uint32_t>(map.height());
  grid->info.origin.position.x = map.origin().x;
  grid->info.origin.position.y = map.origin().y;
  grid->info.origin.orientation.w = 1.0;
  grid->data = wildos::toOccupancy(map);
  map_pub_.publish(grid);
  last_map_ = grid;

  nav_msgs::Path path;
  path.header.stamp = stamp;
  path.header.frame_id = fixed_frame_;
  for (const wildos::Pose2D& q : sim_->localPath()) {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    ps.pose.position.x = q.x;
    ps.pose.position.y = q.y;
    ps.pose.orientation.z = std::sin(0.5 * q.yaw);
    ps.pose.orientation.w = std::cos(0.5 * q.yaw);
    path.poses.push_back(ps);
  }
  path_pub_.publish(path);
}

void SimNode::publishCameras(const ros::Time& stamp) {
  std::string query;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    query = query_;
  }
  const std::vector<CameraFrame>& frames = sim_->renderCameras(query);
  const double t = sim_->time();
  for (size_t i = 0; i < frames.size() && i < cameras_.size(); ++i) {
    const CameraFrame& f = frames[i];
    const CameraPubs& pubs = cameras_[i];
    if (faults_.cameraSilent(sim_->rig().mount(i).name, t)) {
      std::lock_guard<std::mutex> lock(mutex_);
      last_camera_set_.resize(cameras_.size());
      last_camera_set_[i] = {};  // nothing to offer again either
      continue;
    }
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = pubs.frame;
    sensor_msgs::ImageConstPtr image = toImage(header, f.width, f.height, "rgb8", f.rgb, 3);
    if (faults_.malformed(t))
      image = boost::make_shared<sensor_msgs::Image>(malformedImage(*image, nextCorruption()));
    const auto info = boost::make_shared<sensor_msgs::CameraInfo>(cameraInfo(header, sim_->rig().camera(i)));
    pubs.image.publish(image);
    pubs.info.publish(info);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last_camera_set_.resize(cameras_.size());
      last_camera_set_[i] = {image, info};
    }
    if (!ground_truth_) continue;
    pubs.depth.publish(toImage(header, f.width, f.height, "32FC1", f.depth, 1));
    pubs.label.publish(toImage(header, f.width, f.height, "mono8", f.label, 1));
    pubs.traversability.publish(toImage(header, f.width, f.height, "32FC1", f.traversability, 1));
    pubs.frontier.publish(toImage(header, f.width, f.height, "mono8", f.frontier, 1));
    pubs.object.publish(toImage(header, f.width, f.height, "mono8", f.object_mask, 1));
  }
  if (!oracle_) return;
  oracle_->publish(stamp, frames, sim_->rig(), sim_->pose(), query, [&](wildos_msgs::VisionMaps& maps) {
    auto& cams = maps.cameras;
    for (size_t i = sim_->rig().size(); i-- > 0;)
      if (i < cams.size() && faults_.cameraSilent(sim_->rig().mount(i).name, t)) cams.erase(cams.begin() + i);
    if (!faults_.malformed(t)) return;
    for (wildos_msgs::CameraVisionMaps& c : cams)
      for (sensor_msgs::Image* image : {&c.traversability, &c.frontiers, &c.object_mask})
        if (!image->data.empty()) *image = malformedImage(*image, nextCorruption());
  });
}

void SimNode::publishLidar(const ros::Time& stamp) {
  const std::vector<LidarPoint>& points = sim_->scanLidar();
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header.stamp = stamp;
  cloud->header.frame_id = "lidar";
  sensor_msgs::PointCloud2Modifier modifier(*cloud);
  modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                sensor_msgs::PointField::FLOAT32, "z", 1,
                                sensor_msgs::PointField::FLOAT32, "label", 1,
                                sensor_msgs::PointField::FLOAT32);
  modifier.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z"),
      label(*cloud, "label");
  for (const LidarPoint& p : points) {
    *x = p.x;
    *y = p.y;
    *z = p.z;
    *label = p.label;
    ++x, ++y, ++z, ++label;
  }
  if (faults_.malformed(sim_->time()))
    cloud_pub_.publish(malformedCloud(*cloud, nextCorruption()));
  else
    cloud_pub_.publish(cloud);
}

// The stack may still be starting, or a message was lost: the map again, and the camera
// set to a vision model that has not answered it, so that the answer is the same whenever
// the model came up.
void SimNode::offerSensorsAgain(bool cameras) {
  map_pub_.publish(last_map_);
  if (!cameras) return;
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t i = 0; i < last_camera_set_.size(); ++i) {
    if (!last_camera_set_[i].first) continue;
    cameras_[i].info.publish(last_camera_set_[i].second);  // the info first: the model needs it for the image
    cameras_[i].image.publish(last_camera_set_[i].first);
  }
}

void SimNode::trackEstimates() {
  const wildos::Pose2D& p = sim_->pose();
  const Vec2 robot(p.x, p.y);
  std::vector<Vec2> estimates;
  std::vector<bool> sources;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    estimates.swap(pending_estimates_);
    sources.swap(pending_sources_);
  }
  track_->addRobot(sim_->time(), robot);
  for (const Vec2& e : estimates) {
    const bool first = track_->estimates().empty();
    track_->addEstimate(sim_->time(), robot, e);
    if (first && !track_->estimates().empty())
      ROS_INFO("[sim %6.1f s] first goal estimate (%.1f, %.1f): %.1f m off the %s, %.1f m away",
               sim_->time(), e.x(), e.y(), track_->estimates().back().error_m,
               sim_->world().mission.goal_object.c_str(), track_->estimates().back().range_m);
  }
  // Both in the simulated time they were heard at, so that they compare.
  for (const bool from_estimate : sources) {
    const bool switched = track_->switchTime().has_value();
    track_->addGoalSource(sim_->time(), from_estimate);
    if (!switched && track_->switchTime())
      ROS_INFO("[sim %6.1f s] the planner's goal switched from g0 to the estimate", *track_->switchTime());
  }
}

void SimNode::loop() {
  double next_progress = 0.0;
  const ros::WallTime wall_start = ros::WallTime::now();
  publishClock();
  while (ros::ok() && sim_->outcome() == MissionOutcome::kRunning) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_goal_) sim_->setLocalGoal(*pending_goal_);
      pending_goal_.reset();
      if (pending_command_) sim_->setCommand(*pending_command_);
      pending_command_.reset();
    }
    const double before = sim_->time();
    const Simulation::Due due = sim_->step();
    announceFaults(before, sim_->time());
    trackEstimates();
    const ros::Time stamp = stackTime();  // mission time, unless a fault turned the clock back
    publishClock();
    publishPose(stamp);
    if (cmd_pub_) {
      geometry_msgs::Twist twist;
      twist.linear.x = sim_->command().v;
      twist.angular.z = sim_->command().omega;
      cmd_pub_.publish(twist);
    }
    if (due.cameras) {
      // A set the fault withheld or broke cannot be answered by the model: not awaited.
      const double t = sim_->time();
      bool whole = !faults_.malformed(t);
      for (size_t i = 0; i < sim_->rig().size(); ++i) whole = whole && !faults_.cameraSilent(sim_->rig().mount(i).name, t);
      publishCameras(stamp);
      std::lock_guard<std::mutex> lock(mutex_);
      if (whole) lockstep_wait_->camera_stamp = stamp.toSec();
    }
    if (due.lidar) publishLidar(stamp);
    if (due.local_map) {
      publishLocalMap(stamp);
      if (lockstep_)  // without TF the graph still answers (the map's centre for the robot)
        lockstep_wait_->wait(stamp, mutex_, [this](bool cameras) { offerSensorsAgain(cameras); });
    }
    if (!lockstep_) {  // real time: hold each step to its share of the wall clock
      const ros::WallTime target =
          wall_start + ros::WallDuration(sim_->time() / std::max(1e-3, realtime_factor_));
      const ros::WallDuration wait = target - ros::WallTime::now();
      if (wait > ros::WallDuration(0)) wait.sleep();
    }
    if (sim_->time() >= next_progress) {
      next_progress += progress_period_;
      const auto status = sim_->localPlanStatus();
      const auto goal = sim_->localGoal();
      const auto estimate = track_->last();
      char off[32] = "none";
      if (estimate) std::snprintf(off, sizeof(off), "%.1f m off", estimate->error_m);
      ROS_INFO("[sim %6.1f s] at (%.1f, %.1f), driven %6.1f m, %6.1f m to the goal, local goal "
               "(%.1f, %.1f), local planner: %s, goal estimate %s",
               sim_->time(), sim_->pose().x, sim_->pose().y, sim_->report().path_length_m,
               sim_->distanceToGoal(), goal ? goal->x() : NAN, goal ? goal->y() : NAN,
               status ? statusName(*status) : "waiting for a local goal", off);
    }
  }
}

void SimNode::finish(const std::string& out_dir, const std::string& planner, int seed) {
  const MissionReport r = sim_->report();
  ROS_INFO("wildos_sim: mission %s after %.1f s, %.1f m driven (shortest %.1f m), SPL %.2f, "
           "%d stops, %d guard brakes",
           outcomeName(r.outcome), r.time_s, r.path_length_m, r.shortest_path_m, r.spl, r.stops,
           r.guard_brakes);
  std_msgs::String outcome;
  outcome.data = outcomeName(r.outcome);
  outcome_pub_.publish(outcome);
  if (out_dir.empty()) return;
  MissionLabels labels;
  labels.planner = planner;
  labels.seed = seed;
  labels.vision = vision_;
  labels.lockstep = lockstep_;
  labels.lockstep_timeout_s = lockstep_wait_->timeout();
  wildos_msgs::NavGraph::ConstPtr graph;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    labels.query = query_;
    labels.navgraph_update_ms = graph_update_ms_;
    graph = graph_;
    for (const Ack* ack : {&lockstep_wait_->graph, &lockstep_wait_->local_goal, &lockstep_wait_->vision_maps})
      if (ack->wanted || ack->answers > 0) labels.stages[ack->key] = {ack->answers, ack->timeouts};
  }
  writeMissionOutput(out_dir, *sim_, *track_, labels, graph);
}

int main(int argc, char** argv) {
  ros::init(argc, argv, "wildos_sim");
  SimNode node;
  const int rc = node.run();
  ros::shutdown();
  return rc;
}
