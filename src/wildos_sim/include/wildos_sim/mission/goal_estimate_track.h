// GoalEstimateTrack: how the goal triangulation's estimates (paper Sec. IV-D) closed in
// on the true object over a mission, for results.json and the mission picture: the first
// estimate (its error, and the robot's range to the object when it came), the latest
// estimate when the robot first came within near_range of the object (50 m, the LiDAR's
// range: farther away only the cameras can place it), the last estimate, and the
// time the planner's goal switched from g0 to an estimate. Errors and ranges are planar
// (the planner plans in x, y) and measured to the object's centre. ROS-free: the
// simulator node feeds it in simulated time.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

class GoalEstimateTrack {
 public:
  struct Estimate {
    double time_s = 0.0;
    Vec2 position = Vec2::Zero();
    double error_m = 0.0;  // |position - object|
    double range_m = 0.0;  // |robot - object| when the estimate came
  };

  explicit GoalEstimateTrack(const Vec2& object, double near_range = 50.0);

  // The robot at time t; call it every step: the first call within near_range fixes the
  // "within near_range" moment and the estimate it is judged by (the latest one heard).
  void addRobot(double t, const Vec2& robot);
  // An estimate heard at time t with the robot at `robot` (addRobot(t, robot) first).
  void addEstimate(double t, const Vec2& robot, const Vec2& estimate);
  // The goal the planner planned on at time t; the first estimate-based plan is the switch.
  void addGoalSource(double t, bool from_estimate);

  const Vec2& object() const { return object_; }
  double nearRange() const { return near_range_; }
  const std::vector<Estimate>& estimates() const { return estimates_; }
  std::optional<Estimate> first() const;
  std::optional<Estimate> last() const;
  // When the robot first came within near_range; nullopt while it has not.
  std::optional<double> nearTime() const { return near_time_; }
  // The latest estimate heard before that moment; nullopt when there was none (or not yet).
  std::optional<Estimate> atNear() const { return at_near_; }
  std::optional<double> switchTime() const { return switch_time_; }

  // results.json's "triangulation" object: the object, the number of estimates, first_time_s,
  // first_error_m, first_range_m, time_at_50m_s, error_at_50m_m (for near_range 50 m),
  // final_error_m, final_position, goal_switch_time_s; null for what did not happen.
  void writeJson(std::ostream& out, const std::string& indent = "  ") const;

 private:
  Vec2 object_;
  double near_range_;
  std::vector<Estimate> estimates_;
  std::optional<double> near_time_, switch_time_;
  std::optional<Estimate> at_near_;
};

}  // namespace wildos_sim
