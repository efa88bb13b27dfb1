#include "wildos_sim/mission/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "wildos_sim/planning/geodesic.h"

namespace wildos_sim {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Whether a sensor with this period fires at step k (dt steps).
bool dueAt(long k, double dt, double period) {
  const long every = std::max(1L, std::lround(period / dt));
  return k % every == 0;
}

void accumulate(double& mean_ms, int& count, double ms) {
  ++count;
  mean_ms += (ms - mean_ms) / count;
}

// The cell nearest to goal within radius where the robot's body fits: known and
// free with `clearance` of known free cells around it (Nav2's goal tolerance). A
// goal on an object is approached at its surface; a goal deep in unknown or
// blocked space has none and is refused.
std::optional<Vec2> nearestReachable(const wildos::LocalMap& map, const Vec2& goal, double radius,
                                     double clearance) {
  int gx, gy;
  if (!map.worldToCell(goal, gx, gy)) return std::nullopt;
  const int reach = static_cast<int>(std::ceil(radius / map.resolution()));
  const int pad = static_cast<int>(std::ceil(clearance / map.resolution()));
  auto fits = [&](int x, int y) {
    for (int dy = -pad; dy <= pad; ++dy)
      for (int dx = -pad; dx <= pad; ++dx)
        if (dx * dx + dy * dy <= pad * pad &&
            (!map.inside(x + dx, y + dy) || map.state(x + dx, y + dy) != wildos::CellState::kFree))
          return false;
    return true;
  };
  if (fits(gx, gy)) return goal;
  double best = radius;
  std::optional<Vec2> found;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d = std::hypot(dx, dy) * map.resolution();
      if (d <= best && fits(gx + dx, gy + dy)) {
        best = d;
        found = map.cellCenter(gx + dx, gy + dy);
      }
    }
  }
  return found;
}

}  // namespace

Simulation::Simulation(World world, const SimulationConfig& config)
    : world_(std::move(world)),
      config_(config),
      raster_(world_, config.local_map.resolution),
      obstacle_index_(world_),
      local_map_sensor_(raster_, config.local_map),
      rolling_map_(config.local_map.obstacle_threshold),
      rig_(config.rig),
      renderer_(world_, raster_, obstacle_index_, config.render),
      robot_(config.limits, config.footprint),
      local_planner_([&] {
        LocalPlannerConfig c = config.local_planner;
        c.footprint = config.footprint;
        return c;
      }()),
      recovery_planner_([&] {
        LocalPlannerConfig c = config.local_planner;
        c.footprint = config.footprint;
        c.max_iterations *= 8;
        c.time_budget *= 4.0;
        return c;
      }()),
      follower_(config.limits, config.follower),
      guard_(config.dt) {
  if (config_.lidar) lidar_ = std::make_unique<Lidar>(world_, raster_, obstacle_index_, config.lidar_config);
  wildos::Pose2D start;
  start.x = world_.mission.start.x();
  start.y = world_.mission.start.y();
  start.yaw = world_.mission.start_yaw;
  robot_.reset(start);
  trajectory_.push_back(world_.mission.start);
  progress_position_ = world_.mission.start;

  if (const TargetObject* goal = world_.object(world_.mission.goal_object)) {
    // Only the object's bounding box can hold its cells.
    Vec2 lo, hi;
    world_.obstacles.at(goal->obstacle).bounds(lo, hi);
    for (double y = lo.y(); y <= hi.y(); y += raster_.resolution()) {
      for (double x = lo.x(); x <= hi.x(); x += raster_.resolution()) {
        int ix, iy;
        if (raster_.cellOf({x, y}, ix, iy) && raster_.obstacleIndex(ix, iy) == goal->obstacle)
          goal_cells_.push_back(raster_.cellCenter(ix, iy));
      }
    }
  }
  // The geodesic reference for SPL: to within the success distance of the goal.
  double goal_radius = world_.mission.d_reach;
  if (!goal_cells_.empty()) {
    double reach = 0.0;
    const Vec2 centre = world_.goalPosition();
    for (const Vec2& c : goal_cells_) reach = std::max(reach, (c - centre).norm());
    goal_radius += reach + config_.footprint.circumradius() + config_.local_planner.safety_margin;
  }
  GeodesicConfig geodesic;
  geodesic.clearance = 0.5 * config_.footprint.width;
  const GeodesicPath shortest = GeodesicPlanner(raster_, geodesic)
                                    .shortestPath(world_.mission.start, world_.goalPosition(),
                                                  goal_radius);
  shortest_path_ = shortest.reachable ? shortest.length : std::numeric_limits<double>::infinity();
}

