// Seed variation of a world file's mission: with the optional keys under mission:
// (start_jitter, prior_goal_error) and a procedural block seeded `from_mission`, each
// mission seed gets its own start, g0 and clutter, deterministically. A world without
// those keys is left exactly as the file says, whatever the seed.
#pragma once

#include <cstdint>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

struct MissionSeedChecks {
  // Draws of the whole variation (start, clutter, g0) before giving up.
  int max_draws = 20;
  // [m] the start keeps this from blocked cells: the robot's body, whatever its heading
  // (Footprint's circumradius, 0.6 m).
  double body_radius = 0.61;
  // [m] the geodesic shortest path from the start to the goal keeps this from obstacles and
  // untraversable ground: the clearance every scenario file allows (docs/WORLD_FORMAT.md).
  double path_clearance = 0.6;
  double raster_resolution = 0.1;  // [m]
};

// Draws the mission of `seed` from world.mission.variation: the start moves within the
// jitter box and its heading within the yaw jitter, the seeded clutter is scattered (keeping
// clear of that start and the goal), and g0 lies a drawn distance from the goal in a drawn
// direction (inside the extent, on traversable ground, outside every obstacle). A draw is
// kept when the start clears the robot's body and the geodesic shortest path
// (GeodesicPlanner) reaches the goal; else the whole variation is drawn again, at most
// checks.max_draws times. Throws std::runtime_error naming the world, the seed and the last
// reason when no draw fits. No variation: the world is unchanged.
void applyMissionSeed(World& world, uint32_t seed, const MissionSeedChecks& checks = {});

}  // namespace wildos_sim
