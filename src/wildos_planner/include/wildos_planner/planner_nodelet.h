// PlannerNodelet: stage 5 of WildOS. Plans over the navigation graph with the
// GlobalPlanner plugin named by ~planner_plugin, toward the goal estimate when
// there is one and the prior goal g0 otherwise, and publishes the global path,
// the local goal (for any local planner: the move_base_simple/goal convention),
// its status and rviz markers. Frontiers the robot makes no progress toward are
// blacklisted after a timeout. With ~prior_goal_search, a g0 reached (or out of
// reach) without a goal estimate starts a search on rings around it.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/ScoredNavGraph.h>

#include "wildos_core/planning/prior_goal_search.h"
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
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void plan(const wildos_msgs::NavGraph& graph,
            const std::vector<wildos_msgs::FrontierNodeScores>& scores, int n_bins);
  PlannerStatus solve(const PlanningProblem& problem, double max_time);
  // Where to drive without an estimate: the search's waypoint while it runs, else g0.
  Eigen::Vector2d priorGoalOrWaypoint(const Eigen::Vector2d& robot, double t);
  // After planning toward g0 or a waypoint: starts the search when g0 is reached or
  // out of reach, gives up a waypoint that cannot be planned to, and plans again.
  PlannerStatus searchAroundPriorGoal(PlanningProblem& problem, PlannerStatus result, double t);
  void updateBlacklist(const PlannerData& data, const Eigen::Vector2d& robot, const ros::Time& now);
  void publishMarkers(const std_msgs::Header& header, const PlannerData& data, const Eigen::Vector2d& goal);
  void publish(wildos_msgs::PlannerStatus status, const geometry_msgs::PoseStamped& local_goal);

  pluginlib::ClassLoader<GlobalPlanner> loader_;
  boost::shared_ptr<GlobalPlanner> planner_;
  std::string planner_name_, fixed_frame_;
  double max_planning_time_ = 0.5;
  double progress_timeout_ = 20.0, progress_distance_ = 1.0, blacklist_radius_ = 5.0;
  double max_goal_distance_ = 10000.0;  // [m] farther goals are refused as a frame or unit error
  bool search_enabled_ = false;
  std::optional<wildos::PriorGoalSearch> search_;
  bool search_ended_ = false;  // its end has been logged

  std::mutex mutex_;
  std::optional<Eigen::Vector2d> prior_goal_, goal_estimate_;
  // Where and when the robot last made progress, for blacklisting.
  Eigen::Vector2d progress_position_ = Eigen::Vector2d::Zero();
  ros::Time progress_time_;
  std::set<wildos::NodeId> blacklist_;
  std::vector<Eigen::Vector2d> blacklisted_regions_;

  ros::Subscriber graph_sub_, prior_sub_, estimate_sub_, estimate_source_sub_;
  ros::Publisher path_pub_, local_goal_pub_, status_pub_, marker_pub_;
  ros::ServiceServer reset_srv_;
};

}  // namespace wildos_planner
