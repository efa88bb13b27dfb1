// OctomapFrontierPlanner: the dense baseline as a GlobalPlanner plugin. It
// ignores the navigation graph: it builds its own OcTree from the LiDAR cloud
// (~cloud_topic, transformed with tf2 at the cloud's stamp into ~fixed_frame),
// keeps the frontier voxels of the ground layer, and on solve() clusters them,
// projects the tree around the robot to a 2D grid, and plans with clearance to
// the goal when it is reachable in known free space (exact) or else to the
// cluster of least  w_travel d_travel + w_goal ||v - goal||  (approximate).
// Clouds are inserted in the subscriber callback; one mutex guards the map
// against solve(). rviz: ~occupied_voxels, ~frontier_markers; ~stats carries
// memory and timings; ~save_octomap writes the tree (OctoMap .bt).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "wildos_octomap/frontier_cluster_selector.h"
#include "wildos_octomap/frontier_clusters.h"
#include "wildos_octomap/frontier_voxels.h"
#include "wildos_octomap/grid_planner.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_planner/global_planner.h"

namespace wildos_octomap {

struct OctomapPlannerParams {
  OccupancyOctreeParams octree;
  GroundLayer layer;
  FrontierClusterParams clusters;
  FrontierSelectorParams selector;
  GridPlannerParams grid;
  double window_radius = 30.0;      // [m] first planning window around the robot
  double max_window_radius = 120.0;  // [m] doubled up to this when no cluster is reachable
  double d_local = 5.0;             // d_local [m]
  double d_reach = 0.5;             // d_reach [m]
};

class OctomapFrontierPlanner : public wildos_planner::GlobalPlanner {
 public:
  OctomapFrontierPlanner() = default;
  ~OctomapFrontierPlanner() override;

  void initialize(const std::string& name, const ros::NodeHandle& private_nh) override;
  void setProblem(const wildos_planner::PlanningProblem& problem) override { problem_ = problem; }
  wildos_planner::PlannerStatus solve(const wildos_planner::TerminationCondition& done) override;
  const std::vector<Eigen::Vector2d>& solutionPath() const override { return path_; }
  Eigen::Vector2d localGoal() const override { return local_goal_; }
  wildos_planner::PlannerData plannerData() const override { return data_; }

 private:
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud);
  // Inserts the queued clouds whose transform is known; needs map_mutex_.
  void insertPending();
  bool onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  wildos_planner::PlannerStatus plan();
  void publish(wildos_planner::PlannerStatus status, double frontier_ms, double plan_ms);

  OctomapPlannerParams params_;
  std::string fixed_frame_ = "map", octomap_file_;
  double goal_radius_ = 3.0;  // [m] reachable cells this close to the goal count as reaching it
  double marker_period_ = 1.0;  // [s] wall clock between marker updates
  size_t max_marker_voxels_ = 200000;
  int max_cloud_retries_ = 20;
  std::vector<int> untraversable_labels_;  // cloud labels raised into the obstacle band  // solve()/callback rounds a cloud waits for its transform

  std::mutex map_mutex_;  // the tree, the frontier set, the queue, the dirty box
  std::unique_ptr<OccupancyOctree> map_;
  std::unique_ptr<FrontierVoxels> frontier_;
  Box3 dirty_;  // swept since the frontier set was last updated
  struct Pending {
    sensor_msgs::PointCloud2::ConstPtr cloud;
    int tries = 0;
  };
  std::deque<Pending> pending_;
  double insert_ms_ = 0.0;  // insertions since the last solve()
  size_t scans_ = 0;
  size_t leaves_ = 0;  // the tree's leaf count, refreshed with the markers
  size_t memory_bytes_ = 0;  // OcTree::memoryUsage(), refreshed every second
  ros::Time next_memory_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber cloud_sub_;
  ros::Publisher occupied_pub_, frontier_pub_, stats_pub_;
  ros::ServiceServer save_srv_;
  ros::WallTime next_markers_;

  wildos_planner::PlanningProblem problem_;
  std::vector<Eigen::Vector2d> path_;
  Eigen::Vector2d local_goal_ = Eigen::Vector2d::Zero();
  wildos_planner::PlannerData data_;
  std::vector<FrontierCluster> clusters_;
  std::optional<Eigen::Vector2d> previous_target_;  // for the selector's commitment
};

}  // namespace wildos_octomap
