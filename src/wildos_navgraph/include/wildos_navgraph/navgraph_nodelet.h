// NavGraphNodelet: stage 1 of WildOS. Turns each local traversability map into
// an update of the navigation graph (wildos::NavGraph) and publishes the graph
// and its rviz markers. Bad input is logged once (throttled) and skipped; the
// graph built so far is kept. The graph is saved to ~graph_file every
// ~autosave_period seconds and at shutdown, so that a crash loses at most that.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <wildos_msgs/SaveNavGraph.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/util/stamp_order.h"
#include "wildos_navgraph/graph_file_policy.h"
#include "wildos_navgraph/graph_markers.h"
#include "wildos_navgraph/save_failure_log.h"

namespace wildos_navgraph {

class NavGraphNodelet : public nodelet::Nodelet {
 public:
  ~NavGraphNodelet() override;
  void onInit() override;

 private:
  void onLocalMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  // Returns false (after logging why) when the map must be skipped.
  bool acceptable(const nav_msgs::OccupancyGrid& msg);
  void waitForTransform(const std::string& frame, const ros::Time& stamp);
  Eigen::Vector2d robotPosition(const ros::Time& stamp, const Eigen::Vector2d& fallback);
  void publish(const std_msgs::Header& header, const Eigen::Vector2d& robot);
  void publishMarkers();
  void onMarkerTimer(const ros::WallTimerEvent&);
  bool onSave(wildos_msgs::SaveNavGraph::Request& req, wildos_msgs::SaveNavGraph::Response& res);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void loadGraphFile(bool load_graph);
  // Writes the graph to `path` (already allowed by policy_); false with the reason.
  // `what` names the save in the log (autosave, save_graph).
  bool saveTo(const std::string& path, const char* what, std::string& message);
  // The graph file's folder, made at the first start (a robot's fresh data folder).
  void createGraphFolder();
  void onAutosaveTimer(const ros::WallTimerEvent&);
  void autosave(const char* when);

  wildos::NavGraphParams params_;
  std::unique_ptr<wildos::NavGraph> graph_;
  std::mutex mutex_;  // the graph: map callbacks and services run on different threads
  std::mutex save_mutex_;  // one writer of a graph file at a time (written outside mutex_)
  std::atomic<uint64_t> changes_{0};  // graph updates and resets so far
  std::atomic<uint64_t> saved_changes_{0};  // changes_ at the last save to ~graph_file
  static constexpr double kSaveFailureRepeat = 60.0;  // [s] a lasting save failure is logged again
  SaveFailureLog save_log_{kSaveFailureRepeat};  // guarded by save_mutex_

  std::string fixed_frame_, robot_frame_, graph_file_;
  std::unique_ptr<GraphFilePolicy> policy_;
  bool autosave_ = false;  // to ~graph_file: periodically and at shutdown
  ros::WallTimer autosave_timer_;
  double tf_timeout_ = 0.2;
  double max_stamp_ahead_ = 60.0;  // [s] maps stamped further ahead of the clock are refused
  double expected_resolution_ = 0.0;  // 0: taken from the first map
  wildos::StampOrder map_order_;  // the local maps' stamps: stale ones skipped, clock jumps followed
  ros::WallDuration marker_period_;
  ros::WallTime last_marker_time_;
  ros::WallTimer marker_timer_;
  bool markers_pending_ = false;
  std_msgs::Header last_header_;
  Eigen::Vector2d last_robot_ = Eigen::Vector2d::Zero();
  GraphMarkerOptions marker_options_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber map_sub_;
  ros::Publisher graph_pub_, marker_pub_, update_time_pub_, memory_pub_;
  ros::Publisher working_memory_pub_, compute_time_pub_;
  ros::ServiceServer save_srv_, reset_srv_;
};

}  // namespace wildos_navgraph
