#include "wildos_sim/world/mission_seed.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "wildos_sim/planning/geodesic.h"
#include "wildos_sim/planning/local_planner.h"
#include "wildos_sim/robot/unicycle.h"
#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {
namespace {

// Independent streams per (seed, draw, part): neighbouring seeds of mt19937 start close
// together, so the inputs are spread first (splitmix64's finaliser).
uint32_t streamSeed(uint32_t seed, int draw, int part) {
  uint64_t z = (static_cast<uint64_t>(seed) << 32) + static_cast<uint64_t>(draw) * 16 +
               static_cast<uint64_t>(part) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return static_cast<uint32_t>(z ^ (z >> 31));
}

enum Part { kStartPart = 1, kClutterPart = 2, kPriorPart = 3, kErrorPart = 4 };

// Uniform in [lo, hi] from the engine's raw bits: the same numbers with any standard library.
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967295.0);
}

// No blocked cell (obstacle, water, bush, outside the extent) within `radius` of p.
bool bodyClear(const WorldRaster& raster, const Vec2& p, double radius) {
  const double res = raster.resolution();
  for (double dy = -radius; dy <= radius + 1e-9; dy += res)
    for (double dx = -radius; dx <= radius + 1e-9; dx += res)
      if (dx * dx + dy * dy <= radius * radius && raster.blockedAt(p + Vec2(dx, dy))) return false;
  return true;
}

// The simulation's goal disc for SPL: within d_reach of the object's footprint plus what the
// body and the local planner's margin keep the robot's centre away from it.
double goalRadius(const World& world) {
  double radius = world.mission.d_reach;
  if (const TargetObject* goal = world.object(world.mission.goal_object)) {
    Vec2 lo, hi;
    world.obstacles.at(goal->obstacle).bounds(lo, hi);
    radius += 0.5 * (hi - lo).norm() + Footprint().circumradius() + LocalPlannerConfig().safety_margin;
  }
  return radius;
}

template <class... Numbers>
std::string format(const char* pattern, Numbers... numbers) {
  char out[200];
  std::snprintf(out, sizeof(out), pattern, numbers...);
  return out;
}

}  // namespace

void applyMissionSeed(World& world, uint32_t seed, const MissionSeedChecks& checks) {
  const MissionVariation variation = world.mission.variation;
  if (!variation.any()) return;
  const World file_world = world;
  // The file's world without the seeded clutter: where a jittered start may stand.
  const bool jitter = variation.start_jitter != Vec2::Zero();
  const WorldRaster file_raster =
      jitter ? WorldRaster(file_world, checks.raster_resolution) : WorldRaster();
  std::string reason = "no draw was made";
  for (int draw = 0; draw < checks.max_draws; ++draw) {
    World w = file_world;
    Mission& m = w.mission;
    std::mt19937 start_rng(streamSeed(seed, draw, kStartPart));
    if (jitter) {
      // Within this draw, try a bounded number of points: the box may overlap obstacles.
      bool placed = false;
      for (int k = 0; k < 64 && !placed; ++k) {
        const Vec2 p = file_world.mission.start +
                       Vec2(uniform(start_rng, -variation.start_jitter.x(), variation.start_jitter.x()),
                            uniform(start_rng, -variation.start_jitter.y(), variation.start_jitter.y()));
        if (bodyClear(file_raster, p, checks.body_radius)) {
          m.start = p;
          placed = true;
        }
      }
      if (!placed) {
        reason = format("no start within +-%.1f m x +-%.1f m of mission.start keeps the robot's "
                        "body clear of obstacles and untraversable ground",
                        variation.start_jitter.x(), variation.start_jitter.y());
        continue;
      }
    }
    if (variation.start_yaw_jitter > 0.0)
      m.start_yaw = file_world.mission.start_yaw +
                    uniform(start_rng, -variation.start_yaw_jitter, variation.start_yaw_jitter);
    if (variation.seeded_clutter) {
      ClutterSpec clutter = *variation.seeded_clutter;
      clutter.seed = streamSeed(seed, draw, kClutterPart);
      scatterClutter(clutter, w);
    }
    if (variation.prior_goal_error) {
      std::mt19937 error_rng(streamSeed(seed, draw, kErrorPart));
      const double error =
          uniform(error_rng, variation.prior_goal_error->first, variation.prior_goal_error->second);
      try {
        m.prior_goal = placePrior(w, w.goalPosition(), error, streamSeed(seed, draw, kPriorPart));
      } catch (const std::invalid_argument& e) {
        reason = e.what();
        continue;
      }
    }
    const WorldRaster raster(w, checks.raster_resolution);
    if (!bodyClear(raster, m.start, checks.body_radius)) {
      reason = format("the seeded clutter covers the start (%.1f, %.1f)", m.start.x(), m.start.y());
      continue;
    }
    GeodesicConfig geodesic;
    geodesic.clearance = checks.path_clearance;
    const GeodesicPath path =
        GeodesicPlanner(raster, geodesic).shortestPath(m.start, w.goalPosition(), goalRadius(w));
    if (!path.reachable) {
      reason = format("no path from the start (%.1f, %.1f) reaches the goal keeping %.1f m "
                      "clearance", m.start.x(), m.start.y(), checks.path_clearance);
      continue;
    }
    world = std::move(w);
    return;
  }
  throw std::runtime_error("world '" + world.name + "', mission seed " + std::to_string(seed) +
                           ": no draw of the mission's variation (start_jitter, prior_goal_error, "
                           "procedural seed: from_mission) fits in " +
                           std::to_string(checks.max_draws) + " tries; last: " + reason);
}

}  // namespace wildos_sim
