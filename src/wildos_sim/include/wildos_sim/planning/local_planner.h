// LocalPlanner: the stand-in for Nav2 — plans a collision-free Reeds-Shepp path
// for the robot's footprint from its pose to a local goal on the current local
// traversability map (OMPL RRT*), or to the reachable state nearest the goal.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/robot/unicycle.h"

namespace wildos_sim {

struct LocalPlannerConfig {
  Footprint footprint;              // the robot's body
  // [m] added on every side of the footprint: room for the follower's tracking
  // error (about 0.12 m at most in closed-loop trials through forests)
  double safety_margin = 0.15;
  double turning_radius = 0.5;      // [m] of the Reeds-Shepp curves
  // Cost of a metre driven backwards in metres driven forwards: Spot walks
  // backwards slowly, so reversing is for manoeuvres, not for travel.
  double reverse_penalty = 3.0;
  double goal_tolerance = 0.25;     // [m] around the goal position (no goal heading)
  // RRT* runs until max_iterations (the bound that keeps plans reproducible;
  // 1200 take about 0.1 s on one core) or time_budget of wall clock, whichever
  // comes first. The budget is a cap for a loaded machine, where it makes the
  // plan depend on timing.
  unsigned max_iterations = 1200;
  double time_budget = 0.4;         // [s]
  double max_edge_length = 2.0;     // [m] RRT* range
  // [m] farthest any point of the footprint moves between two checked states
  // of a curve (below half a 0.1 m cell)
  double motion_check_step = 0.04;
  double path_spacing = 0.1;        // [m] between the states of the returned path
  uint32_t seed = 42;               // every plan starts its random streams from this seed
};

class LocalPlanner {
 public:
  enum class Status {
    kReached,      // the robot is already within goal_tolerance of the goal
    kPlanned,      // the path ends within goal_tolerance of the goal
    kApproximate,  // the goal is not reachable (blocked, unknown, off the map, walled
                   // in): the path ends at the reachable state found nearest to it
    kUnreachable,  // the robot cannot move closer: the start is in collision or boxed in
  };

  struct Plan {
    Status status = Status::kUnreachable;
    // States from the start pose to the path end, at most path_spacing apart along
    // the curve; the heading is the robot's, so a reverse stretch keeps its yaw.
    std::vector<wildos::Pose2D> path;
    double length = 0.0;          // [m] along the curves
    double goal_distance = 0.0;   // [m] from the path end to the goal
    double margin = 0.0;          // [m] safety margin the path was planned with
    double planning_time = 0.0;   // [s] on the planner's clock, including map preparation
    unsigned iterations = 0;      // RRT* iterations run
  };

  // The clock time_budget and planning_time are measured on: the steady clock,
  // or a test's own (deterministic budgets).
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  // Lowers OMPL's console output to warnings: it is process-wide, and OMPL
  // would otherwise log every solve.
  explicit LocalPlanner(const LocalPlannerConfig& config = {},
                        Clock clock = &std::chrono::steady_clock::now);

  // Plans on map from start to the goal position (fixed frame): a single free
  // forward curve to the goal when there is one, else RRT* followed by
  // deterministic shortcutting. A state is valid only when every map cell under
  // the inflated footprint is known and free; unknown cells under the robot's
  // own footprint at start count as free (the sensor does not see beneath the
  // robot). When the robot already stands within the safety margin of an
  // obstacle, the plan is made without the margin so the robot can leave. Same
  // inputs and config give the same plan (seeded random streams, iteration
  // bound) unless time_budget cuts planning short first.
  Plan plan(const wildos::Pose2D& start, const Eigen::Vector2d& goal, const wildos::LocalMap& map);

  const LocalPlannerConfig& config() const { return config_; }

 private:
  LocalPlannerConfig config_;
  Clock clock_;
};

const char* statusName(LocalPlanner::Status status);

}  // namespace wildos_sim
