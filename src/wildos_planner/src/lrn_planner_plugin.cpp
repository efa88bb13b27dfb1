#include "wildos_planner/lrn_planner_plugin.h"

#include <cmath>

#include <pluginlib/class_list_macros.hpp>

namespace wildos_planner {

void LrnPlannerPlugin::initialize(const std::string&, const ros::NodeHandle& private_nh) {
  wildos::LrnParams p;
  private_nh.param("lrn_bins", p.n_bins, p.n_bins);
  private_nh.param("frontier_threshold", p.frontier_threshold, p.frontier_threshold);
  private_nh.param("opening_kernel", p.opening_kernel, p.opening_kernel);
  private_nh.param("projection_distance", p.projection_distance, p.projection_distance);
  private_nh.param("uniform_blend", p.uniform_blend, p.uniform_blend);
  private_nh.param("ema_alpha", p.ema_alpha, p.ema_alpha);
  private_nh.param("goal_sigma_deg", p.goal_sigma_deg, p.goal_sigma_deg);
  private_nh.param("previous_sigma_deg", p.previous_sigma_deg, p.previous_sigma_deg);
  private_nh.param("d_local", p.d_local, p.d_local);
  private_nh.param("lrn_goal_radius", p.goal_radius, p.goal_radius);
  private_nh.param("d_reach", d_reach_, d_reach_);
  selector_.emplace(p);  // throws std::invalid_argument: the nodelet reports it
  // The vision maps live beside the planner's other inputs, in its parent namespace.
  ros::NodeHandle nh(ros::names::parentNamespace(private_nh.getNamespace()));
  vision_sub_ = nh.subscribe("vision_maps", 1, &LrnPlannerPlugin::onVisionMaps, this);
}

void LrnPlannerPlugin::onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& maps) {
  std::vector<wildos::LrnCameraView> views;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  for (const wildos_msgs::CameraVisionMaps& c : maps->cameras) {
    const sensor_msgs::Image& f = c.frontiers;
    if (f.encoding != "32FC1" || f.width == 0 || f.step != f.width * sizeof(float) ||
        f.data.size() != static_cast<size_t>(f.step) * f.height) {
      ROS_ERROR_THROTTLE(5.0, "LRN: a frontier map is not a dense 32FC1 image (encoding '%s', "
                         "%ux%u); skipping that camera", f.encoding.c_str(), f.width, f.height);
      continue;
    }
    wildos::LrnCameraView v;
    v.frontiers = reinterpret_cast<const float*>(f.data.data());
    v.width = static_cast<int>(f.width);
    v.height = static_cast<int>(f.height);
    v.fx = c.camera_info.K[0];
    v.fy = c.camera_info.K[4];
    v.cx = c.camera_info.K[2];
    v.cy = c.camera_info.K[5];
    const auto& q = c.camera_pose.orientation;
    const auto& t = c.camera_pose.position;
    v.world_from_optical = Eigen::Translation3d(t.x, t.y, t.z) *
                           Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
    robot += Eigen::Vector2d(t.x, t.y);
    views.push_back(v);
  }
  if (views.empty()) return;
  robot /= static_cast<double>(views.size());  // the cameras sit around the robot's centre
  std::lock_guard<std::mutex> lock(mutex_);
  if (selector_) selector_->observe(views, robot);
}

void LrnPlannerPlugin::setProblem(const PlanningProblem& problem) { problem_ = problem; }
void LrnPlannerPlugin::setProblem(PlanningProblem&& problem) { problem_ = std::move(problem); }

PlannerStatus LrnPlannerPlugin::solve(const TerminationCondition& done) {
  std::lock_guard<std::mutex> lock(mutex_);
  path_.clear();
  local_goal_ = problem_.robot;
  if (!selector_ || !problem_.goal.allFinite() || !problem_.robot.allFinite())
    return PlannerStatus::kInvalidProblem;
  if (done && done()) return PlannerStatus::kTimeout;
  if ((problem_.goal - problem_.robot).norm() <= d_reach_) return PlannerStatus::kGoalReached;
  local_goal_ = selector_->chooseGoal(problem_.robot, problem_.goal);
  path_ = {problem_.robot, local_goal_};
  return local_goal_ == problem_.goal ? PlannerStatus::kExactSolution
                                      : PlannerStatus::kApproximateSolution;
}

PlannerData LrnPlannerPlugin::plannerData() const {
  PlannerData data;  // no graph, no frontier nodes: only the heading goal
  data.cost = (local_goal_ - problem_.robot).norm();
  return data;
}

}  // namespace wildos_planner

PLUGINLIB_EXPORT_CLASS(wildos_planner::LrnPlannerPlugin, wildos_planner::GlobalPlanner)
