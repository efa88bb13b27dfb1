// The mission's world from the node's parameters: a world file, or a procedural world
// ("procedural_off_road" / "procedural_urban") generated from the seed, a world file's
// mission varied by the seed where the file asks for it (mission_seed.h); ~goal_object asks
// for another object of the world as the goal (g0 moves with it).
#pragma once

#include <cstdint>

#include <ros/node_handle.h>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

// Throws std::exception with the reason when the world cannot be made.
World worldFromParams(const ros::NodeHandle& pnh, uint32_t seed);

}  // namespace wildos_sim
