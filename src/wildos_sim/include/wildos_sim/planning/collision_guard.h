// CollisionGuard: the last check between the follower and the robot, like the
// collision monitor of a real robot's own stack. A command passes only if the
// robot, after obeying it for one step, can still brake to rest without its
// footprint touching an obstacle the local map knows; otherwise the robot
// brakes (a robot already over obstacle cells may move so that it overlaps no
// more of them: the way out). The braking from the next state is the one checked
// a step before, so as long as the map holds, the robot never drives into what it has seen —
// whatever path the follower tracks, and however late a new plan arrives.
#pragma once

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/planning/path_follower.h"
#include "wildos_sim/robot/unicycle.h"

namespace wildos_sim {

class CollisionGuard {
 public:
  // The braking is simulated in steps of dt, the simulator's own, so that the
  // poses checked are the poses the robot will take.
  explicit CollisionGuard(double dt) : dt_(dt) {}

  // cmd when it keeps a collision-free stop in reach of robot on map, else the
  // full brake {0, 0}.
  VelocityCommand admit(const Unicycle& robot, const VelocityCommand& cmd,
                        const wildos::LocalMap& map) const;

 private:
  // Whether robot, obeying cmd for one step and braking after it, keeps its
  // footprint off every known obstacle cell of map until it stands still.
  bool stopsClear(const Unicycle& robot, const VelocityCommand& cmd,
                  const wildos::LocalMap& map) const;

  double dt_;
};

// Whether the footprint at pose overlaps a cell of map that is known to be an
// obstacle. Unknown cells do not count: the planner keeps paths off them, and
// the guard answers for what the robot has seen.
bool touchesObstacle(const wildos::LocalMap& map, const Footprint& footprint,
                     const wildos::Pose2D& pose);
// How many known obstacle cells of map the footprint at pose overlaps.
int obstacleCellsUnder(const wildos::LocalMap& map, const Footprint& footprint,
                       const wildos::Pose2D& pose);

}  // namespace wildos_sim
