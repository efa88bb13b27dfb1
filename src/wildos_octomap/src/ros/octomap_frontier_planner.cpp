#include "wildos_octomap/ros/octomap_frontier_planner.h"

#include <chrono>
#include <cmath>
#include <limits>

#include <pluginlib/class_list_macros.hpp>
#include <ros/names.h>
#include <std_msgs/Float64MultiArray.h>
#include <visualization_msgs/MarkerArray.h>

#include "wildos_core/planning/scored_graph_planner.h"  // pointAlongPath
#include "wildos_octomap/projected_grid_2d.h"
#include "wildos_octomap/ros/cloud_input.h"
#include "wildos_octomap/ros/octomap_markers.h"

namespace wildos_octomap {
namespace {

using wildos_planner::PlannerStatus;
using Clock = std::chrono::steady_clock;
constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  out.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                     .normalized().toRotationMatrix();
  return out;
}

// A relative topic is resolved in the planner nodelet's parent namespace (where
// the simulator publishes lidar/points), not in its private one.
std::string resolveTopic(const ros::NodeHandle& private_nh, const std::string& topic) {
  if (!topic.empty() && topic[0] == '/') return topic;
  return ros::names::append(ros::names::parentNamespace(private_nh.getNamespace()), topic);
}

}  // namespace

OctomapFrontierPlanner::~OctomapFrontierPlanner() {
  cloud_sub_.shutdown();  // no callback may run into a half-destroyed planner
}

void OctomapFrontierPlanner::initialize(const std::string& name, const ros::NodeHandle& private_nh) {
  ros::NodeHandle nh = private_nh;
  OctomapPlannerParams& p = params_;
  nh.param("resolution", p.octree.resolution, p.octree.resolution);
  nh.param("max_range", p.octree.max_range, p.octree.max_range);
  nh.param("max_point_z", p.octree.max_point_z, p.octree.max_point_z);
  nh.param("prob_hit", p.octree.prob_hit, p.octree.prob_hit);
  nh.param("prob_miss", p.octree.prob_miss, p.octree.prob_miss);
  nh.param("ground_z", p.layer.ground_z, p.layer.ground_z);
  nh.param("free_min_height", p.layer.free_min, p.layer.free_min);
  nh.param("free_max_height", p.layer.free_max, p.layer.free_max);
  nh.param("obstacle_min_height", p.layer.obstacle_min, p.layer.obstacle_min);
  nh.param("obstacle_max_height", p.layer.obstacle_max, p.layer.obstacle_max);
  int min_cluster = static_cast<int>(p.clusters.min_cluster_size);
  nh.param("min_cluster_size", min_cluster, min_cluster);
  p.clusters.min_cluster_size = static_cast<size_t>(std::max(1, min_cluster));
  nh.param("cluster_split_size", p.clusters.split_size, p.clusters.split_size);
  nh.param("w_travel", p.selector.w_travel, p.selector.w_travel);
  nh.param("w_goal", p.selector.w_goal, p.selector.w_goal);
  nh.param("keep_radius", p.selector.keep_radius, p.selector.keep_radius);
  nh.param("switch_margin", p.selector.switch_margin, p.selector.switch_margin);
  nh.param("clearance", p.grid.clearance, p.grid.clearance);
  nh.param("start_radius", p.grid.start_radius, p.grid.start_radius);
  nh.param("window_radius", p.window_radius, p.window_radius);
  nh.param("max_window_radius", p.max_window_radius, p.max_window_radius);
  nh.param("d_local", p.d_local, p.d_local);
  nh.param("d_reach", p.d_reach, p.d_reach);
  nh.param("goal_radius", goal_radius_, goal_radius_);
  nh.param<std::string>("fixed_frame", fixed_frame_, "map");
  nh.param<std::string>("octomap_file", octomap_file_, "wildos_octomap.bt");
  nh.param("marker_period", marker_period_, marker_period_);
  int max_voxels = static_cast<int>(max_marker_voxels_);
  nh.param("max_marker_voxels", max_voxels, max_voxels);
  max_marker_voxels_ = static_cast<size_t>(std::max(1, max_voxels));
  std::string topic;
  nh.param<std::string>("cloud_topic", topic, "lidar/points");
  nh.param("untraversable_labels", untraversable_labels_, untraversable_labels_);

  map_ = std::make_unique<OccupancyOctree>(p.octree);
  frontier_ = std::make_unique<FrontierVoxels>(p.layer);
  std::string load;
  if (nh.getParam("load_octomap", load) && !load.empty()) {
    if (map_->readBinary(load)) {
      frontier_->recompute(*map_);
      ROS_INFO("%s: loaded %s (%zu leaves)", name.c_str(), load.c_str(), map_->numLeaves());
    } else {
      ROS_ERROR("%s: cannot read the octomap %s; starting empty", name.c_str(), load.c_str());
    }
  }
  // Lookups are at the cloud's stamp, never waiting: under the simulator's
  // lockstep clock a timed wait would never end.
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  occupied_pub_ = nh.advertise<visualization_msgs::MarkerArray>("occupied_voxels", 1, true);
  frontier_pub_ = nh.advertise<visualization_msgs::MarkerArray>("frontier_markers", 1, true);
  stats_pub_ = nh.advertise<std_msgs::Float64MultiArray>("stats", 10);
  save_srv_ = nh.advertiseService("save_octomap", &OctomapFrontierPlanner::onSave, this);
  const std::string resolved = resolveTopic(private_nh, topic);
  cloud_sub_ = nh.subscribe(resolved, 2, &OctomapFrontierPlanner::onCloud, this);
  ROS_INFO("%s: OcTree at %.2f m from %s in %s (max range %.0f m), free band %.2f-%.2f m over z_g = %.2f m",
           name.c_str(), map_->resolution(), resolved.c_str(), fixed_frame_.c_str(),
           p.octree.max_range, p.layer.free_min, p.layer.free_max, p.layer.ground_z);
}

