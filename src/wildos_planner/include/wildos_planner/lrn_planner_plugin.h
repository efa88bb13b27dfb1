// LrnPlannerPlugin: the LRN baseline (paper Sec. V, as the WildOS authors
// re-implemented it; wildos::LrnHeadingSelector) as a GlobalPlanner plugin. It
// ignores the graph: it listens to the vision maps itself, keeps a filtered
// histogram of frontier headings and sends a goal d_local ahead along the best
// heading, or the goal itself when it is within goal_radius.
#pragma once

#include <mutex>
#include <optional>

#include <ros/ros.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/lrn/lrn_heading_selector.h"
#include "wildos_planner/global_planner.h"

namespace wildos_planner {

class LrnPlannerPlugin : public GlobalPlanner {
 public:
  void initialize(const std::string& name, const ros::NodeHandle& private_nh) override;
  void setProblem(const PlanningProblem& problem) override;
  void setProblem(PlanningProblem&& problem) override;
  PlannerStatus solve(const TerminationCondition& done) override;
  const std::vector<Eigen::Vector2d>& solutionPath() const override { return path_; }
  Eigen::Vector2d localGoal() const override { return local_goal_; }
  PlannerData plannerData() const override;

  // One instant's vision maps (the subscriber's callback; public for tests).
  void onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& maps);

 private:
  std::mutex mutex_;
  std::optional<wildos::LrnHeadingSelector> selector_;
  double d_reach_ = 0.5;
  PlanningProblem problem_;
  std::vector<Eigen::Vector2d> path_;
  Eigen::Vector2d local_goal_ = Eigen::Vector2d::Zero();
  ros::Subscriber vision_sub_;
};

}  // namespace wildos_planner
