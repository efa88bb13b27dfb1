// What a mission leaves behind: results.json (results_json.h) and mission.png (the map, the
// path, the last graph, the estimates), in the mission's output folder.
#pragma once

#include <string>

#include <wildos_msgs/NavGraph.h>

#include "results_json.h"

namespace wildos_sim {

void writeMissionOutput(const std::string& out_dir, const Simulation& sim, const GoalEstimateTrack& track,
                        const MissionLabels& labels, const wildos_msgs::NavGraph::ConstPtr& graph);

}  // namespace wildos_sim
