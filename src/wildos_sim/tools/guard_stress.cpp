// guard_stress: the closed loop of the simulator (local planner, follower, collision
// guard, robot) under a local goal that jumps about, as a false goal estimate makes it
// do. Each run starts at a random free pose in object_search's alcove between the two
// buildings beside the garbage container and sends a random local goal nearby, a new
// one every 1-4 s (--min-hold, --max-hold), for --duration simulated seconds. Prints one
// line per run that does not end running and a JSON summary. Without vision, so a run
// takes seconds: this is how the collision of 2026-12-20 was found again.
//
//   rosrun wildos_sim guard_stress [--runs 100] [--seed 1000] [--no-guard] [WORLD.yaml]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "wildos_sim/mission/simulation.h"
#include "wildos_sim/world/world_loader.h"

using namespace wildos_sim;

int main(int argc, char** argv) {
  int runs = 100;
  uint32_t seed = 1000;
  bool guard = true;
  double duration = 200.0, min_hold = 1.0, max_hold = 4.0;
  std::string world_file = std::string(WILDOS_SIM_WORLDS_DIR) + "/object_search.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--runs" && has_value) runs = std::atoi(argv[++i]);
    else if (a == "--seed" && has_value) seed = static_cast<uint32_t>(std::atoi(argv[++i]));
    else if (a == "--duration" && has_value) duration = std::atof(argv[++i]);
    else if (a == "--min-hold" && has_value) min_hold = std::atof(argv[++i]);
    else if (a == "--max-hold" && has_value) max_hold = std::atof(argv[++i]);
    else if (a == "--no-guard") guard = false;
    else if (!a.empty() && a[0] != '-') world_file = a;
    else {
      std::fprintf(stderr, "usage: guard_stress [--runs N] [--seed S] [--duration T] "
                           "[--min-hold T] [--max-hold T] [--no-guard] [WORLD.yaml]\n");
      return 2;
    }
  }
  World world;
  try {
    world = loadWorld(world_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "guard_stress: %s\n", e.what());
    return 1;
  }
  SimulationConfig config;
  config.cameras = config.lidar = false;
  config.stuck_timeout = 1e9;               // a stop is no failure here
  config.local_planner.time_budget = 30.0;  // the iteration bound decides: reproducible
  config.collision_guard = guard;

  int collisions = 0, brakes = 0;
  double driven = 0.0;
  for (int r = 0; r < runs; ++r) {
    std::mt19937 rng(seed + static_cast<uint32_t>(r));
    // The alcove: x in [-9, -0.5], y between the buildings (26 and 32), off the container.
    std::uniform_real_distribution<double> sx(-9.0, -0.5), sy(26.8, 31.2), yaw(-M_PI, M_PI);
    std::uniform_real_distribution<double> gx(-10.0, 2.0), gy(20.0, 36.0), hold(min_hold, max_hold);
    World w = world;
    do w.mission.start = {sx(rng), sy(rng)};
    while (w.mission.start.x() > -7.8 && w.mission.start.x() < -4.2 &&
           w.mission.start.y() > 27.6 && w.mission.start.y() < 30.4);
    w.mission.start_yaw = yaw(rng);
    Simulation sim(std::move(w), config);
    Vec2 goal(gx(rng), gy(rng));
    double next = hold(rng);
    while (sim.outcome() == MissionOutcome::kRunning && sim.time() < duration) {
      const Simulation::Due due = sim.step();
      if (sim.time() > next) {
        goal = {gx(rng), gy(rng)};
        next = sim.time() + hold(rng);
      }
      if (!due.local_map) continue;
      sim.senseLocalMap();
      sim.setLocalGoal(goal);
    }
    const MissionReport report = sim.report();
    collisions += report.outcome == MissionOutcome::kCollision;
    brakes += report.guard_brakes;
    driven += report.path_length_m;
    if (report.outcome != MissionOutcome::kRunning)
      std::printf("run %d (seed %u): %s at %.2f s, pose (%.2f, %.2f, %.2f)\n", r, seed + r,
                  outcomeName(report.outcome), sim.time(), sim.pose().x, sim.pose().y,
                  sim.pose().yaw);
  }
  std::printf("{\"runs\": %d, \"guard\": %s, \"collisions\": %d, \"guard_brakes\": %d, "
              "\"driven_m\": %.1f}\n",
              runs, guard ? "true" : "false", collisions, brakes, driven);
  return 0;
}
