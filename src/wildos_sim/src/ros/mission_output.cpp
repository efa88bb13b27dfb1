#include "mission_output.h"

#include <iomanip>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <ros/console.h>

#include "wildos_sim/mission/mission_picture.h"

namespace wildos_sim {
namespace {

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
  const VisionRecord& v = labels.vision;
  caption << sim.world().name << " | " << labels.planner << " | '" << labels.query << "' | seed " << labels.seed
          << " | vision " << v.source << (v.source == "oracle" ? " " + v.oracle_level : "")
          << " | " << outcomeName(r.outcome) << " after " << std::fixed << std::setprecision(1) << r.time_s
          << " s, " << r.path_length_m << " m, SPL " << std::setprecision(2) << r.spl;
  d.caption = caption.str();
  return d;
}

}  // namespace

void writeMissionOutput(const std::string& out_dir, const Simulation& sim, const GoalEstimateTrack& track,
                        const MissionLabels& labels, const wildos_msgs::NavGraph::ConstPtr& graph) {
  try {
    writeResultsJson(out_dir + "/results.json", resultsJson(sim.world(), sim.report(), track, labels));
  } catch (const std::exception& e) {
    ROS_ERROR("wildos_sim: %s", e.what());
  }
  cv::imwrite(out_dir + "/mission.png", drawMission(sim.world(), sim.raster(), drawing(sim, track, labels, graph)));
  ROS_INFO("wildos_sim: wrote %s/results.json and %s/mission.png", out_dir.c_str(), out_dir.c_str());
}

}  // namespace wildos_sim