double Simulation::distanceToGoal() const {
  const Vec2 p(robot_.pose().x, robot_.pose().y);
  if (goal_cells_.empty()) return (p - world_.goalPosition()).norm();
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& c : goal_cells_) best = std::min(best, (c - p).norm());
  return std::max(0.0, best - 0.5 * raster_.resolution());  // to the cell's edge
}

// A goal point is reached when base_link is within d_reach of it. A goal object
// (an obstacle itself) when base_link is within d_reach of its surface plus the
// distance the body and the local planner's safety margin keep it away.
bool Simulation::goalReached() const {
  const double slack =
      goal_cells_.empty()
          ? 0.0
          : config_.footprint.circumradius() + config_.local_planner.safety_margin;
  return distanceToGoal() <= world_.mission.d_reach + slack;
}

void Simulation::setLocalGoal(const Vec2& goal) {
  if (!std::isfinite(goal.x()) || !std::isfinite(goal.y())) return;
  if (!local_goal_ || (*local_goal_ - goal).norm() > 0.25) {
    goal_changed_ = true;
    reversals_.add(Vec2(pose().x, pose().y), goal);
  }
  local_goal_ = goal;
}

void Simulation::setCommand(const VelocityCommand& cmd) {
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.omega)) return;
  external_command_ = cmd;
  external_command_time_ = time_;
}

void Simulation::replan() {
  last_plan_time_ = time_;
  goal_changed_ = false;
  const auto t0 = Clock::now();
  const double body = config_.footprint.inscribedRadius() + config_.local_planner.safety_margin;
  const std::optional<Vec2> target =
      nearestReachable(rolling_map_.map(), *local_goal_, config_.goal_search_radius, body);
  LocalPlanner::Plan plan;
  if (target)
    plan = (blocked_ ? recovery_planner_ : local_planner_).plan(robot_.pose(), *target,
                                                               rolling_map_.map());
  accumulate(times_.local_planner_ms, times_.local_plans, msSince(t0));
  plan_status_ = plan.status;
  const bool acceptable =
      target && (plan.status == LocalPlanner::Status::kPlanned ||
                 (plan.status == LocalPlanner::Status::kApproximate &&
                  plan.goal_distance <= config_.goal_tolerance));
  // Already as close as the plan can bring the robot: arrived, not stopped.
  const bool arrived =
      plan.status == LocalPlanner::Status::kReached || (acceptable && plan.length <= 0.2);
  const bool usable = acceptable && !arrived;
  if (usable) {
    local_path_ = plan.path;
    follower_.setPath(plan.path);
    blocked_ = false;
  } else if (arrived) {
    local_path_.clear();
    follower_.clear();
    blocked_ = false;
  } else if (!follower_.hasPath() || follower_.done()) {
    // Refused with nothing left to drive: the robot stands still for lack of a plan.
    local_path_.clear();
    follower_.clear();
    if (!blocked_) ++stops_;
    blocked_ = true;
  }  // else: refused once while a path is being driven; keep driving it
}