void OctomapFrontierPlanner::onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud) {
  if (cloud->width * cloud->height == 0) {
    ROS_WARN_THROTTLE(kThrottle, "octomap: empty cloud on %s; skipped, the map is kept",
                      cloud_sub_.getTopic().c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(map_mutex_);
  pending_.push_back({cloud, 0});
  while (pending_.size() > 4) pending_.pop_front();  // a backlog: the oldest go
  insertPending();
}

void OctomapFrontierPlanner::insertPending() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    const sensor_msgs::PointCloud2& cloud = *it->cloud;
    geometry_msgs::TransformStamped t;
    try {
      t = tf_buffer_->lookupTransform(fixed_frame_, cloud.header.frame_id, cloud.header.stamp);
    } catch (const tf2::TransformException& e) {
      // Its transform may still be on its way: try again on the next cloud or solve().
      if (++it->tries < max_cloud_retries_) {
        ++it;
        continue;
      }
      ROS_WARN_THROTTLE(kThrottle, "octomap: no transform %s -> %s at %.2f (%s); cloud skipped, the map is kept",
                        cloud.header.frame_id.c_str(), fixed_frame_.c_str(), cloud.header.stamp.toSec(), e.what());
      it = pending_.erase(it);
      continue;
    }
    const Eigen::Isometry3d sensor = toEigen(t.transform);
    try {
      CloudPoints pts = cloudToFixedFrame(cloud, sensor, untraversable_labels_);
      if (pts.non_finite > 0)
        ROS_WARN_THROTTLE(kThrottle, "octomap: %zu non-finite points of %zu skipped",
                          pts.non_finite, pts.non_finite + pts.points.size());
      InsertStats s = map_->insertScan(pts.points, sensor.translation(), &dirty_);
      // Untraversable ground (water, bush) is flat to the LiDAR: raised into the
      // obstacle band, after the rays so that they do not clear it again.
      const auto t_mark = Clock::now();
      // Only within max_range, like the rays: farther marks would also widen the
      // box the frontier update has to scan.
      std::vector<Eigen::Vector3f> marks;
      const double range = params_.octree.max_range;
      for (const Eigen::Vector3f& p : pts.untraversable)
        if (range <= 0.0 || (p.cast<double>() - sensor.translation()).norm() <= range)
          marks.emplace_back(p.x(), p.y(), static_cast<float>(params_.layer.bandMinZ() + 0.5 * map_->resolution()));
      map_->markOccupied(marks, &dirty_);
      s.ms += msSince(t_mark);
      insert_ms_ += s.ms;
      ++scans_;
    } catch (const std::exception& e) {
      ROS_WARN_THROTTLE(kThrottle, "octomap: unusable cloud (%s); skipped, the map is kept", e.what());
    }
    it = pending_.erase(it);
  }
}

