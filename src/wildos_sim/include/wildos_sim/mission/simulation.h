// Simulation: the closed loop that stands in for the field robot — a World, a
// unicycle robot, its sensors (rolling local traversability map, three cameras,
// LiDAR) and its local planner (OMPL) with a path follower, advanced in fixed
// steps of simulated time. The stack talks to it only through the local goal it
// sends and the sensor data it reads; the simulation decides success, collision
// and timeout and keeps the mission's metrics. ROS-free: the ROS node wraps it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_sim/mission/goal_reversals.h"
#include "wildos_sim/mission/mission_metrics.h"
#include "wildos_sim/planning/collision_guard.h"
#include "wildos_sim/planning/local_planner.h"
#include "wildos_sim/planning/path_follower.h"
#include "wildos_sim/robot/unicycle.h"
#include "wildos_sim/sensors/camera_renderer.h"
#include "wildos_sim/sensors/camera_rig.h"
#include "wildos_sim/sensors/lidar.h"
#include "wildos_sim/sensors/local_map_sensor.h"
#include "wildos_sim/sensors/obstacle_index.h"
#include "wildos_sim/world/world.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct SimulationConfig {
  double dt = 0.05;                     // [s] of simulated time per step
  double local_map_period = 0.2;        // [s] 5 Hz, like elevation mapping
  double camera_period = 1.0 / 1.4;     // [s] the paper's ExploRFM rate
  double lidar_period = 0.2;            // [s]
  double replan_period = 1.0;           // [s] the local planner replans at least this often
  // Like Nav2's tolerances: a local goal where the robot does not fit is moved to
  // the nearest known free cell within goal_search_radius where it does (its
  // inscribed radius plus the planner's margin); a plan that ends farther than
  // goal_tolerance from it is refused and the robot stops (blocked goals are
  // reported, not skirted).
  double goal_search_radius = 2.0;      // [m]
  double goal_tolerance = 0.5;          // [m]
  // The mission is aborted as stuck when the robot has not moved stuck_distance
  // within stuck_timeout of simulated time.
  double stuck_timeout = 120.0;         // [s]
  double stuck_distance = 1.0;          // [m]
  bool cameras = true;
  bool lidar = true;
  CameraRigConfig rig;                  // width x height: the paper's 960 x 540 by default
  RenderSettings render;
  LidarConfig lidar_config;
  LocalMapSensorConfig local_map;
  UnicycleLimits limits;
  Footprint footprint;
  LocalPlannerConfig local_planner;
  PathFollowerConfig follower;
  // Drive from external velocity commands (a user's own local planner on
  // cmd_vel) instead of the built-in OMPL planner; a command older than
  // command_timeout stops the robot.
  bool external_control = false;
  double command_timeout = 0.5;         // [s]
  // Brake any command after which the robot could not stop short of an obstacle
  // in its local map (CollisionGuard), whoever gave it.
  bool collision_guard = true;
};

// Wall-clock milliseconds spent per stage, averaged over the calls.
struct StageTimes {
  double local_map_ms = 0, cameras_ms = 0, lidar_ms = 0, local_planner_ms = 0;
  int local_maps = 0, camera_frames = 0, lidar_scans = 0, local_plans = 0;
};

struct MissionReport {
  MissionOutcome outcome = MissionOutcome::kRunning;
  double time_s = 0.0;
  double path_length_m = 0.0;
  double shortest_path_m = 0.0;  // geodesic on the true world; +inf when unreachable
  double spl = 0.0;
  double distance_to_goal_m = 0.0;
  int stops = 0;                 // times the robot stopped for lack of a plan
  int reversals = 0;             // local goals sent back the way the robot was heading
  int guard_brakes = 0;          // times the collision guard braked (once per braking)
  StageTimes times;
};

class Simulation {
 public:
  Simulation(World world, const SimulationConfig& config);

  // Sensors due at the time reached by step().
  struct Due {
    bool local_map = false, cameras = false, lidar = false;
  };

  // Advances one step: replans when needed, follows the path, moves the robot,
  // checks collision, success and the time limit. No-op once the mission ended.
  Due step();

  // The stack's command: the next local goal in the world frame.
  void setLocalGoal(const Vec2& goal);
  // A velocity command, used when config.external_control is set.
  void setCommand(const VelocityCommand& cmd);
  // The command executed in the last step.
  const VelocityCommand& command() const { return command_; }

  const wildos::LocalMap& senseLocalMap();           // fused like elevation mapping
  const std::vector<CameraFrame>& renderCameras();
  // The same, with the object mask of the object named `mask_object` (the query being
  // answered; none when it names no object) instead of the goal object's.
  const std::vector<CameraFrame>& renderCameras(const std::string& mask_object);
  const std::vector<LidarPoint>& scanLidar();

  double time() const { return time_; }
  const wildos::Pose2D& pose() const { return robot_.pose(); }
  double linearVelocity() const { return robot_.linearVelocity(); }
  double angularVelocity() const { return robot_.angularVelocity(); }
  const World& world() const { return world_; }
  const WorldRaster& raster() const { return raster_; }
  const CameraRig& rig() const { return rig_; }
  bool hasLidar() const { return lidar_ != nullptr; }
  const Lidar& lidar() const { return *lidar_; }
  const std::vector<Vec2>& trajectory() const { return trajectory_; }
  const std::vector<wildos::Pose2D>& localPath() const { return local_path_; }
  std::optional<LocalPlanner::Status> localPlanStatus() const { return plan_status_; }
  const std::optional<Vec2>& localGoal() const { return local_goal_; }
  MissionOutcome outcome() const { return outcome_; }
  double distanceToGoal() const;
  MissionReport report() const;

 private:
  void replan();
  bool goalReached() const;

  World world_;
  SimulationConfig config_;
  WorldRaster raster_;
  ObstacleIndex obstacle_index_;
  LocalMapSensor local_map_sensor_;
  wildos::RollingMap rolling_map_;
  CameraRig rig_;
  CameraRenderer renderer_;
  std::unique_ptr<Lidar> lidar_;
  Unicycle robot_;
  LocalPlanner local_planner_;
  // The same planner with a far larger search, tried once the robot stands still
  // for lack of a plan (a tight corner needs a multi-point turn).
  LocalPlanner recovery_planner_;
  PathFollower follower_;
  CollisionGuard guard_;
  bool guard_braking_ = false;
  int guard_brakes_ = 0;

  double time_ = 0.0;
  long step_ = 0;
  MissionOutcome outcome_ = MissionOutcome::kRunning;
  std::optional<Vec2> local_goal_;
  VelocityCommand command_, external_command_;
  double external_command_time_ = -1e9;
  bool goal_changed_ = false;
  double last_plan_time_ = -1e9;
  std::optional<LocalPlanner::Status> plan_status_;
  bool blocked_ = false;  // no usable plan: counted once per stop
  Vec2 progress_position_ = Vec2::Zero();
  double progress_time_ = 0.0;
  int stops_ = 0;
  GoalReversalCounter reversals_;
  std::vector<wildos::Pose2D> local_path_;
  std::vector<Vec2> trajectory_;
  std::vector<CameraFrame> frames_;
  std::vector<LidarPoint> points_;
  StageTimes times_;
  double shortest_path_ = 0.0;
  // Goal geometry: the object's cells, to measure the distance to its footprint.
  std::vector<Vec2> goal_cells_;
};

}  // namespace wildos_sim
