// PlannerNodelet: stage 5 of WildOS. Plans over the navigation graph with the
// GlobalPlanner plugin named by ~planner_plugin, toward the goal estimate when
// there is one and the prior goal g0 otherwise, and publishes the global path,
// the local goal (for any local planner: the move_base_simple/goal convention),
// its status, the decision it took (PlanningDecision, and a line of ~decision_log) and
// rviz markers. Frontiers the robot makes no progress toward are blacklisted after a
// timeout. Which goal it plans to, and when a goal is given up, is the GoalSupervisor's
// call: a goal estimate it cannot reach or stands at without success is given up, and
// a g0 reached without the object starts an exploration of the frontiers around it.
#pragma once

#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/ScoredNavGraph.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/planning/decision_trace.h"
#include "wildos_core/planning/goal_supervisor.h"
#include "wildos_core/planning/visual_cost_layer.h"
#include "wildos_planner/PlannerConfig.h"
#include "wildos_planner/global_planner.h"

namespace wildos_planner {

class PlannerNodelet : public nodelet::Nodelet {
 public:
  PlannerNodelet();
  ~PlannerNodelet() override;
  void onInit() override;

 private:
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& graph);
  void onScoredGraph(const wildos_msgs::ScoredNavGraph::ConstPtr& scored);
  void onPriorGoal(const geometry_msgs::PoseStamped::ConstPtr& goal);
  void onGoalEstimate(const geometry_msgs::PoseStamped::ConstPtr& goal);
  // "none" (the triangulation reset, e.g. its goal was not the object): back to g0.
  void onGoalEstimateSource(const std_msgs::String::ConstPtr& source);
  // Long-range visual traversability: T_vis of every camera into the visual layer.
  void onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& msg);
  // The LiDAR's local map into the same layer: obstacles it saw stay in d~.
  void onLocalMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void publishVisualLayer(const std_msgs::Header& header);
  // The layer as a PGM (255 blocked, 0-200 evidence, 128 unknown) with its origin in a
  // comment, every 5 s of graph time, for ./wildos explain.
  void writeVisualSnapshot(const ros::Time& stamp);
  // Why the triangulation's goal is the goal: the cause of a goal switch in the trace.
  void onGoalEstimateEvidence(const std_msgs::String::ConstPtr& evidence);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  // Live tuning: validated, applied from the next plan, or refused with the values in
  // force sent back (config is what the server publishes).
  void startReconfigure(ros::NodeHandle& pnh);
  void onReconfigure(PlannerConfig& config, uint32_t level);
  // ~hold true (the FindObject server, on cancel): plan nothing, the local goal is the
  // robot's own pose and the path empty, status "holding", until ~hold false.
  void onHold(const std_msgs::Bool::ConstPtr& hold);
  void plan(const wildos_msgs::NavGraph& graph,
            const std::vector<wildos_msgs::FrontierNodeScores>& scores, int n_bins);
  // Takes the problem over (its graph goes to the planner, not copied).
  PlannerStatus solve(PlanningProblem&& problem, double max_time);
  // The frontier nodes blacklisted now (none while the robot makes progress).
  std::vector<wildos::NodeId> updateBlacklist(const PlannerData& data, const Eigen::Vector2d& robot,
                                             const ros::Time& now);
  void recordDecision(wildos::DecisionRecord& record, const PlannerData& data,
                      const std_msgs::Header& header);
  void publishMarkers(const std_msgs::Header& header, const PlannerData& data,
                      const Eigen::Vector2d& goal, const wildos::DecisionRecord& decision);
  void publish(wildos_msgs::PlannerStatus status, const geometry_msgs::PoseStamped& local_goal);

  pluginlib::ClassLoader<GlobalPlanner> loader_;
  boost::shared_ptr<GlobalPlanner> planner_;
  std::string planner_name_, fixed_frame_;
  double max_planning_time_ = 0.5;
  double progress_timeout_ = 20.0, progress_distance_ = 1.0, blacklist_radius_ = 5.0;
  double max_goal_distance_ = 10000.0;  // [m] farther goals are refused as a frame or unit error

  std::mutex mutex_;
  std::optional<wildos::GoalSupervisor> goals_;
  std::string estimate_source_ = "triangulation";  // of the next goal estimate
  std::string goal_event_;                          // why the goal changed since the last plan
  std::string estimate_evidence_;                   // the triangulation's word on its goal
  // Where and when the robot last made progress, for blacklisting.
  Eigen::Vector2d progress_position_ = Eigen::Vector2d::Zero();
  ros::Time progress_time_;
  std::set<wildos::NodeId> blacklist_;
  std::vector<Eigen::Vector2d> blacklisted_regions_;
  wildos::DecisionTrace trace_;
  std::optional<wildos::VisualCostLayer> visual_layer_;  // ~visual_layer
  double ground_height_ = 0.0;   // [m] the robot's base in the fixed frame (the last graph's)
  bool have_ground_ = false;
  ros::Time visual_published_, visual_written_;
  std::string visual_snapshot_;  // ~visual_snapshot: the PGM file (empty: none)
  float obstacle_threshold_ = 0.5f;  // ~obstacle_threshold, as the navigation graph reads the map
  double tf_timeout_ = 0.2;          // [s] wall time to wait for the local map's transform
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;  // with ~visual_lidar only
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::ofstream decision_log_;  // decisions.jsonl, when ~decision_log names a file

  ros::Subscriber vision_sub_, local_map_sub_;
  ros::Subscriber graph_sub_, prior_sub_, estimate_sub_, estimate_source_sub_, estimate_evidence_sub_;
  ros::Publisher path_pub_, local_goal_pub_, status_pub_, marker_pub_, decision_pub_, given_up_pub_,
      visual_pub_;
  ros::Publisher compute_time_pub_;  // wildos_msgs/ComputeTime per graph planned on
  ros::ServiceServer reset_srv_;

  // dynamic_reconfigure (Planner.cfg): its own lock, taken before mutex_, never after.
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<PlannerConfig>> reconfigure_;
  wildos::PlannerTuning tuning_;  // the values in force (guarded by mutex_)
  ros::Subscriber hold_sub_;  // PlannerStatus.status "holding" while hold_
  bool hold_ = false;
};

}  // namespace wildos_planner
