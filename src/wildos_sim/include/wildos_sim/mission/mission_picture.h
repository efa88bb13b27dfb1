// Top-down picture of a mission: the true world (ground classes, obstacles,
// objects), the robot's trajectory, the final navigation graph in the paper's
// colours, the goal, the prior goal g0 and the goal estimates (a trail of small cyan
// marks, the last one larger: the paper's object-search figure).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "wildos_sim/world/world.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct GraphDrawing {
  std::vector<Vec2> free_nodes, frontier_nodes;
  std::vector<std::pair<Vec2, Vec2>> edges;
};

struct MissionDrawing {
  std::vector<Vec2> trajectory;
  GraphDrawing graph;
  std::optional<Vec2> estimate;  // triangulated goal, when there is one
  std::vector<Vec2> estimate_trail;  // every goal estimate in order: small cyan marks
  std::string caption;
};

// pixels_per_metre is lowered automatically so that the map stays below max_side pixels
// on its longer side. Below the map a footer of kFooterHeight pixels holds the legend and
// a scale bar; a north arrow stands in the map's top right corner (REP 103: y is north).
cv::Mat drawMission(const World& world, const WorldRaster& raster, const MissionDrawing& drawing,
                    double pixels_per_metre = 8.0, int max_side = 2400);

constexpr int kFooterHeight = 46;

// The scale bar's length [m]: 1, 2 or 5 times a power of ten, at most a quarter of the
// picture's width.
double scaleBarMetres(double width_m);

}  // namespace wildos_sim
