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

// The field closed by a 0.3 m wall across it at y.
World fieldWithWallAt(double y) {
  World w = field();
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kPolyline;
  wall.points = {{-19.9, y}, {19.9, y}};
  wall.thickness = 0.3;
  wall.height = 2.0;
  w.obstacles.push_back(wall);
  return w;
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
  Simulation sim(fieldWithWallAt(12.0), fastConfig());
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
    SimulationConfig config = fastConfig();
    config.external_control = true;
    config.collision_guard = guard;
    Simulation sim(fieldWithWallAt(6.0), config);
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

// The golf-cart collision of 2026-12-20, replayed without vision: in the alcove
// beside object_search's garbage container, a local goal that jumps about (as the
// false estimates did). At 114.2 s a goal behind the robot made the follower turn in
// place at 0.8 m/s beside the brown building's corner, and at 115.5 s the body struck
// it. The start and the goals were drawn by a random search for such a collision.
TEST(Simulation, NeverStrikesTheCornerUnderAJumpingLocalGoal) {
  struct Switch {
    double time;
    Vec2 goal;
  };
  const std::vector<Switch> goals = {
      {0.00, {-4.7552567164610693, 29.108981212641403}},
      {2.20, {-9.5124311490200864, 23.966212828484338}},
      {5.15, {-1.6621161128185413, 22.325922358892399}},
      {11.70, {-7.4130758494628299, 25.662481167459813}},
      {18.65, {0.9596174347890436, 32.253221992492612}},
      {30.40, {-5.1716722913293562, 28.844351177718867}},
      {35.50, {-2.9605603338410944, 24.398721722664138}},
      {42.05, {-0.90801705174711778, 33.081131640003306}},
      {46.65, {0.71678127689833993, 31.494752404793992}},
      {48.90, {-8.2873920426443348, 25.204898836733342}},
      {59.00, {-5.2121085240158695, 26.795225759513656}},
      {65.15, {-0.55433799236991277, 31.417051965586246}},
      {67.40, {-6.2107930186435922, 29.004321543151587}},
      {76.90, {-2.6845160305428255, 23.253672463043753}},
      {85.45, {-2.047764805535226, 33.937152812578724}},
      {95.60, {-5.5105032615047573, 21.203201820904845}},
      {105.25, {-9.2347623784056534, 33.456658558972308}},
      {114.20, {-4.6491947104681683, 25.797447340049505}},
      {121.40, {-4.5120138952133813, 32.933795730363926}}};
  World w = loadWorld(std::string(WILDOS_SIM_WORLDS_DIR) + "/object_search.yaml");
  w.mission.start = {-8.3988385161660197, 30.495775786860811};
  w.mission.start_yaw = -2.3780565218099206;
  SimulationConfig config = fastConfig();
  config.stuck_timeout = 1e9;
  config.local_planner.time_budget = 30.0;  // the iteration bound decides: reproducible
  Simulation sim(std::move(w), config);
  size_t next = 0;
  while (sim.outcome() == MissionOutcome::kRunning && sim.time() < 125.0) {
    const Simulation::Due due = sim.step();
    while (next < goals.size() && goals[next].time <= sim.time() + 1e-6) ++next;
    if (due.local_map) {
      sim.senseLocalMap();
      sim.setLocalGoal(goals[next - 1].goal);
    }
  }
  EXPECT_EQ(sim.outcome(), MissionOutcome::kRunning) << outcomeName(sim.outcome()) << " at "
                                                     << sim.time() << " s";
  EXPECT_GE(sim.report().guard_brakes, 1);
  EXPECT_GT(sim.report().path_length_m, 50.0);  // it kept driving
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
