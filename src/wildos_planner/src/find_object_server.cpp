#include "wildos_planner/find_object_server.h"

#include <cmath>

#include <boost/make_shared.hpp>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>

namespace wildos_planner {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period
using Result = wildos_msgs::FindObjectResult;
using Feedback = wildos_msgs::FindObjectFeedback;

uint8_t resultOutcome(wildos::SearchOutcome o) {
  switch (o) {
    case wildos::SearchOutcome::kReached: return Result::REACHED;
    case wildos::SearchOutcome::kNotFound: return Result::NOT_FOUND;
    case wildos::SearchOutcome::kTimeLimit: return Result::TIME_LIMIT;
    case wildos::SearchOutcome::kStuck: return Result::STUCK;
    default: return Result::ABORTED;
  }
}

uint8_t feedbackPhase(wildos::SearchPhase p) {
  switch (p) {
    case wildos::SearchPhase::kApproachingEstimate: return Feedback::APPROACHING_ESTIMATE;
    case wildos::SearchPhase::kApproachingLidarFix: return Feedback::APPROACHING_LIDAR_FIX;
    case wildos::SearchPhase::kSearchingAroundG0: return Feedback::SEARCHING_AROUND_G0;
    default: return Feedback::EXPLORING;
  }
}

}  // namespace

void FindObjectServer::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  pnh.param<std::string>("fixed_frame", fixed_frame_, "map");
  pnh.param<std::string>("robot_frame", robot_frame_, "base_link");
  pnh.param<std::string>("planner_reset_service", planner_reset_, "planner/reset");
  pnh.param<std::string>("triangulation_reset_service", triangulation_reset_, "triangulation/reset");
  pnh.param("transform_timeout", transform_timeout_, transform_timeout_);
  std::string hold_topic;
  pnh.param<std::string>("planner_hold_topic", hold_topic, "planner/hold");
  double feedback_rate = 2.0;
  pnh.param("feedback_rate", feedback_rate, feedback_rate);
  if (!std::isfinite(feedback_rate) || feedback_rate < 1.0) {
    NODELET_ERROR("~feedback_rate %.2f Hz is below 1 Hz or not finite; 2 Hz", feedback_rate);
    feedback_rate = 2.0;
  }
  wildos::SearchSupervisorParams p;
  pnh.param("reach_distance", p.reach_distance, p.reach_distance);
  pnh.param("stuck_timeout", p.stuck_timeout, p.stuck_timeout);
  pnh.param("stuck_distance", p.stuck_distance, p.stuck_distance);
  pnh.param("not_found_timeout", p.not_found_timeout, p.not_found_timeout);
  pnh.param("planner_timeout", p.planner_timeout, p.planner_timeout);
  try {
    supervisor_.emplace(p);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("%s; the search supervisor runs with its defaults", e.what());
    supervisor_.emplace();
  }

  tf_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
  query_pub_ = nh.advertise<std_msgs::String>("query", 1, true);
  prior_pub_ = nh.advertise<geometry_msgs::PoseStamped>("prior_goal", 1, true);
  hold_pub_ = nh.advertise<std_msgs::Bool>(hold_topic, 1, true);
  // Every callback uses the server: it exists before the first subscription, and the
  // callbacks that come while this runs (the latched planner_status, on another of the
  // manager's threads) wait for it. The fuzzer caught a status read from an empty server.
  std::lock_guard<std::mutex> lock(mutex_);
  server_.emplace(nh, "find_object", false);
  server_->registerGoalCallback([this] { onGoal(); });
  server_->registerPreemptCallback([this] { onPreempt(); });
  server_->start();
  status_sub_ = nh.subscribe("planner_status", 10, &FindObjectServer::onPlannerStatus, this);
  decision_sub_ = nh.subscribe("planning_decision", 10, &FindObjectServer::onDecision, this);
  estimate_sub_ = nh.subscribe("goal_estimate", 1, &FindObjectServer::onEstimate, this);
  source_sub_ = nh.subscribe("goal_estimate/source", 1, &FindObjectServer::onEstimateSource, this);
  spread_sub_ = nh.subscribe("goal_estimate/spread", 1, &FindObjectServer::onEstimateSpread, this);
  timer_ = nh.createSteadyTimer(ros::WallDuration(1.0 / feedback_rate), &FindObjectServer::onTimer, this);
  NODELET_INFO("FindObject action on '%s' (reach %.1f m, stuck after %.0f s without %.1f m), feedback at %.1f Hz",
               nh.resolveName("find_object").c_str(), p.reach_distance, p.stuck_timeout, p.stuck_distance,
               feedback_rate);
}

