// SyntheticScene: a flat 2D world of obstacles (trees, rocks, walls, boxes) and
// non-occluding terrain patches, with a 2D ray-cast local map sensor. It feeds
// the navigation graph's tests, benchmark and demo with maps shaped like a
// robot's rolling elevation-mapping output (cells behind obstacles unknown).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/grid/local_map.h"

namespace wildos {

struct Circle {
  Eigen::Vector2d center;
  double radius;
};

// A wall or fence: a segment with a thickness.
struct Wall {
  Eigen::Vector2d a, b;
  double thickness;
};

// Ground that is seen but rated: traversability in [0, 1] (0 = water).
struct TerrainPatch {
  Eigen::Vector2d center;
  double radius;
  float traversability;
};

struct LocalMapSensor {
  double r_max = 10.0;       // r_max [m]: sensing radius
  double resolution = 0.1;   // [m]
  int size = 200;            // cells per side (2 r_max / resolution)
  double sensor_height = 0;  // unused in 2D; kept for the 3D simulator's contract
};

class SyntheticScene {
 public:
  std::vector<Circle> circles;
  std::vector<Wall> walls;
  std::vector<TerrainPatch> patches;

  bool occupied(const Eigen::Vector2d& p) const;
  float traversability(const Eigen::Vector2d& p) const;

  // A robot-centric map around `robot` whose origin is snapped to whole cells
  // (as elevation mapping moves its map). A cell is known when a ray from the
  // robot reaches it within r_max; the first obstacle cell on a ray is seen,
  // everything behind it stays unknown.
  LocalMap sense(const Eigen::Vector2d& robot, const LocalMapSensor& sensor,
                 float obstacle_threshold = 0.5f) const;

  // Trees of the given radius scattered with mean spacing `spacing` over the box
  // [lo, hi], none within `route_clearance` of the route. Deterministic in seed.
  static SyntheticScene forest(uint32_t seed, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                               double spacing, double tree_radius,
                               const std::vector<Eigen::Vector2d>& route,
                               double route_clearance);
};

// A meandering route of about `length` metres starting at the origin, heading +x.
std::vector<Eigen::Vector2d> meanderingRoute(double length, double amplitude, double wavelength);

// Points every `step` metres along a polyline.
std::vector<Eigen::Vector2d> resampleRoute(const std::vector<Eigen::Vector2d>& route, double step);

// Distance from p to the polyline.
double distanceToRoute(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& route);

// LocalMap -> nav_msgs/OccupancyGrid values (0 safe ... 100 lethal, -1 unknown).
std::vector<int8_t> toOccupancy(const LocalMap& map);

}  // namespace wildos