bool OctomapFrontierPlanner::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(map_mutex_);
  std::string error;
  res.success = map_->writeBinary(octomap_file_, &error);
  res.message = res.success ? "wrote " + octomap_file_ : error;
  if (res.success)
    ROS_INFO("octomap: %s", res.message.c_str());
  else
    ROS_ERROR("octomap: %s", res.message.c_str());
  return true;
}

PlannerStatus OctomapFrontierPlanner::solve(const wildos_planner::TerminationCondition& done) {
  path_.clear();
  data_ = wildos_planner::PlannerData();
  local_goal_ = problem_.robot;
  if (done && done()) return PlannerStatus::kTimeout;
  if (!problem_.robot.allFinite() || !problem_.goal.allFinite()) return PlannerStatus::kInvalidProblem;
  if ((problem_.goal - problem_.robot).norm() <= params_.d_reach) return PlannerStatus::kGoalReached;

  std::lock_guard<std::mutex> lock(map_mutex_);
  insertPending();
  const auto t0 = Clock::now();
  frontier_->update(*map_, dirty_);
  dirty_ = Box3();
  clusters_ = FrontierClusters(params_.clusters).compute(frontier_->keys(), map_->resolution());
  const double frontier_ms = msSince(t0);
  const auto t1 = Clock::now();
  const PlannerStatus status = plan();
  const double plan_ms = msSince(t1);
  if (!path_.empty()) {
    path_.front() = problem_.robot;  // the start cell's centre -> the robot itself
    local_goal_ = wildos::pointAlongPath(path_, params_.d_local);
  }
  publish(status, frontier_ms, plan_ms);
  return status;
}