bool FindObjectServer::priorInFixedFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out,
                                         std::string* error) {
  const Eigen::Vector3d p(in.pose.position.x, in.pose.position.y, in.pose.position.z);
  if (!p.allFinite()) {
    *error = "the prior goal is not finite";
    return false;
  }
  geometry_msgs::TransformStamped t;
  try {
    // At its stamp, or the latest transform for an unstamped goal (a fixed frame's g0).
    t = tf_->lookupTransform(fixed_frame_, in.header.frame_id, in.header.stamp,
                             ros::Duration(transform_timeout_));
  } catch (const tf2::TransformException& e) {
    try {
      t = tf_->lookupTransform(fixed_frame_, in.header.frame_id, ros::Time(0), ros::Duration(transform_timeout_));
    } catch (const tf2::TransformException& e2) {
      *error = "cannot transform the prior goal from '" + in.header.frame_id + "' into '" + fixed_frame_ +
               "': " + e2.what();
      return false;
    }
  }
  const Eigen::Vector3d q = tf2::transformToEigen(t) * p;
  out.header.frame_id = fixed_frame_;
  out.header.stamp = in.header.stamp;
  out.pose.position.x = q.x();
  out.pose.position.y = q.y();
  out.pose.position.z = q.z();
  out.pose.orientation.w = 1.0;  // the planner reads g0's position only
  return true;
}

void FindObjectServer::callReset(const std::string& service) {
  if (service.empty()) return;
  std_srvs::Empty call;
  // Absent (a stack without triangulation): nothing to forget there.
  if (!ros::service::exists(getNodeHandle().resolveName(service), false) ||
      !ros::service::call(getNodeHandle().resolveName(service), call))
    NODELET_WARN("FindObject: could not call '%s'; what it remembers of the last search stays",
                 getNodeHandle().resolveName(service).c_str());
}

void FindObjectServer::hold(bool on) {
  std_msgs::Bool b;
  b.data = on;
  hold_pub_.publish(b);
}

void FindObjectServer::onGoal() {
  std::lock_guard<std::mutex> lock(mutex_);
  // The running goal, if any, was preempted in onPreempt (called first by actionlib).
  const wildos_msgs::FindObjectGoalConstPtr goal = server_->acceptNewGoal();
  if (!goal) return;
  const std::string& query = goal->query;
  if (query.empty() || !std::isfinite(goal->reach_distance) || !std::isfinite(goal->time_limit)) {
    NODELET_ERROR("FindObject goal refused: %s", query.empty() ? "empty query" : "reach_distance or time_limit not finite");
    hold(true);
    server_->setAborted(result(Result::ABORTED, query.empty() ? "empty query" : "reach_distance or time_limit not finite"));
    return;
  }
  geometry_msgs::PoseStamped g0;
  const bool has_prior = !goal->prior_goal.header.frame_id.empty();
  if (has_prior) {
    std::string error;
    if (!priorInFixedFrame(goal->prior_goal, g0, &error)) {
      NODELET_ERROR("FindObject goal refused: %s", error.c_str());
      hold(true);
      server_->setAborted(result(Result::ABORTED, error));
      return;
    }
  }
  std_msgs::String q;
  q.data = query;
  query_pub_.publish(q);
  // Forget the last search (its estimate, given-up goals, blacklist); the graph stays.
  callReset(triangulation_reset_);
  callReset(planner_reset_);
  estimate_.reset();
  decision_.reset();
  planner_status_.clear();
  if (has_prior) prior_pub_.publish(g0);
  hold(false);
  start_ = ros::Time::now();
  supervisor_->start(start_.toSec(), goal->reach_distance, goal->time_limit);
  if (has_prior)
    NODELET_INFO("FindObject: '%s', g0 (%.1f, %.1f) in '%s', reach %.1f m, time limit %s", query.c_str(),
                 g0.pose.position.x, g0.pose.position.y, fixed_frame_.c_str(), supervisor_->reachDistance(),
                 goal->time_limit > 0.0 ? (std::to_string(int(goal->time_limit)) + " s").c_str() : "none");
  else
    NODELET_INFO("FindObject: '%s' without g0 (the planner keeps its last one, if any), reach %.1f m",
                 query.c_str(), supervisor_->reachDistance());
}

void FindObjectServer::onPreempt() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!server_->isActive()) return;
  const bool replaced = server_->isNewGoalAvailable();
  const std::string reason = replaced ? "replaced by a new goal" : "cancelled";
  updateRobot();
  supervisor_->stop();
  if (!replaced) hold(true);  // a new goal follows at once: no stop in between
  NODELET_INFO("FindObject: %s", reason.c_str());
  server_->setPreempted(result(Result::PREEMPTED, reason), reason);
}

void FindObjectServer::onTimer(const ros::SteadyTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!server_->isActive()) return;
  updateRobot();
  evaluate();
  if (server_->isActive()) publishFeedback();
}

