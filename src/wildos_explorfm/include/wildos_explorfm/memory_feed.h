// The ExploRFM nodelet's visual memory (wildos_core/memory): every camera's F_lang goes
// into it on the graph node nearest the robot (nav_graph's nearest_node_id), and a new
// query is answered from it at once: the rays of the best confident candidate go out on
// memory/views for the triangulation, which publishes the goal (source "memory").
// Loaded from ~memory_file at start when it exists, saved there periodically and at exit.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ros/ros.h>
#include <wildos_msgs/NavGraph.h>

#include "wildos_core/log_throttle.h"
#include "wildos_core/memory/retrospective_query.h"
#include "wildos_core/memory/visual_memory.h"
#include "wildos_explorfm/explorfm.h"

namespace wildos_explorfm {

class MemoryFeed {
 public:
  // Reads ~memory/* (enabled, entries_per_view, cluster_cosine, max_entries_per_node,
  // bytes_per_node, max_total_bytes, file, autosave_period, camera_height, min_views,
  // min_baseline) and the triangulation's ray parameters' defaults.
  MemoryFeed(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& fixed_frame);
  ~MemoryFeed();
  bool enabled() const { return static_cast<bool>(memory_); }

  // One camera of a processed set. Bad features are refused with one throttled line.
  void add(double stamp, const FeatureMap& feats, const Eigen::Matrix3d& K, int image_width, int image_height,
           const Eigen::Isometry3d& T_world_optical);
  // Answers a new query (its embedding, S_vis's tau_sim); publishes the best confident
  // candidate's rays. Logs what the memory holds for it either way.
  void answer(const std::string& query, const std::vector<float>& q_goal, float tau_sim, const ros::Time& stamp);
  void save();

 private:
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& graph);

  std::mutex mutex_;
  std::unique_ptr<wildos::VisualMemory> memory_;
  wildos::RetrospectiveQueryParams query_params_;
  std::optional<uint32_t> node_;
  std::string fixed_frame_, file_;
  double camera_height_ = 0.7;
  wildos::LogThrottle throttle_{5.0};
  ros::Subscriber graph_sub_;
  ros::Publisher views_pub_, bytes_pub_;
  ros::WallTimer autosave_;
};

}  // namespace wildos_explorfm
