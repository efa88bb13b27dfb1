// What a mission leaves behind: results.json (outcome, path, SPL, compute times, the goal
// estimates against the true object) and mission.png (the map, the path, the last graph,
// the estimates), in the mission's output folder.
#pragma once

#include <string>

#include <wildos_msgs/NavGraph.h>

#include "wildos_sim/mission/goal_estimate_track.h"
#include "wildos_sim/mission/simulation.h"

namespace wildos_sim {

struct MissionLabels {
  std::string planner, query;
  int seed = 0;
  double navgraph_update_ms = 0.0;  // mean over the graph updates heard
};

void writeMissionOutput(const std::string& out_dir, const Simulation& sim, const GoalEstimateTrack& track,
                        const MissionLabels& labels, const wildos_msgs::NavGraph::ConstPtr& graph);

}  // namespace wildos_sim