Simulation::Due Simulation::step() {
  Due due;
  if (outcome_ != MissionOutcome::kRunning) return due;
  const bool have_map = times_.local_maps > 0;
  // Replan on a new goal, periodically, and soon after a path was driven to its end.
  const double since_plan = time_ - last_plan_time_;
  const bool path_ended = !local_path_.empty() && follower_.done() && since_plan >= 0.25;
  VelocityCommand cmd;
  if (config_.external_control) {
    if (time_ - external_command_time_ <= config_.command_timeout) cmd = external_command_;
  } else {
    if (local_goal_ && have_map &&
        (goal_changed_ || since_plan >= config_.replan_period || path_ended))
      replan();
    if (follower_.hasPath() && !follower_.done()) cmd = follower_.compute(robot_.pose());
  }
  if (config_.collision_guard) {
    const VelocityCommand admitted = guard_.admit(robot_, cmd, rolling_map_.map());
    const bool refused = admitted.v != cmd.v || admitted.omega != cmd.omega;
    if (refused && !guard_braking_) ++guard_brakes_;
    guard_braking_ = refused;
    cmd = admitted;
  }
  command_ = cmd;
  robot_.step(cmd.v, cmd.omega, config_.dt);
  time_ += config_.dt;
  ++step_;
  const Vec2 p(robot_.pose().x, robot_.pose().y);
  if ((p - trajectory_.back()).norm() > 0.1) trajectory_.push_back(p);
  if ((p - progress_position_).norm() >= config_.stuck_distance) {
    progress_position_ = p;
    progress_time_ = time_;
  }

  if (robot_.inCollision(raster_)) {
    outcome_ = MissionOutcome::kCollision;
  } else if (goalReached()) {
    outcome_ = MissionOutcome::kSuccess;
  } else if (time_ >= world_.mission.time_limit) {
    outcome_ = MissionOutcome::kTimeout;
  } else if (time_ - progress_time_ >= config_.stuck_timeout) {
    outcome_ = MissionOutcome::kStuck;
  }
  due.local_map = dueAt(step_, config_.dt, config_.local_map_period);
  due.cameras = config_.cameras && dueAt(step_, config_.dt, config_.camera_period);
  due.lidar = config_.lidar && dueAt(step_, config_.dt, config_.lidar_period);
  return due;
}

const wildos::LocalMap& Simulation::senseLocalMap() {
  const auto t0 = Clock::now();
  const wildos::LocalMap& map =
      rolling_map_.integrate(local_map_sensor_.sense(Vec2(robot_.pose().x, robot_.pose().y)));
  accumulate(times_.local_map_ms, times_.local_maps, msSince(t0));
  return map;
}

const std::vector<CameraFrame>& Simulation::renderCameras() {
  return renderCameras(world_.mission.goal_object);
}

const std::vector<CameraFrame>& Simulation::renderCameras(const std::string& mask_object) {
  const auto t0 = Clock::now();
  renderer_.renderRig(rig_, robot_.pose(), frames_, mask_object);
  accumulate(times_.cameras_ms, times_.camera_frames, msSince(t0));
  return frames_;
}

const std::vector<LidarPoint>& Simulation::scanLidar() {
  const auto t0 = Clock::now();
  if (lidar_) lidar_->scan(robot_.pose(), points_);
  accumulate(times_.lidar_ms, times_.lidar_scans, msSince(t0));
  return points_;
}

MissionReport Simulation::report() const {
  MissionReport r;
  r.outcome = outcome_;
  r.time_s = time_;
  r.path_length_m = robot_.distanceTravelled();
  r.shortest_path_m = shortest_path_;
  r.spl = successWeightedPathLength(outcome_ == MissionOutcome::kSuccess, shortest_path_,
                                    r.path_length_m);
  r.distance_to_goal_m = distanceToGoal();
  r.stops = stops_;
  r.reversals = reversals_.reversals();
  r.guard_brakes = guard_brakes_;
  r.times = times_;
  return r;
}

}  // namespace wildos_sim
