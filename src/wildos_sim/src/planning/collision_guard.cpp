#include "wildos_sim/planning/collision_guard.h"

#include <algorithm>
#include <cmath>

namespace wildos_sim {
namespace {

constexpr double kMaxStopTime = 10.0;  // [s] a bound for limits without deceleration

}  // namespace

bool touchesObstacle(const wildos::LocalMap& map, const Footprint& footprint,
                     const wildos::Pose2D& pose) {
  const Eigen::Vector2d g = map.worldToGrid({pose.x, pose.y});
  const bool clear = footprint.forEachCell(
      g, pose.yaw - map.origin().yaw, map.resolution(), [&](int ix, int iy) {
        return !map.inside(ix, iy) || map.state(ix, iy) != wildos::CellState::kObstacle;
      });
  return !clear;
}

bool CollisionGuard::stopsClear(const Unicycle& robot, const VelocityCommand& cmd,
                                const wildos::LocalMap& map) const {
  Unicycle probe = robot;
  probe.step(cmd.v, cmd.omega, dt_);
  if (touchesObstacle(map, probe.footprint(), probe.pose())) return false;
  // Both velocities reach zero within this many steps at their deceleration limits.
  const UnicycleLimits& limits = probe.limits();
  const double stop_time =
      std::max(std::abs(probe.linearVelocity()) / limits.max_linear_acceleration,
               std::abs(probe.angularVelocity()) / limits.max_angular_acceleration);
  const int steps = static_cast<int>(std::ceil(std::min(stop_time, kMaxStopTime) / dt_)) + 1;
  for (int k = 0; k < steps; ++k) {
    probe.step(0.0, 0.0, dt_);
    if (touchesObstacle(map, probe.footprint(), probe.pose())) return false;
  }
  return true;
}

VelocityCommand CollisionGuard::admit(const Unicycle& robot, const VelocityCommand& cmd,
                                      const wildos::LocalMap& map) const {
  return stopsClear(robot, cmd, map) ? cmd : VelocityCommand{};
}

}  // namespace wildos_sim
