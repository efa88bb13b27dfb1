#include "results_json.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wildos_sim/mission/mission_metrics.h"

namespace wildos_sim {
namespace {

using nlohmann::json;

// nlohmann writes a non-finite double as null already; explicit, so that no reader depends on it.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json point(const Vec2& p) { return json::array({number(p.x()), number(p.y())}); }

json text(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

json vision(const VisionRecord& v) {
  return {{"source", v.source},
          {"oracle_level", v.source == "oracle" ? text(v.oracle_level) : json(nullptr)},
          {"explorfm_model", v.source == "explorfm" ? text(v.explorfm_model) : json(nullptr)}};
}

// A run is invalid when what it claims to measure did not happen: a vision model that never
// answered leaves a run without vision that would count as one with it.
std::vector<std::string> invalidReasons(const MissionLabels& labels) {
  std::vector<std::string> reasons;
  const auto maps = labels.stages.find("vision_maps");
  if (labels.vision.source == "explorfm" && (maps == labels.stages.end() || maps->second.answers == 0))
    reasons.push_back("the vision model never published vision maps (a refused model file?)");
  return reasons;
}

}  // namespace

json resultsJson(const World& world, const MissionReport& r, const GoalEstimateTrack& track,
                 const MissionLabels& labels) {
  json stages = json::object();
  for (const auto& [key, s] : labels.stages) stages[key] = {{"answers", s.answers}, {"timeouts", s.timeouts}};
  const std::vector<std::string> reasons = invalidReasons(labels);
  // The triangulation's part is written by GoalEstimateTrack (nulls for what never came).
  std::stringstream triangulation;
  track.writeJson(triangulation);
  const Mission& mission = world.mission;
  return {
      {"world", world.name},
      {"planner", labels.planner},
      {"seed", labels.seed},
      {"query", labels.query},
      {"goal_object", mission.goal_object},
      {"prior_goal", point(mission.prior_goal)},
      {"goal_position", point(world.goalPosition())},
      // mission.png spans this extent (x right, y up), for tools that draw on it.
      {"world_min", point(world.min)},
      {"world_max", point(world.max)},
      {"valid", reasons.empty()},
      {"invalid_reasons", reasons},
      {"vision", vision(labels.vision)},
      {"lockstep", {{"enabled", labels.lockstep}, {"timeout_s", labels.lockstep_timeout_s}, {"stages", stages}}},
      {"success", r.outcome == MissionOutcome::kSuccess},
      {"outcome", outcomeName(r.outcome)},
      {"time_s", number(r.time_s)},
      {"path_length_m", number(r.path_length_m)},
      {"shortest_path_m", number(r.shortest_path_m)},  // null: the goal is unreachable on the true world
      {"spl", number(r.spl)},                          // null: undefined (no shortest path)
      {"distance_to_goal_m", number(r.distance_to_goal_m)},
      {"stops", r.stops},
      {"reversals", r.reversals},
      {"guard_brakes", r.guard_brakes},
      {"compute_ms",
       {{"local_map", number(r.times.local_map_ms)},
        {"cameras", number(r.times.cameras_ms)},
        {"lidar", number(r.times.lidar_ms)},
        {"local_planner", number(r.times.local_planner_ms)},
        {"navgraph_update", number(labels.navgraph_update_ms)}}},
      {"triangulation", json::parse(triangulation)},
  };
}

void writeResultsJson(const std::string& path, const json& results) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    // ensure_ascii=false keeps UTF-8 names readable; invalid UTF-8 is replaced, not thrown on.
    out << results.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace wildos_sim
