// Procedural content for worlds, deterministic by seed: target objects, clutter scattered
// over a world file's area (trees, bushes, rocks), whole off-road or urban worlds, and the
// clearance-aware reachability check that guarantees a generated mission can be solved.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

// A closed interval to draw from; min == max gives a constant.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

// A named object to add to a world; its geometry becomes an Obstacle of kind kObject.
struct TargetSpec {
  enum class Shape { kCylinder, kBox, kSign };
  std::string name;
  Shape shape = Shape::kCylinder;
  Vec2 position = Vec2::Zero();
  double radius = 0.5;         // cylinder [m]
  Vec2 size = Vec2(1.2, 0.1);  // box and sign: length along yaw, width [m]
  double yaw = 0.0;            // [rad]
  double height = 1.0;         // [m]
  Eigen::Vector3f colour{0.95f, 0.45f, 0.10f};
};

// Plausible geometry for the paper's objects ("water tank", "orange flag", "garbage
// container", "golf cart", "sign"); any other name gets a 1 m grey box.
TargetSpec targetPreset(const std::string& name);

// Appends the object and its obstacle, each pointing at the other; returns the object index.
int addTargetObject(World& world, const TargetSpec& spec);

// Appends a trail as consecutive pieces of a few segments: the same ground as one long trail,
// but small bounding boxes keep rasterising a large world fast.
void addTrail(World& world, GroundClass ground, const std::vector<Vec2>& points, double width);

// Points along the arc from polar angle a0 to a1 [rad] about c of the ellipse with semi-axes
// `radii`, turned by yaw, no two more than `spacing` [m] apart.
std::vector<Vec2> sampleEllipseArc(const Vec2& c, const Vec2& radii, double yaw, double a0, double a1,
                                   double spacing);

// Appends a wall or fence through `points` as pieces sharing their end points, for the same
// reason; every piece copies `prototype` (kind, thickness, height, colour).
void addPolylineObstacle(World& world, const Obstacle& prototype, const std::vector<Vec2>& points);

// Hard negatives for ExploRFM's training frames (render_dataset): `count` grey fence rings or
// arcs (radius 6-22 m, 1.2-1.8 m high, as world files' fences are) that keep 4 m from the
// goal object (fewer where the world is too small for that). Returns the points of their
// polylines, which views may face.
std::vector<Vec2> addDistractorFences(World& world, int count, uint32_t seed);

// A band around a polyline that scattered clutter must leave free.
struct Corridor {
  std::vector<Vec2> points;
  double width = 4.0;  // [m], full width
};

// Clutter for a world file's `procedural:` block. Items go only where the ground is one of
// `on`, and keep the given distances [m] from the mission's start and goal, from trail
// edges, from obstacles already in the world and from the corridors.
struct ClutterSpec {
  uint32_t seed = 0;
  Vec2 area_min = Vec2::Zero(), area_max = Vec2::Zero();  // equal: the world's extent
  std::vector<GroundClass> on{GroundClass::kGrass, GroundClass::kDirt, GroundClass::kSand,
                              GroundClass::kMulch, GroundClass::kGravel};
  int tree_clusters = 0;
  Range trees_per_cluster{3, 8};
  Range cluster_radius{4, 8};
  Range tree_radius{0.15, 0.45};
  Range tree_height{5, 12};
  int bushes = 0;  // bush ground regions (circles)
  Range bush_radius{1.0, 2.5};
  int rocks = 0;
  Range rock_radius{0.2, 0.6};
  Range rock_height{0.3, 1.0};
  double clear_start = 5.0;
  double clear_goal = 5.0;
  double clear_trails = 1.5;
  double clear_obstacles = 1.5;
  std::vector<Corridor> corridors;
};

// The most items a `procedural:` block may ask for (tree clusters x their most trees, plus
// bushes and rocks): each is an obstacle every sensor and planner looks at.
constexpr double kMaxClutterItems = 1e5;

// Appends the clutter to `world` (obstacles after the existing ones, bush regions after the
// existing ground). Candidates that violate a keep-clear distance are dropped, so fewer items
// than asked may appear; the same spec and world always give the same result.
void scatterClutter(const ClutterSpec& spec, World& world);

// Can the robot get from the mission start to the goal keeping at least `clearance` [m] from
// every obstacle, untraversable ground and the extent's edge? The goal is reached within
// mission.d_reach of the goal object's footprint (the goal object itself does not count as
// an obstacle), or of the goal point. Checked on a grid of `resolution` [m] with margins
// that make a "yes" hold for the continuous world; a "no" can be wrong only where the way
// leads through an opening narrower than 2 * clearance + 4.3 * resolution.
bool goalReachable(const World& world, double clearance = 0.6, double resolution = 0.25);

// Length [m] of the shortest 8-connected grid path of goalReachable(), +infinity when there
// is none. Grid paths are at most ~8 % longer than the true shortest path.
double shortestPathLength(const World& world, double clearance = 0.6, double resolution = 0.25);

// A whole world generated by seed.
struct ProceduralSpec {
  enum class Kind {
    kOffRoad,  // grass and dirt, tree clusters, bushes, rocks, ponds, a winding dirt trail
    kUrban     // asphalt road grid, concrete pavements, buildings, parked cars, walls
  };
  Kind kind = Kind::kOffRoad;
  uint32_t seed = 1;
  Vec2 size = Vec2(200, 200);              // extent [m], centred on the origin
  double goal_distance = 100.0;            // straight-line start-goal distance [m]
  double prior_goal_error = 0.0;           // |g0 - goal| [m]
  std::string goal_object = "water tank";  // shaped by targetPreset()
  double density = 1.0;                    // scales the amount of clutter
  double clearance = 0.6;          // the start-goal connection keeps this [m] from obstacles
  double check_resolution = 0.25;  // grid of the connection check [m]
  double d_reach = 0.5;
  double time_limit = 900.0;
};

// The prior goal g0 for a goal: `error` [m] from it in a direction drawn from `seed`, uniform
// over the directions whose point lies inside the extent, on traversable ground and outside
// every obstacle. error <= 0 gives the goal itself. Throws std::invalid_argument when no
// direction fits.
Vec2 placePrior(const World& world, const Vec2& goal, double error, uint32_t seed);

// Makes the object named `goal_object` the mission's goal (the operator asks for another object
// of the same world): g0 moves to placePrior() around it, as far from it as the world's own g0
// lies from the world's own goal, in a direction drawn from `seed`. The world's own goal object
// leaves the mission unchanged. Throws std::invalid_argument naming the world's objects when
// `goal_object` is none of them.
void setGoalObject(World& world, const std::string& goal_object, uint32_t seed);

// Throws std::invalid_argument when the spec cannot be met (e.g. goal_distance does not fit
// the extent, or the size is more than kMaxRasterCells at 0.1 m). Start and goal lie on free traversable ground, goal_distance apart, with a
// connection that keeps `clearance`; the goal object stands at the goal and g0 lies
// prior_goal_error from it.
World generateWorld(const ProceduralSpec& spec);

}  // namespace wildos_sim
