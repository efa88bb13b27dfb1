#include "world_from_params.h"

#include <stdexcept>
#include <string>

#include "wildos_sim/world/mission_seed.h"
#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_loader.h"

namespace wildos_sim {

World worldFromParams(const ros::NodeHandle& pnh, uint32_t seed) {
  std::string world_file;
  pnh.param<std::string>("world", world_file, "");
  World world;
  if (world_file.rfind("procedural_", 0) == 0) {
    ProceduralSpec spec;
    spec.kind = world_file == "procedural_urban" ? ProceduralSpec::Kind::kUrban : ProceduralSpec::Kind::kOffRoad;
    spec.seed = seed;
    double side = spec.size.x(), width = 0.0;
    pnh.param("procedural_size", side, side);
    // A strip (e.g. 2.2 km x 200 m) for long drives: a square that long would not rasterise.
    pnh.param("procedural_width", width, width);
    spec.size = Vec2(side, width > 0.0 ? width : side);
    pnh.param("procedural_goal_distance", spec.goal_distance, spec.goal_distance);
    pnh.param("procedural_prior_goal_error", spec.prior_goal_error, 10.0);
    pnh.param("procedural_time_limit", spec.time_limit, spec.time_limit);  // [s] long drives
    world = generateWorld(spec);
  } else {
    world = loadWorld(world_file);
    // The file's optional per-seed start, g0 and clutter (none: the file's mission).
    applyMissionSeed(world, seed);
  }
  std::string goal_object;
  pnh.param<std::string>("goal_object", goal_object, "");
  if (goal_object.empty()) return world;
  try {
    setGoalObject(world, goal_object, seed);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("~goal_object: ") + e.what());
  }
  return world;
}

}  // namespace wildos_sim
