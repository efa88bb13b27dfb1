// FindObjectServer: the FindObject action (wildos_msgs/FindObject.action) on 'find_object',
// for a robot integrator, in the planner's manager. It drives the stack through what the
// stack already reads and says, as an operator would:
//  - a goal: the query on 'query' (latched), the triangulation's and the planner's ~reset
//    (the graph is kept), g0 on 'prior_goal' (transformed into the fixed frame), and the
//    planner's ~hold released;
//  - while it runs: feedback at ~feedback_rate from planner_status, planning_decision,
//    goal_estimate (and its source and spread) and TF (the robot's pose); the verdict is
//    wildos::SearchSupervisor's;
//  - the end (reached, not found, time limit, stuck, aborted) or a cancel: the planner holds
//    (~hold: its local goal is the robot's own pose, so any local planner stops; the stack
//    owns no cmd_vel). A new goal replaces the running one (preempted, no hold between).
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <wildos_msgs/FindObjectAction.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/PlanningDecision.h>

#include "wildos_core/planning/search_supervisor.h"

namespace wildos_planner {

class FindObjectServer : public nodelet::Nodelet {
 public:
  void onInit() override;

 private:
  using Server = actionlib::SimpleActionServer<wildos_msgs::FindObjectAction>;

  void onGoal();
  void onPreempt();
  void onTimer(const ros::SteadyTimerEvent&);
  void onPlannerStatus(const wildos_msgs::PlannerStatus::ConstPtr& status);
  void onDecision(const wildos_msgs::PlanningDecision::ConstPtr& decision);
  void onEstimate(const geometry_msgs::PoseStamped::ConstPtr& estimate);
  void onEstimateSource(const std_msgs::String::ConstPtr& source);
  void onEstimateSpread(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& spread);

  // The goal's g0 in the fixed frame; false (why in *error) when TF cannot say.
  bool priorInFixedFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out, std::string* error);
  void updateRobot();  // the robot's pose from TF into the supervisor
  void evaluate();     // the supervisor's verdict: ends the goal when there is one
  void publishFeedback();
  wildos_msgs::FindObjectResult result(uint8_t outcome, const std::string& reason) const;
  void hold(bool on);
  void callReset(const std::string& service);

  std::mutex mutex_;
  std::optional<Server> server_;
  std::optional<wildos::SearchSupervisor> supervisor_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::string fixed_frame_, robot_frame_, planner_reset_, triangulation_reset_;
  double transform_timeout_ = 0.5;  // [s] to wait for g0's transform

  ros::Time start_;
  std::optional<geometry_msgs::PoseStamped> robot_pose_;
  std::optional<geometry_msgs::PoseStamped> estimate_;
  double estimate_spread_ = 0.0;
  std::optional<wildos_msgs::PlanningDecision> decision_;
  std::string planner_status_;

  ros::Publisher query_pub_, prior_pub_, hold_pub_;
  ros::Subscriber status_sub_, decision_sub_, estimate_sub_, source_sub_, spread_sub_;
  ros::SteadyTimer timer_;
};

}  // namespace wildos_planner