// Windows of window_radius, doubled up to max_window_radius while no cluster in
// them is reachable and some lies outside.
PlannerStatus OctomapFrontierPlanner::plan() {
  const Eigen::Vector2d robot = problem_.robot, goal = problem_.goal;
  const FrontierClusterSelector selector(params_.selector);
  for (double r = params_.window_radius;; r = std::min(2.0 * r, params_.max_window_radius)) {
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(r);
    const ProjectedGrid2D grid = ProjectedGrid2D::project(*map_, params_.layer, robot - half, robot + half);
    const GridPlanner planner(grid, robot, params_.grid);
    const DistanceField field = planner.distancesFrom();
    if (field.start < 0) return PlannerStatus::kInvalidProblem;

    // Exact: a reachable cell within goal_radius of the goal (the goal itself may
    // be an object, or just beyond clearance).
    std::optional<size_t> goal_cell;
    double best = std::numeric_limits<double>::infinity();
    const int k = static_cast<int>(std::ceil(goal_radius_ / grid.resolution()));
    int gx, gy;
    grid.cellOf(goal, gx, gy);  // may lie outside: the cells around it may not
    for (int dy = -k; dy <= k; ++dy)
      for (int dx = -k; dx <= k; ++dx) {
        if (!grid.contains(gx + dx, gy + dy)) continue;
        const size_t c = grid.index(gx + dx, gy + dy);
        const double d = (grid.centre(gx + dx, gy + dy) - goal).norm();
        if (field.reachable(c) && d <= goal_radius_ && d < best) {
          best = d;
          goal_cell = c;
        }
      }
    if (goal_cell) {
      path_ = planner.pathTo(field, *goal_cell);
      data_.cost = field.distance[*goal_cell];
      return PlannerStatus::kExactSolution;
    }

    std::vector<double> costs;
    const auto choice = selector.select(clusters_, grid, field, goal, problem_.blacklisted_regions,
                                        problem_.blacklist_radius, &costs, previous_target_);
    if (choice) {
      previous_target_ = choice->target;
      path_ = planner.pathTo(field, choice->target_cell);
      data_.has_chosen_frontier = true;
      data_.chosen_frontier = static_cast<wildos::NodeId>(choice->cluster);
      data_.chosen_frontier_position = choice->target;
      data_.cost = choice->cost;
      for (size_t c = 0; c < clusters_.size(); ++c)
        data_.goal_edges.push_back({static_cast<wildos::NodeId>(c), clusters_[c].centroid, costs[c]});
      return PlannerStatus::kApproximateSolution;
    }
    bool beyond = false;
    for (const FrontierCluster& c : clusters_) beyond = beyond || ((c.centroid - robot).cwiseAbs().maxCoeff() > r);
    if (!beyond || r >= params_.max_window_radius) break;
  }
  return clusters_.empty() ? PlannerStatus::kExhausted : PlannerStatus::kNoSolution;
}

void OctomapFrontierPlanner::publish(PlannerStatus status, double frontier_ms, double plan_ms) {
  std_msgs::Float64MultiArray stats;
  std_msgs::MultiArrayDimension dim;
  dim.label = "memory_bytes,insert_ms,frontier_ms,plan_ms,leaves,frontier_voxels,clusters,scans,status";
  dim.size = 9;
  dim.stride = 9;
  stats.layout.dim.push_back(dim);
  // OcTree::memoryUsage() counts the leaves by walking the whole tree: about once
  // a second of (simulated) time, not on every solve.
  const ros::Time now = ros::Time::now();
  if (memory_bytes_ == 0 || now >= next_memory_ || now + ros::Duration(1.0) < next_memory_) {  // due, or time jumped back
    memory_bytes_ = map_->memoryBytes();
    next_memory_ = now + ros::Duration(1.0);
  }
  stats.data = {static_cast<double>(memory_bytes_), insert_ms_, frontier_ms, plan_ms,
                static_cast<double>(leaves_), static_cast<double>(frontier_->size()),
                static_cast<double>(clusters_.size()), static_cast<double>(scans_),
                static_cast<double>(static_cast<int>(status))};
  stats_pub_.publish(stats);
  insert_ms_ = 0.0;
  if (ros::WallTime::now() < next_markers_) return;
  next_markers_ = ros::WallTime::now() + ros::WallDuration(marker_period_);
  leaves_ = map_->numLeaves();  // walks the whole tree too: only this often
  const ros::Time stamp = ros::Time::now();
  if (occupied_pub_.getNumSubscribers() > 0)
    occupied_pub_.publish(occupiedVoxelMarkers(*map_, fixed_frame_, stamp, max_marker_voxels_));
  if (frontier_pub_.getNumSubscribers() > 0) {
    std::optional<Eigen::Vector2d> target;
    if (data_.has_chosen_frontier) target = data_.chosen_frontier_position;
    frontier_pub_.publish(frontierMarkers(clusters_, params_.layer.markerZ(), map_->resolution(), target,
                                          fixed_frame_, stamp));
  }
}

}  // namespace wildos_octomap

PLUGINLIB_EXPORT_CLASS(wildos_octomap::OctomapFrontierPlanner, wildos_planner::GlobalPlanner)