void FindObjectServer::onPlannerStatus(const wildos_msgs::PlannerStatus::ConstPtr& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  wildos::PlannerReport r;
  r.stamp = status->header.stamp.toSec();
  r.status = status->status;
  r.goal_source = status->goal_source;
  r.goal = Eigen::Vector2d(status->goal.x, status->goal.y);
  if (!r.goal.allFinite()) {
    NODELET_WARN_THROTTLE(kThrottle, "FindObject: planner status with a non-finite goal; skipping it");
    return;
  }
  if (server_->isActive() && r.stamp < start_.toSec()) return;  // planned for the goal before
  planner_status_ = r.status;
  supervisor_->onPlanner(r);
  if (!server_->isActive()) return;
  updateRobot();  // a verdict per planning cycle, not only per timer tick
  evaluate();
}

void FindObjectServer::onDecision(const wildos_msgs::PlanningDecision::ConstPtr& decision) {
  std::lock_guard<std::mutex> lock(mutex_);
  decision_ = *decision;
}

void FindObjectServer::onEstimate(const geometry_msgs::PoseStamped::ConstPtr& estimate) {
  const auto& p = estimate->pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    NODELET_WARN_THROTTLE(kThrottle, "FindObject: goal estimate is not finite; skipping it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  estimate_ = *estimate;
}

void FindObjectServer::onEstimateSource(const std_msgs::String::ConstPtr& source) {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_->onEstimateSource(source->data);
  if (source->data == "none") estimate_.reset();
}

void FindObjectServer::onEstimateSpread(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& spread) {
  const double v = spread->pose.covariance[0] + spread->pose.covariance[7];  // var x + var y
  if (!std::isfinite(v) || v < 0.0) {
    NODELET_WARN_THROTTLE(kThrottle, "FindObject: goal estimate spread is not a variance; skipping it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  estimate_spread_ = std::sqrt(v);
}

void FindObjectServer::updateRobot() {
  geometry_msgs::TransformStamped t;
  try {
    t = tf_->lookupTransform(fixed_frame_, robot_frame_, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(kThrottle, "FindObject: no robot pose (%s)", e.what());
    return;
  }
  geometry_msgs::PoseStamped pose;
  pose.header = t.header;
  pose.pose.position.x = t.transform.translation.x;
  pose.pose.position.y = t.transform.translation.y;
  pose.pose.position.z = t.transform.translation.z;
  pose.pose.orientation = t.transform.rotation;
  if (supervisor_->onRobot(t.header.stamp.toSec(), {pose.pose.position.x, pose.pose.position.y}))
    robot_pose_ = pose;
}

void FindObjectServer::evaluate() {
  const wildos::SearchOutcome o = supervisor_->update(ros::Time::now().toSec());
  if (o == wildos::SearchOutcome::kRunning) return;
  hold(true);  // the search is over: the robot stops where it is
  const Result r = result(resultOutcome(o), supervisor_->reason());
  NODELET_INFO("FindObject: %s: %s", wildos::toString(o), r.reason.c_str());
  if (o == wildos::SearchOutcome::kReached)
    server_->setSucceeded(r, r.reason);
  else
    server_->setAborted(r, r.reason);
}

void FindObjectServer::publishFeedback() {
  Feedback f;
  f.phase = feedbackPhase(supervisor_->phase());
  if (const auto& p = supervisor_->planner()) {
    f.goal_source = p->goal_source;
    f.goal.x = p->goal.x();
    f.goal.y = p->goal.y();
  }
  f.planner_status = planner_status_;
  f.has_estimate = estimate_.has_value();
  if (estimate_) {
    f.estimate = *estimate_;
    f.estimate_spread = estimate_spread_;
  }
  const ros::Time now = ros::Time::now();
  f.distance_travelled = supervisor_->distanceTravelled();
  f.elapsed = supervisor_->elapsed(now.toSec());
  if (decision_ && decision_->has_chosen) {
    f.has_frontier = true;
    f.frontier = decision_->chosen.id;
    f.frontier_position = decision_->chosen.position;
  }
  server_->publishFeedback(f);
}

Result FindObjectServer::result(uint8_t outcome, const std::string& reason) const {
  Result r;
  r.outcome = outcome;
  r.reason = reason;
  if (robot_pose_) r.final_pose = *robot_pose_;
  r.path_length = supervisor_->distanceTravelled();
  r.has_estimate = estimate_.has_value();
  if (estimate_) {
    r.estimate = *estimate_;
    r.estimate_spread = estimate_spread_;
  }
  return r;
}

}  // namespace wildos_planner

PLUGINLIB_EXPORT_CLASS(wildos_planner::FindObjectServer, nodelet::Nodelet)
