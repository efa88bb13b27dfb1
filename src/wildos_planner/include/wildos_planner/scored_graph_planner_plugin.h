// ScoredGraphPlannerPlugin: WildOS's planner (paper Sec. IV-F, Algorithm 9) as a
// GlobalPlanner plugin over wildos::ScoredGraphPlanner. With constant_z = 2 it
// is the Vanilla GraphNav baseline (a parameter, not a copy).
#pragma once

#include <optional>

#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_planner/global_planner.h"

namespace wildos_planner {

class ScoredGraphPlannerPlugin : public GlobalPlanner {
 public:
  void initialize(const std::string& name, const ros::NodeHandle& private_nh) override;
  void setProblem(const PlanningProblem& problem) override;
  void setProblem(PlanningProblem&& problem) override;
  PlannerStatus solve(const TerminationCondition& done) override;
  const std::vector<Eigen::Vector2d>& solutionPath() const override { return result_.path; }
  Eigen::Vector2d localGoal() const override { return result_.local_goal; }
  PlannerData plannerData() const override;
  std::optional<wildos::PlannerTuning> tuning() const override;
  void tune(const wildos::PlannerTuning& tuning) override;
  void clear() override;

  // For tests and tools that have no ROS parameters.
  void configure(const wildos::ScoredGraphPlannerParams& params);

 private:
  std::optional<wildos::ScoredGraphPlanner> planner_;
  PlanningProblem problem_;
  wildos::PlanResult result_;
};

}  // namespace wildos_planner
