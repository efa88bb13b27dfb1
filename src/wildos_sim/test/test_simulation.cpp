#include <gtest/gtest.h>

#include "wildos_sim/mission/simulation.h"
#include "wildos_sim/world/world_loader.h"

using namespace wildos_sim;

namespace {

SimulationConfig fastConfig() {
  SimulationConfig c;
  c.cameras = false;
  c.lidar = false;
  c.stuck_timeout = 20.0;
  return c;
}

// Drives the closed loop the way the stack would: on each local map, a local
// goal at most 5 m ahead on the straight line to `goal`.
MissionOutcome drive(Simulation& sim, const Vec2& goal, double max_time) {
  while (sim.outcome() == MissionOutcome::kRunning && sim.time() < max_time) {
    const Simulation::Due due = sim.step();
    if (!due.local_map) continue;
    sim.senseLocalMap();
    const Vec2 p(sim.pose().x, sim.pose().y);
    const Vec2 d = goal - p;
    sim.setLocalGoal(d.norm() > 5.0 ? Vec2(p + 5.0 * d.normalized()) : goal);
  }
  return sim.outcome();
}

World field() {
  return parseWorld(R"(
name: field
extent: {min: [-20, -20], max: [20, 40]}
default_ground: grass
objects:
  - {name: orange flag, shape: cylinder, position: [0, 25], radius: 0.3, height: 2.0, colour: orange}
mission: {start: [0, 0], start_yaw_deg: 90, goal_object: orange flag, prior_goal: [0, 25]}
)", "field");
}

}  // namespace

TEST(Simulation, ReachesAnObjectAcrossAnOpenField) {
  const SimulationConfig config = fastConfig();
  Simulation sim(field(), config);
  EXPECT_EQ(drive(sim, {0, 25}, 120.0), MissionOutcome::kSuccess);
  // Success distance from the flag's surface: d_reach + body + planner margin.
  const double reach =
      0.5 + config.footprint.circumradius() + config.local_planner.safety_margin;
  const MissionReport r = sim.report();
  EXPECT_NEAR(r.shortest_path_m, 25.0 - 0.3 - reach, 0.5);
  EXPECT_GT(r.spl, 0.9);
  EXPECT_LE(sim.distanceToGoal(), reach + 1e-9);
  EXPECT_EQ(r.stops, 0);
}

TEST(Simulation, StopsAtAClosedWallAndCountsTheStop) {
  World w = field();
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kPolyline;
  wall.points = {{-19.9, 12.0}, {19.9, 12.0}};
  wall.thickness = 0.3;
  wall.height = 2.0;
  w.obstacles.push_back(wall);
  Simulation sim(std::move(w), fastConfig());
  EXPECT_EQ(drive(sim, {0, 25}, 200.0), MissionOutcome::kStuck);
  EXPECT_GE(sim.report().stops, 1);
  EXPECT_LT(sim.pose().y, 12.0);
  EXPECT_EQ(sim.report().shortest_path_m, std::numeric_limits<double>::infinity());
}

TEST(Simulation, TouchingAnObstacleIsACollision) {
  World w = field();
  Obstacle rock;
  rock.kind = ObstacleKind::kRock;
  rock.center = {0.3, 0.0};  // under the robot's body at the start
  rock.radius = 0.2;
  w.obstacles.push_back(rock);
  Simulation sim(std::move(w), fastConfig());
  sim.step();
  EXPECT_EQ(sim.outcome(), MissionOutcome::kCollision);
}

TEST(Simulation, TimesOutAtTheTimeLimit) {
  World w = field();
  w.mission.time_limit = 3.0;
  Simulation sim(std::move(w), fastConfig());
  EXPECT_EQ(drive(sim, {0, 25}, 10.0), MissionOutcome::kTimeout);
  EXPECT_NEAR(sim.time(), 3.0, 0.051);
}

