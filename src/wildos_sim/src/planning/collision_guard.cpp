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

int obstacleCellsUnder(const wildos::LocalMap& map, const Footprint& footprint,
                       const wildos::Pose2D& pose) {
  int cells = 0;
  const Eigen::Vector2d g = map.worldToGrid({pose.x, pose.y});
  footprint.forEachCell(g, pose.yaw - map.origin().yaw, map.resolution(), [&](int ix, int iy) {
    cells += map.inside(ix, iy) && map.state(ix, iy) == wildos::CellState::kObstacle;
    return true;
  });
  return cells;
}

bool CollisionGuard::stopsClear(const Unicycle& robot, const VelocityCommand& cmd,
                                const wildos::LocalMap& map) const {
  // A robot that already overlaps an obstacle cell (a new map showed one under it:
  // a bush's edge, a corner it grazed) may move as long as the overlap does not grow;
  // otherwise it would stand there for good, every command refused.
  const int allowed = obstacleCellsUnder(map, robot.footprint(), robot.pose());
  const auto blocked = [&](const Unicycle& u) {
    return allowed == 0 ? touchesObstacle(map, u.footprint(), u.pose())
                        : obstacleCellsUnder(map, u.footprint(), u.pose()) > allowed;
  };
  Unicycle probe = robot;
  probe.step(cmd.v, cmd.omega, dt_);
  if (blocked(probe)) return false;
  // Both velocities reach zero within this many steps at their deceleration limits.
  const UnicycleLimits& limits = probe.limits();
  const double stop_time =
      std::max(std::abs(probe.linearVelocity()) / limits.max_linear_acceleration,
               std::abs(probe.angularVelocity()) / limits.max_angular_acceleration);
  const int steps = static_cast<int>(std::ceil(std::min(stop_time, kMaxStopTime) / dt_)) + 1;
  for (int k = 0; k < steps; ++k) {
    probe.step(0.0, 0.0, dt_);
    if (blocked(probe)) return false;
  }
  return true;
}

VelocityCommand CollisionGuard::admit(const Unicycle& robot, const VelocityCommand& cmd,
                                      const wildos::LocalMap& map) const {
  return stopsClear(robot, cmd, map) ? cmd : VelocityCommand{};
}

}  // namespace wildos_sim
