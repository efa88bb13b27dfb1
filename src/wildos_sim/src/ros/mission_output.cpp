#include "mission_output.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <ros/console.h>

#include "wildos_sim/mission/mission_picture.h"

namespace wildos_sim {
namespace {

std::string jsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out;
}

void writeResultsJson(const std::string& path, const Simulation& sim, const GoalEstimateTrack& track,
                      const MissionLabels& labels) {
  const MissionReport r = sim.report();
  const Mission& mission = sim.world().mission;
  std::ofstream json(path);
  json << std::setprecision(6) << "{\n"
       << "  \"world\": \"" << sim.world().name << "\",\n"
       << "  \"planner\": \"" << labels.planner << "\",\n"
       << "  \"seed\": " << labels.seed << ",\n"
       << "  \"query\": \"" << jsonEscape(labels.query) << "\",\n"
       << "  \"goal_object\": \"" << jsonEscape(mission.goal_object) << "\",\n"
       << "  \"prior_goal\": [" << mission.prior_goal.x() << ", " << mission.prior_goal.y() << "],\n"
       << "  \"goal_position\": [" << sim.world().goalPosition().x() << ", " << sim.world().goalPosition().y() << "],\n"
       // mission.png spans this extent (x right, y up), for tools that draw on it.
       << "  \"world_min\": [" << sim.world().min.x() << ", " << sim.world().min.y() << "],\n"
       << "  \"world_max\": [" << sim.world().max.x() << ", " << sim.world().max.y() << "],\n"
       << "  \"success\": " << (r.outcome == MissionOutcome::kSuccess ? "true" : "false") << ",\n"
       << "  \"outcome\": \"" << outcomeName(r.outcome) << "\",\n"
       << "  \"time_s\": " << r.time_s << ",\n"
       << "  \"path_length_m\": " << r.path_length_m << ",\n"
       << "  \"shortest_path_m\": " << (std::isfinite(r.shortest_path_m) ? r.shortest_path_m : -1.0) << ",\n"
       << "  \"spl\": " << r.spl << ",\n"
       << "  \"distance_to_goal_m\": " << r.distance_to_goal_m << ",\n"
       << "  \"stops\": " << r.stops << ",\n"
       << "  \"reversals\": " << r.reversals << ",\n"
       << "  \"guard_brakes\": " << r.guard_brakes << ",\n"
       << "  \"compute_ms\": {\"local_map\": " << r.times.local_map_ms
       << ", \"cameras\": " << r.times.cameras_ms << ", \"lidar\": " << r.times.lidar_ms
       << ", \"local_planner\": " << r.times.local_planner_ms
       << ", \"navgraph_update\": " << labels.navgraph_update_ms << "},\n"
       << "  \"triangulation\": ";
  track.writeJson(json);
  json << "\n}\n";
}

MissionDrawing drawing(const Simulation& sim, const GoalEstimateTrack& track, const MissionLabels& labels,
                       const wildos_msgs::NavGraph::ConstPtr& graph) {
  MissionDrawing d;
  d.trajectory = sim.trajectory();
  for (const GoalEstimateTrack::Estimate& e : track.estimates()) d.estimate_trail.push_back(e.position);
  if (const auto last = track.last()) d.estimate = last->position;
  if (graph) {
    std::map<uint32_t, Vec2> at;
    for (const auto& n : graph->nodes) {
      const Vec2 p(n.position.x, n.position.y);
      at[n.id] = p;
      (n.is_frontier ? d.graph.frontier_nodes : d.graph.free_nodes).push_back(p);
    }
    for (const auto& e : graph->edges)
      if (at.count(e.source) && at.count(e.target)) d.graph.edges.emplace_back(at[e.source], at[e.target]);
  }
  const MissionReport r = sim.report();
  std::ostringstream caption;
  caption << sim.world().name << " | " << labels.planner << " | '" << labels.query << "' | seed " << labels.seed
          << " | " << outcomeName(r.outcome) << " after " << std::fixed << std::setprecision(1) << r.time_s
          << " s, " << r.path_length_m << " m, SPL " << std::setprecision(2) << r.spl;
  d.caption = caption.str();
  return d;
}

}  // namespace

void writeMissionOutput(const std::string& out_dir, const Simulation& sim, const GoalEstimateTrack& track,
                        const MissionLabels& labels, const wildos_msgs::NavGraph::ConstPtr& graph) {
  writeResultsJson(out_dir + "/results.json", sim, track, labels);
  cv::imwrite(out_dir + "/mission.png", drawMission(sim.world(), sim.raster(), drawing(sim, track, labels, graph)));
  ROS_INFO("wildos_sim: wrote %s/results.json and %s/mission.png", out_dir.c_str(), out_dir.c_str());
}

}  // namespace wildos_sim
