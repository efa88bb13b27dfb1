// GoalReversalCounter: how often a global planner sends the robot back the way it
// was heading — the oscillation between far-apart frontiers that users of
// exploration planners report first (REFERENCE-NOTES.md). Planner-agnostic: it
// only sees the local goals relative to the robot. A reversal is a new local goal
// whose direction from the robot differs from the previous one's by more than
// min_angle; goals closer than min_distance (arrival, holding) are ignored.
#pragma once

#include <optional>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

class GoalReversalCounter {
 public:
  explicit GoalReversalCounter(double min_angle_deg = 120.0, double min_distance = 1.0);

  void add(const Vec2& robot, const Vec2& local_goal);
  int reversals() const { return reversals_; }

 private:
  double cos_min_angle_;
  double min_distance_;
  std::optional<Vec2> last_direction_;
  int reversals_ = 0;
};

}  // namespace wildos_sim
