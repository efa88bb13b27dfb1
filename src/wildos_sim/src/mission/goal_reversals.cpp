#include "wildos_sim/mission/goal_reversals.h"

#include <cmath>

namespace wildos_sim {

GoalReversalCounter::GoalReversalCounter(double min_angle_deg, double min_distance)
    : cos_min_angle_(std::cos(min_angle_deg * M_PI / 180.0)), min_distance_(min_distance) {}

void GoalReversalCounter::add(const Vec2& robot, const Vec2& local_goal) {
  const Vec2 offset = local_goal - robot;
  const double distance = offset.norm();
  if (!std::isfinite(distance) || distance < min_distance_) return;
  const Vec2 direction = offset / distance;
  if (last_direction_ && last_direction_->dot(direction) < cos_min_angle_) ++reversals_;
  last_direction_ = direction;
}

}  // namespace wildos_sim