TEST(Simulation, SameWorldAndSeedGiveTheSameTrajectory) {
  SimulationConfig config = fastConfig();
  config.local_planner.time_budget = 60.0;  // only the iteration bound may stop RRT*
  Simulation a(field(), config), b(field(), config);
  drive(a, {0, 25}, 60.0);
  drive(b, {0, 25}, 60.0);
  ASSERT_EQ(a.trajectory().size(), b.trajectory().size());
  for (size_t i = 0; i < a.trajectory().size(); ++i)
    EXPECT_EQ(a.trajectory()[i], b.trajectory()[i]) << i;
}

TEST(Simulation, ObeysExternalVelocityCommandsAndStopsWhenTheyCease) {
  SimulationConfig config = fastConfig();
  config.external_control = true;
  Simulation sim(field(), config);
  for (int k = 0; k < 40; ++k) {  // 2 s at 0.5 m/s, heading north (start yaw 90 deg)
    sim.setCommand({0.5, 0.0});
    sim.step();
  }
  EXPECT_NEAR(sim.pose().y, 0.9, 0.15);  // acceleration-limited start
  for (int k = 0; k < 40; ++k) sim.step();  // no more commands: it must stop
  EXPECT_NEAR(sim.command().v, 0.0, 1e-12);
  EXPECT_LT(sim.pose().y, 1.6);
}

// The collision guard brakes whoever commands: here an external controller that
// drives north at full speed into a wall it has been shown. Without the guard
// the same commands end in a collision.
TEST(Simulation, BrakesCommandsThatWouldEndInAWall) {
  for (bool guard : {true, false}) {
    World w = field();
    Obstacle wall;
    wall.kind = ObstacleKind::kWall;
    wall.shape = Obstacle::Shape::kPolyline;
    wall.points = {{-19.9, 6.0}, {19.9, 6.0}};
    wall.thickness = 0.3;
    wall.height = 2.0;
    w.obstacles.push_back(wall);
    SimulationConfig config = fastConfig();
    config.external_control = true;
    config.collision_guard = guard;
    Simulation sim(std::move(w), config);
    for (int k = 0; k < 400 && sim.outcome() == MissionOutcome::kRunning; ++k) {
      sim.setCommand({1.0, 0.0});
      if (sim.step().local_map) sim.senseLocalMap();
    }
    if (guard) {
      EXPECT_EQ(sim.outcome(), MissionOutcome::kRunning);
      EXPECT_EQ(sim.report().guard_brakes, 1);
      EXPECT_GT(sim.pose().y + 0.5 * config.footprint.length, 5.85 - 0.2);  // close to the wall
    } else {
      EXPECT_EQ(sim.outcome(), MissionOutcome::kCollision);
    }
  }
}

// The object mask answers the query being asked, which need not be the mission's goal.
TEST(Simulation, MasksTheObjectTheQueryNames) {
  World w = parseWorld(R"(
name: two
extent: {min: [-20, -20], max: [20, 40]}
objects:
  - {name: orange flag, shape: cylinder, position: [-3, 15], radius: 0.5, height: 2.0}
  - {name: golf cart, shape: box, position: [3, 15], size: [2.4, 1.3], height: 1.8}
mission: {start: [0, 0], start_yaw_deg: 90, goal_object: orange flag, prior_goal: [0, 25]}
)", "two");
  SimulationConfig config = fastConfig();
  config.cameras = true;
  config.rig.width = 160;
  config.rig.height = 90;
  Simulation sim(w, config);
  const size_t front = 1;  // left, front, right
  // Mask pixels left (u < W/2) and right of the image centre.
  auto masked = [&](const std::vector<CameraFrame>& frames, int& left, int& right) {
    left = right = 0;
    const CameraFrame& f = frames.at(front);
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (f.object_mask[v * f.width + u]) (u < f.width / 2 ? left : right)++;
  };
  int left = 0, right = 0;
  masked(sim.renderCameras(), left, right);  // the goal object, the flag on the left
  EXPECT_GT(left, 0);
  EXPECT_EQ(right, 0);
  masked(sim.renderCameras("golf cart"), left, right);
  EXPECT_EQ(left, 0);
  EXPECT_GT(right, 0);
  masked(sim.renderCameras("water tank"), left, right);  // no such object: nothing
  EXPECT_EQ(left + right, 0);
}
