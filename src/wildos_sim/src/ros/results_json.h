// results.json, the record of one mission: outcome, path, SPL, compute times, the goal
// estimates against the true object, which vision ran and whether a stage of the stack went
// silent. Built with nlohmann::json so that every name is escaped and every number is valid
// JSON (NaN and infinity become null). ROS-free, so that it is tested without a mission.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "wildos_sim/mission/goal_estimate_track.h"
#include "wildos_sim/mission/simulation.h"

namespace wildos_sim {

// One stage the lockstep waits for: how often it answered, and how often the lockstep gave
// up waiting for it and let time go on without it.
struct StageRecord {
  int answers = 0, timeouts = 0;
};

// Which vision produced the vision maps: "oracle" (the simulator's, at a degradation level),
// "explorfm" (a model file), or "none" (no stage reads vision, so none ran).
struct VisionRecord {
  std::string source = "oracle", oracle_level = "none", explorfm_model;
};

struct MissionLabels {
  std::string planner, query;
  int seed = 0;
  double navgraph_update_ms = 0.0;  // mean over the graph updates heard
  VisionRecord vision;
  bool lockstep = true;
  double lockstep_timeout_s = 0.0;
  std::map<std::string, StageRecord> stages;  // by key: "navgraph", "local_goal", "vision_maps"
};

nlohmann::json resultsJson(const World& world, const MissionReport& report, const GoalEstimateTrack& track,
                           const MissionLabels& labels);

// Writes resultsJson() to `path` through a temporary file renamed over it, so that a reader
// never sees half a record; throws std::runtime_error when it cannot.
void writeResultsJson(const std::string& path, const nlohmann::json& results);

}  // namespace wildos_sim
