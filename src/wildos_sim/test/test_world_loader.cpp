#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_loader.h"
#include "wildos_sim/world/world_raster.h"

#ifndef WILDOS_SIM_WORLDS_DIR
#error "compile with -DWILDOS_SIM_WORLDS_DIR=\"<package>/worlds\""
#endif

using namespace wildos_sim;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kClearance = 0.6;  // the robot's clearance every scenario must allow

World scenario(const std::string& name) {
  return loadWorld(std::string(WILDOS_SIM_WORLDS_DIR) + "/" + name + ".yaml");
}

double pathLength(const World& w, double clearance = kClearance) {
  return shortestPathLength(w, clearance, 0.1);
}

// The message of the error that parsing `yaml` throws, or "" if it parses.
std::string errorOf(const std::string& yaml) {
  try {
    parseWorld(yaml, "bad.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader =
    "name: t\n"                                    // 1
    "extent: {min: [-20, -20], max: [20, 20]}\n";  // 2
const std::string kMission =
    "mission:\n"
    "  start: [-15, -15]\n"
    "  goal_point: [15, 15]\n";

bool blockedByAnyObstacle(const World& w, const Vec2& p) {
  return std::any_of(w.obstacles.begin(), w.obstacles.end(),
                     [&](const Obstacle& o) { return o.footprintContains(p); });
}

// Does the straight segment run through an obstacle footprint?
bool segmentHitsObstacle(const World& w, const Vec2& a, const Vec2& b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int k = 0; k <= n; ++k)
    if (blockedByAnyObstacle(w, a + (b - a) * k / n)) return true;
  return false;
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

// Fence pieces grouped into rings: pieces that share an end point belong together.
std::vector<std::vector<const Obstacle*>> fenceRings(const World& w) {
  std::vector<std::vector<const Obstacle*>> rings;
  for (const Obstacle& o : w.obstacles) {
    if (o.kind != ObstacleKind::kFence) continue;
    std::vector<size_t> joined;
    for (size_t r = 0; r < rings.size(); ++r)
      for (const Obstacle* p : rings[r])
        if ((p->points.front() - o.points.back()).norm() < 1e-9 ||
            (p->points.back() - o.points.front()).norm() < 1e-9) {
          joined.push_back(r);
          break;
        }
    if (joined.empty()) {
      rings.push_back({&o});
      continue;
    }
    rings[joined[0]].push_back(&o);
    for (size_t k = joined.size(); k-- > 1;) {
      rings[joined[0]].insert(rings[joined[0]].end(), rings[joined[k]].begin(),
                              rings[joined[k]].end());
      rings.erase(rings.begin() + joined[k]);
    }
  }
  return rings;
}

// The closest pair of points between two fence rings (centre lines).
std::pair<Vec2, Vec2> closestPoints(const std::vector<const Obstacle*>& a,
                                    const std::vector<const Obstacle*>& b) {
  std::pair<Vec2, Vec2> best;
  double d = 1e18;
  for (const Obstacle* p : a)
    for (const Vec2& q : p->points)
      for (const Obstacle* o : b)
        for (const Vec2& r : o->points)
          if ((q - r).norm() < d) d = (q - r).norm(), best = {q, r};
  return best;
}

Obstacle fence(const std::vector<Vec2>& points) {
  Obstacle f;
  f.kind = ObstacleKind::kFence;
  f.shape = Obstacle::Shape::kPolyline;
  f.points = points;
  f.thickness = 0.15;
  return f;
}

}  // namespace

// ---------------------------------------------------------------- every world file

TEST(WorldLoader, LoadsEveryWorldFileAsASolvableMission) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(WILDOS_SIM_WORLDS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    World w;
    ASSERT_NO_THROW(w = loadWorld(entry.path().string()));
    EXPECT_EQ(w.name, entry.path().stem().string());
    // Each scenario has a named target object at its goal, linked to its obstacle.
    const TargetObject* goal = w.object(w.mission.goal_object);
    ASSERT_NE(goal, nullptr);
    for (size_t i = 0; i < w.objects.size(); ++i) {
      const Obstacle& o = w.obstacles.at(w.objects[i].obstacle);
      EXPECT_EQ(o.kind, ObstacleKind::kObject);
      EXPECT_EQ(o.object, static_cast<int>(i));
    }
    EXPECT_FALSE(WorldRaster(w, 0.1).blockedAt(w.mission.start));
    EXPECT_TRUE(goalReachable(w, kClearance, 0.1))
        << "no way with " << kClearance << " m clearance";
  }
  EXPECT_GE(files, 6);
}

TEST(WorldLoader, ParsesTheCompleteExampleOfTheFormatDocument) {
  std::ifstream doc(std::string(WILDOS_SIM_WORLDS_DIR) + "/../docs/WORLD_FORMAT.md");
  ASSERT_TRUE(doc) << "docs/WORLD_FORMAT.md not found";
  const std::string text((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  const size_t section = text.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const size_t begin = text.find("```yaml\n", section) + 8;
  const std::string yaml = text.substr(begin, text.find("```", begin) - begin);
  World w;
  ASSERT_NO_THROW(w = parseWorld(yaml, "WORLD_FORMAT.md")) << yaml;
  EXPECT_EQ(w.objects.size(), 3u);
  EXPECT_GT(w.obstacles.size(), 10u);  // with the procedural trees and rocks
  EXPECT_TRUE(goalReachable(w, kClearance, 0.1));
}

// ---------------------------------------------------------------- the paper's scenes

TEST(Scenarios, OpenFieldHasTheFlagFortyMetresAhead) {
  const World w = scenario("open_field");
  EXPECT_NEAR((w.goalPosition() - w.mission.start).norm(), 40.0, 1e-9);
  EXPECT_LT(pathLength(w), 42.0);
}

TEST(Scenarios, FenceCorridorIsNarrowAndIsTheShortWayPastTheFence) {
  World w = scenario("fence_corridor");
  const auto rings = fenceRings(w);
  ASSERT_EQ(rings.size(), 2u);
  // ~3 m between the fence lines, and the robot starts ~50 m in front of the fence.
  const auto [p, q] = closestPoints(rings[0], rings[1]);
  EXPECT_GT((p - q).norm(), 2.5);
  EXPECT_LT((p - q).norm(), 3.5);
  double nearest = 1e18;
  for (const Obstacle& o : w.obstacles)
    for (const Vec2& v : o.points) nearest = std::min(nearest, (v - w.mission.start).norm());
  EXPECT_NEAR(nearest, 50.0, 3.0);
  // The goal lies behind the fence: the straight line runs into it.
  EXPECT_TRUE(segmentHitsObstacle(w, w.mission.start, w.goalPosition()));
  // Closing the corridor makes the way clearly longer.
  const double through = pathLength(w);
  const Vec2 u = (q - p).normalized();
  w.obstacles.push_back(fence({p - 0.5 * u, q + 0.5 * u}));
  EXPECT_GT(pathLength(w), through + 10.0);
  // A tri-fork of trails after the corridor, one branch ending by the goal.
  std::map<std::pair<double, double>, int> starts;
  bool branch_to_goal = false;
  for (const GroundRegion& r : w.ground) {
    if (r.shape != GroundRegion::Shape::kTrail) continue;
    ++starts[{r.points.front().x(), r.points.front().y()}];
    branch_to_goal |= (r.points.back() - w.goalPosition()).norm() < 5.0;
  }
  EXPECT_TRUE(
      std::any_of(starts.begin(), starts.end(), [](const auto& s) { return s.second == 3; }));
  EXPECT_TRUE(branch_to_goal);
}

TEST(Scenarios, DeadEndCarClosesTheShortBranchWhateverTheClearance) {
  const World w = scenario("dead_end");
  const double around = pathLength(w);
  // Without the car and its fence the left branch would be much shorter.
  World open = w;
  const auto car = std::find_if(open.obstacles.begin(), open.obstacles.end(),
                                [](const Obstacle& o) { return o.kind == ObstacleKind::kCar; });
  ASSERT_NE(car, open.obstacles.end());
  const Vec2 at = car->center;
  open.obstacles.erase(
      std::remove_if(open.obstacles.begin(), open.obstacles.end(),
                     [&](const Obstacle& o) {
                       return o.object < 0 &&
                              (o.kind == ObstacleKind::kCar ||
                               (o.kind == ObstacleKind::kFence &&
                                segmentDistance(at, o.points.front(), o.points.back()) < 3.0));
                     }),
      open.obstacles.end());
  for (size_t k = 0; k < open.obstacles.size(); ++k)
    if (open.obstacles[k].object >= 0)
      open.objects[open.obstacles[k].object].obstacle = static_cast<int>(k);
  const double short_way = pathLength(open);
  EXPECT_GT(around, short_way + 20.0);
  // Even a robot a quarter of the size finds no way past the car.
  EXPECT_GT(pathLength(w, 0.15), short_way + 15.0);
  // The short branch is the one better aligned with the goal.
  EXPECT_LT(w.goalPosition().x(), w.mission.start.x() - 5.0);
  EXPECT_LT(at.x(), w.mission.start.x());
}

TEST(Scenarios, UrbanBlockRoadIsClosedSoTheWayLeadsThroughTheAlley) {
  const World w = scenario("urban_block");
  const double detour = pathLength(w);
  World open = w;
  // Remove the blockage: the fence across the road and the car parked against it.
  open.obstacles.erase(
      std::remove_if(open.obstacles.begin(), open.obstacles.end(),
                     [](const Obstacle& o) {
                       return o.kind == ObstacleKind::kFence ||
                              (o.kind == ObstacleKind::kCar && std::abs(o.yaw) < 1e-9);
                     }),
      open.obstacles.end());
  for (size_t k = 0; k < open.obstacles.size(); ++k)
    if (open.obstacles[k].object >= 0)
      open.objects[open.obstacles[k].object].obstacle = static_cast<int>(k);
  const double straight = pathLength(open);
  EXPECT_NEAR(straight, (w.goalPosition() - w.mission.start).norm(), 6.0);
  EXPECT_GT(detour, straight + 40.0);
  // And the goal is enclosed by buildings: from a point just outside the road, nothing.
  EXPECT_TRUE(segmentHitsObstacle(w, w.mission.start, w.goalPosition()));
}

TEST(Scenarios, BehindBuildingGoalNeedsAWayRoundTheBuilding) {
  const World w = scenario("behind_building");
  const double straight = (w.goalPosition() - w.mission.start).norm();
  EXPECT_TRUE(segmentHitsObstacle(w, w.mission.start, w.goalPosition()));
  bool building = false;
  const Vec2 mid = 0.5 * (w.mission.start + w.goalPosition());
  for (const Obstacle& o : w.obstacles)
    building |= o.kind == ObstacleKind::kBuilding && o.footprintContains(mid);
  EXPECT_TRUE(building);
  EXPECT_GT(pathLength(w), 1.3 * straight);
}

TEST(Scenarios, ObjectSearchGoesAbout150mFromTheAlleyToTheSignWithG0Off) {
  const World w = scenario("object_search");
  const TargetObject* sign = w.object(w.mission.goal_object);
  ASSERT_NE(sign, nullptr);
  EXPECT_NE(sign->name.find("sign"), std::string::npos);
  const Obstacle& board = w.obstacles[sign->obstacle];
  EXPECT_EQ(board.shape, Obstacle::Shape::kBox);
  EXPECT_LE(board.half_size.y(), 0.1);
  EXPECT_GE(board.height, 2.0);
  const double length = pathLength(w);
  EXPECT_GT(length, 135.0);
  EXPECT_LT(length, 170.0);
  const Vec2 off = w.mission.prior_goal - sign->position;
  EXPECT_GE(off.norm(), 15.0);
  EXPECT_LE(off.norm(), 20.0);
  EXPECT_LT(off.x(), 0.0);  // north-west of the sign
  EXPECT_GT(off.y(), 0.0);
  // The start is in an alley: buildings close by on both sides, open ahead.
  const Vec2 s = w.mission.start;
  const Vec2 ahead(std::cos(w.mission.start_yaw), std::sin(w.mission.start_yaw));
  const Vec2 side(-ahead.y(), ahead.x());
  EXPECT_TRUE(segmentHitsObstacle(w, s, s + 4.0 * side));
  EXPECT_TRUE(segmentHitsObstacle(w, s, s - 4.0 * side));
  EXPECT_FALSE(segmentHitsObstacle(w, s, s + 20.0 * ahead));
  EXPECT_GE(w.objects.size(), 3u);  // distractors for the open-vocabulary search
}

// ---------------------------------------------------------------- another goal object (a query)

TEST(GoalObject, MovesTheGoalAndPlacesG0AsFarFromItAsTheWorldsOwnG0) {
  const World own = scenario("object_search");
  const double error = (own.mission.prior_goal - own.goalPosition()).norm();
  EXPECT_NEAR(error, 17.7, 0.05);
  for (const TargetObject& target : own.objects) {
    if (target.name == own.mission.goal_object) continue;
    std::set<std::pair<double, double>> directions;
    for (uint32_t seed = 1; seed <= 6; ++seed) {
      World w = own;
      setGoalObject(w, target.name, seed);
      EXPECT_EQ(w.mission.goal_object, target.name);
      EXPECT_EQ(w.goalPosition(), target.position);
      const Vec2 g0 = w.mission.prior_goal;
      EXPECT_NEAR((g0 - target.position).norm(), error, 1e-9) << target.name;
      EXPECT_TRUE(g0.x() >= w.min.x() && g0.y() >= w.min.y() && g0.x() <= w.max.x() &&
                  g0.y() <= w.max.y()) << target.name << " seed " << seed;
      EXPECT_FALSE(blockedByAnyObstacle(w, g0)) << target.name << " seed " << seed;
      EXPECT_TRUE(isTraversable(w.groundAt(g0)));
      EXPECT_EQ(w.mission.start, own.mission.start);  // the rest of the mission stays
      EXPECT_EQ(w.mission.time_limit, own.mission.time_limit);
      World again = own;
      setGoalObject(again, target.name, seed);
      EXPECT_EQ(again.mission.prior_goal, g0) << "the same seed must give the same g0";
      directions.insert({g0.x(), g0.y()});
    }
    EXPECT_GE(directions.size(), 4u) << target.name << ": the seed does not choose the direction";
  }
}

TEST(GoalObject, TheWorldsOwnGoalObjectChangesNothing) {
  World w = scenario("object_search");
  const Mission before = w.mission;
  setGoalObject(w, before.goal_object, 5);
  EXPECT_EQ(w.mission.goal_object, before.goal_object);
  EXPECT_EQ(w.mission.prior_goal, before.prior_goal);
}

TEST(GoalObject, AnUnknownNameIsAnErrorThatNamesTheObjects) {
  World w = scenario("object_search");
  try {
    setGoalObject(w, "water tank", 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'water tank'"), std::string::npos) << what;
    for (const TargetObject& o : w.objects)
      EXPECT_NE(what.find("'" + o.name + "'"), std::string::npos) << what;
  }
  EXPECT_EQ(w.mission.goal_object, "red sign with a logo");  // unchanged
}

// ---------------------------------------------------------------- errors

TEST(WorldLoader, NamesTheFileAndLineOfEachError) {
  // Each body follows the two header lines (so its first line is line 3) and, unless it
  // has its own, is followed by a valid mission.
  struct Case {
    std::string body;
    int line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {R"(ground:
  - {class: lava, shape: circle, center: [0, 0], radius: 2}
)",
       4, "unknown ground class 'lava'"},
      {R"(obstacles:
  - {kind: tree, center: [1, 1], radius: 0.3}
  - {kind: boulder, center: [0, 0], radius: 1}
)",
       5, "unknown obstacle kind 'boulder'"},
      {R"(obstacles:
  - kind: rock
    radius: 0.5
)",
       4, "needs 'center'"},
      {R"(obstacles:
  - kind: rock
    center: [0, 0]
    radius: big
)",
       6, "radius must be a number"},
      {R"(obstacles:
  - kind: rock
    center: [0, 0, 3]
    radius: 1
)",
       5, "must be a pair"},
      {R"(objects:
  - {name: water tank, shape: cylinder, position: [5, 5], radius: 1, height: 2}
mission:
  start: [0, 0]
  goal_object: golf cart
)",
       7, "goal_object 'golf cart' names no object (objects: 'water tank')"},
      {R"(ground:
  - class: sand
    shape: polygon
    points: [[0, 0], [1, 1]]
)",
       6, "at least 3 points"},
      {R"(obstacles:
  - {kind: building, center: [0, 0], size: [-4, 3], height: 5}
)",
       4, "greater than 0"},
      {R"(obstacles:
  - {kind: wall, points: [[0, 0], [3, 0]], height: -2}
)",
       4, "height must be greater than 0"},
      {R"(obstacles:
  - {kind: tree, center: [1, 1], radious: 0.3}
)",
       4, "unknown key 'radious'"},
      {R"(obstacles:
  - kind: tree
    center: [1, 1]
    radius: 0.3
    radius: 0.4
)",
       7, "duplicate key 'radius'"},
      {R"(obstacles:
  - {kind: tree, center: [1, 1], radius: 0.3, color: red}
)",
       4, "did you mean 'colour'"},
      {R"(obstacles:
  - {kind: car, center: [1, 1], colour: [1.2, 0, 0]}
)",
       4, "in 0..1"},
      {R"(obstacles:
  - kind: fence
    shape: circle
    center: [0, 0]
    radius: 5
    gaps: [[0, 200], [190, 360]]
)",
       8, "no fence standing"},
      {R"(obstacles:
  - {kind: fence, shape: circle, center: [0, 0], radius: 5, gaps: [[30, 30]]}
)",
       4, "non-zero angle"},
      {R"(obstacles:
  - {kind: fence, shape: hexagon, center: [0, 0]}
)",
       4, "unknown obstacle shape 'hexagon'"},
      {R"(objects:
  - {name: flag, shape: cylinder, position: [5, 5], radius: 1, height: 2}
  - {name: flag, shape: box, position: [3, 5], size: [1, 1], height: 2}
)",
       5, "a second object named 'flag'"},
      {R"(obstacles:
  - {kind: building, center: [-15, -15], size: [4, 4], height: 5}
)",
       6, "mission.start lies inside an obstacle (building)"},
      {R"(ground:
  - {class: water, shape: circle, center: [-15, -15], radius: 3}
)",
       6, "untraversable ground (water)"},
      {R"(ground:
  - {class: dirt, shape: trail, points: [[0, 0], [5, 5]]}
)",
       4, "needs 'width'"},
      {R"(procedural:
  seed: 1
  rocks: {count: many}
)",
       5, "count must be a whole number"},
      {R"(procedural:
  seed: 1
  tree_clusters: {count: 3, trees_per_cluster: [5, 2]}
)",
       5, "min <= max"},
      {R"(obstacles:
  - {kind: tree, center: [1, 1], radius: 0.3
)",
       5, "YAML syntax"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  goal_object: x
)",
       5, "not both"},
      {R"(mission:
  start: [0, 0]
)",
       4, "needs 'goal_object' or 'goal_point'"},
      {R"(mission:
  start: [30, 0]
  goal_point: [1, 1]
)",
       4, "outside the extent"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  d_reach: 0
)",
       6, "d_reach must be greater than 0"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  start_jitter: [2, 2]
)",
       6, "start_jitter must be [dx, dy, dyaw_deg]"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  start_jitter: [2, -1, 10]
)",
       6, "start_jitter dy must not be negative"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  prior_goal: [2, 2]
  prior_goal_error: [15, 30]
)",
       7, "prior_goal (g0 fixed) or prior_goal_error (g0 drawn per seed), not both"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  prior_goal_error: [30, 15]
)",
       6, "min <= max"},
      {R"(procedural:
  seed: from_the_mission
  rocks: {count: 3}
)",
       4, "seed (or from_mission) must be a whole number"},
      // The goal is checked as the start is: on traversable ground, outside obstacles, and
      // some way must lead to it.
      {R"(ground:
  - {class: water, shape: circle, center: [10, 10], radius: 3}
objects:
  - {name: flag, shape: cylinder, position: [10, 10], radius: 0.3, height: 1}
mission:
  start: [-15, -15]
  goal_object: flag
)",
       9, "goal_object 'flag' stands on untraversable ground (water)"},
      {R"(obstacles:
  - {kind: building, center: [10, 10], size: [6, 6], height: 5}
objects:
  - {name: flag, shape: cylinder, position: [10, 10], radius: 0.3, height: 1}
mission:
  start: [-15, -15]
  goal_object: flag
)",
       9, "goal_object 'flag' stands inside an obstacle (building)"},
      {R"(obstacles:
  - {kind: fence, shape: circle, center: [10, 10], radius: 4}
objects:
  - {name: flag, shape: cylinder, position: [10, 10], radius: 0.3, height: 1}
mission:
  start: [-15, -15]
  goal_object: flag
)",
       9, "no way leads from mission.start to the goal"},
      {R"(obstacles:
  - {kind: fence, shape: circle, center: [10, 10], radius: 4}
mission:
  start: [-15, -15]
  goal_point: [10, 10]
)",
       7, "no way leads from mission.start to the goal"},
      {R"(mission:
  start: [0, 0]
  goal_point: [1, 1]
  prior_goal: [30, 0]
)",
       6, "prior_goal lies outside the extent"},
  };
  for (const Case& c : cases) {
    const bool has_mission = c.body.find("mission:") != std::string::npos;
    const std::string yaml = kHeader + c.body + (has_mission ? "" : kMission);
    const std::string what = errorOf(yaml);
    EXPECT_EQ(what.rfind("bad.yaml:" + std::to_string(c.line) + ": ", 0), 0u)
        << "expected line " << c.line << " for\n"
        << yaml << "\ngot: " << what;
    EXPECT_NE(what.find(c.says), std::string::npos) << "expected '" << c.says << "', got: " << what;
  }
  // Errors in the header itself, and an empty file.
  EXPECT_EQ(errorOf("name: t\nextent: {min: [0, 0], max: [-5, 10]}\n" + kMission)
                .rfind("bad.yaml:2: ", 0),
            0u);
  EXPECT_NE(errorOf("name: t\n" + kMission).find("bad.yaml:1: the world needs 'extent'"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("bad.yaml:0: the world file is empty"), std::string::npos);
}

// Worlds that would ask for more memory than any machine has are refused by name, before
// anything their size is allocated.
TEST(WorldLoader, RefusesWorldsTooLargeForMemoryNamingTheLimit) {
  const std::string huge = errorOf("name: t\nextent: {min: [-1000000, -1000000], max: [1000000, 1000000]}\n" + kMission);
  EXPECT_EQ(huge.rfind("bad.yaml:2: ", 0), 0u) << huge;
  EXPECT_NE(huge.find("kMaxRasterCells"), std::string::npos) << huge;
  // A 4 km long strip is within the limit (4e7 cells).
  EXPECT_EQ(errorOf("name: t\nextent: {min: [-2000, -50], max: [2000, 50]}\n"
                    "mission: {start: [0, 0], goal_point: [5, 5]}\n"),
            "");
  const std::string clutter = errorOf(kHeader + "procedural:\n  seed: 1\n"
                                      "  tree_clusters: {count: 1000, trees_per_cluster: [2, 200]}\n" + kMission);
  EXPECT_EQ(clutter.rfind("bad.yaml:4: ", 0), 0u) << clutter;
  EXPECT_NE(clutter.find("kMaxClutterItems"), std::string::npos) << clutter;
}

TEST(WorldLoader, ReadsTheSeedVariationKeys) {
  const World w = parseWorld(kHeader +
                                 "procedural:\n  seed: from_mission\n  rocks: {count: 5}\n"
                                 "mission:\n  start: [-15, -15]\n  goal_point: [15, 15]\n"
                                 "  start_jitter: [2, 1.5, 30]\n  prior_goal_error: [15, 30]\n",
                             "seeded.yaml");
  const MissionVariation& v = w.mission.variation;
  EXPECT_TRUE(v.any());
  EXPECT_EQ(v.start_jitter, Vec2(2.0, 1.5));
  EXPECT_NEAR(v.start_yaw_jitter, 30.0 * kPi / 180.0, 1e-12);
  ASSERT_TRUE(v.prior_goal_error);
  EXPECT_EQ(v.prior_goal_error->first, 15.0);
  EXPECT_EQ(v.prior_goal_error->second, 30.0);
  ASSERT_TRUE(v.seeded_clutter);
  EXPECT_EQ(v.seeded_clutter->rocks, 5);
  // The clutter waits for the mission seed: the file's world has none of it.
  EXPECT_TRUE(w.obstacles.empty());
  // Without the keys there is no variation, and a numbered seed scatters at once.
  const World plain = parseWorld(kHeader + "procedural:\n  seed: 3\n  rocks: {count: 5}\n" + kMission,
                                 "plain.yaml");
  EXPECT_FALSE(plain.mission.variation.any());
  EXPECT_FALSE(plain.obstacles.empty());
}

TEST(WorldLoader, NamesAFileItCannotOpen) {
  try {
    loadWorld("/nonexistent/world.yaml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/world.yaml:0: ", 0), 0u) << e.what();
  }
}

// ---------------------------------------------------------------- geometry

TEST(WorldLoader, LeavesTheGapsOfAFenceRingOpen) {
  const std::string yaml =
      kHeader +
      "obstacles:\n"
      "  - {kind: fence, shape: circle, center: [0, 0], radius: 10, gaps: [[80, 100], [350, 10]]}\n"
      "mission:\n  start: [0, 0]\n  goal_point: [18, 18]\n";
  const World w = parseWorld(yaml, "ring.yaml");
  const WorldRaster raster(w, 0.1);
  auto onRing = [](double deg) -> Vec2 {
    return 10.0 * Vec2(std::cos(deg * kPi / 180), std::sin(deg * kPi / 180));
  };
  for (double open : {90.0, 85.0, 95.0, 0.0, 355.0, 5.0}) {
    EXPECT_FALSE(blockedByAnyObstacle(w, onRing(open))) << open << " deg";
    EXPECT_FALSE(raster.blockedAt(onRing(open))) << open << " deg";
  }
  for (double closed : {20.0, 45.0, 70.0, 110.0, 180.0, 270.0, 340.0})
    EXPECT_TRUE(raster.blockedAt(onRing(closed))) << closed << " deg";
  // Every point on the ring, no more than 0.5 m apart, two separate arcs.
  for (const Obstacle& o : w.obstacles) {
    ASSERT_EQ(o.shape, Obstacle::Shape::kPolyline);
    for (size_t i = 0; i < o.points.size(); ++i) {
      EXPECT_NEAR(o.points[i].norm(), 10.0, 1e-9);
      if (i > 0) {
        EXPECT_LE((o.points[i] - o.points[i - 1]).norm(), 0.5 + 1e-9);
      }
    }
  }
  EXPECT_EQ(fenceRings(w).size(), 2u);
  EXPECT_TRUE(goalReachable(w, kClearance, 0.1));  // out through a gap

  // Overlapping gaps, one across 0 deg, merge: 350..40 swallows 10..20.
  const World merged = parseWorld(
      kHeader +
          "obstacles:\n  - {kind: fence, shape: circle, center: [0, 0], radius: 10, gaps: [[10, "
          "20], [350, 40]]}\n" +
          kMission,
      "merged.yaml");
  EXPECT_FALSE(blockedByAnyObstacle(merged, onRing(30)));
  EXPECT_FALSE(blockedByAnyObstacle(merged, onRing(355)));
  EXPECT_TRUE(blockedByAnyObstacle(merged, onRing(45)));
  EXPECT_TRUE(blockedByAnyObstacle(merged, onRing(345)));
  EXPECT_EQ(fenceRings(merged).size(), 1u);

  // A ring without gaps is closed: from inside it no way leads out, and the loader refuses
  // that mission.
  const std::string ring = kHeader + "obstacles:\n  - {kind: fence, shape: circle, center: [0, 0], radius: 10}\n";
  EXPECT_NE(errorOf(ring + "mission:\n  start: [0, 0]\n  goal_point: [18, 18]\n").find("no way leads"),
            std::string::npos);
  const World closed = parseWorld(ring + "mission:\n  start: [-18, -18]\n  goal_point: [18, 18]\n", "closed.yaml");
  World inside = closed;
  inside.mission.start = Vec2(0, 0);
  EXPECT_FALSE(goalReachable(inside, 0.05, 0.05));
  EXPECT_EQ(closed.obstacles.front().points.front(), closed.obstacles.back().points.back());
}

TEST(WorldLoader, MeasuresGapsOfATurnedEllipseFromItsCentre) {
  // Major axis 12 m along y (yaw 90 deg); the gap at 80..100 deg opens the north end.
  const World w = parseWorld(kHeader +
                                 "obstacles:\n"
                                 "  - {kind: wall, shape: ellipse, center: [0, 0], radii: [12, 6], "
                                 "yaw_deg: 90, thickness: 0.3, gaps: [[80, 100]]}\n"
                                 "mission:\n  start: [0, 0]\n  goal_point: [0, 18]\n",
                             "ellipse.yaml");
  EXPECT_FALSE(blockedByAnyObstacle(w, Vec2(0, 12)));
  EXPECT_TRUE(blockedByAnyObstacle(w, Vec2(0, -12)));
  EXPECT_TRUE(blockedByAnyObstacle(w, Vec2(6, 0)));
  EXPECT_TRUE(blockedByAnyObstacle(w, Vec2(-6, 0)));
  EXPECT_FALSE(blockedByAnyObstacle(w, Vec2(0, 0)));
  for (const Obstacle& o : w.obstacles) {
    EXPECT_EQ(o.kind, ObstacleKind::kWall);
    for (size_t i = 1; i < o.points.size(); ++i)
      EXPECT_LE((o.points[i] - o.points[i - 1]).norm(), 0.5 + 1e-9);
  }
  EXPECT_TRUE(goalReachable(w, kClearance, 0.1));
}

TEST(WorldLoader, TurnsObjectsIntoObstacles) {
  const World w =
      parseWorld(kHeader +
                     "objects:\n"
                     "  - {name: water tank, shape: cylinder, position: [5, 5], radius: 1.2, "
                     "height: 2.5, colour: white}\n"
                     "  - {name: golf cart, shape: box, position: [-5, 5], size: [2.4, 1.3], "
                     "yaw_deg: 90, height: 1.8}\n"
                     "  - {name: red sign, shape: sign, position: [0, -8], yaw_deg: 30}\n"
                     "mission:\n  start: [0, 0]\n  goal_object: golf cart\n",
                 "objects.yaml");
  ASSERT_EQ(w.objects.size(), 3u);
  ASSERT_EQ(w.obstacles.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const TargetObject& t = w.objects[i];
    const Obstacle& o = w.obstacles.at(t.obstacle);
    EXPECT_EQ(o.kind, ObstacleKind::kObject);
    EXPECT_EQ(o.object, static_cast<int>(i));
    EXPECT_TRUE(o.footprintContains(t.position));
    EXPECT_DOUBLE_EQ(t.height, o.height);
  }
  const Obstacle& tank = w.obstacles[w.objects[0].obstacle];
  EXPECT_EQ(tank.shape, Obstacle::Shape::kCylinder);
  EXPECT_DOUBLE_EQ(tank.radius, 1.2);
  EXPECT_TRUE(tank.colour.isApprox(Eigen::Vector3f(0.95f, 0.95f, 0.95f)));
  const Obstacle& cart = w.obstacles[w.objects[1].obstacle];
  EXPECT_NEAR(cart.yaw, kPi / 2, 1e-12);               // degrees in the file, radians inside
  EXPECT_TRUE(cart.footprintContains(Vec2(-5, 6.1)));  // its 2.4 m run north-south
  EXPECT_FALSE(cart.footprintContains(Vec2(-6.1, 5)));
  const Obstacle& sign = w.obstacles[w.objects[2].obstacle];
  EXPECT_DOUBLE_EQ(sign.half_size.x(), 0.6);  // the default board: 1.2 x 0.1 x 2.2 m
  EXPECT_DOUBLE_EQ(sign.half_size.y(), 0.05);
  EXPECT_DOUBLE_EQ(sign.height, 2.2);
  EXPECT_NEAR(sign.yaw, kPi / 6, 1e-12);
  EXPECT_EQ(w.goalPosition(), Vec2(-5, 5));
  EXPECT_EQ(w.mission.prior_goal, Vec2(-5, 5));  // g0 defaults to the goal
  EXPECT_DOUBLE_EQ(w.mission.d_reach, 0.5);
}

TEST(WorldLoader, ReadsShapesUnitsAndDefaults) {
  const World w = parseWorld(
      kHeader +
          "default_ground: dirt\n"
          "ground:\n"
          "  - {class: asphalt, shape: rectangle, center: [0, 0], size: [10, 2], yaw_deg: 90}\n"
          "  - {class: water, shape: ellipse, center: [10, 10], radii: [4, 2], yaw_deg: 45}\n"
          "obstacles:\n"
          "  - {kind: car, center: [8, -8], yaw_deg: 180}\n"
          "  - {kind: wall, points: [[-10, -10], [-5, -10], [-5, -5]], closed: true}\n"
          "  - {kind: tree, center: [12, -12], radius: 0.4, colour: [0.1, 0.2, 0.3]}\n"
          "mission:\n  start: [0, 3]\n  start_yaw_deg: -90\n  goal_point: [15, -15]\n"
          "  prior_goal: [14, -12]\n  d_reach: 0.8\n  time_limit: 120\n",
      "shapes.yaml");
  EXPECT_EQ(w.default_ground, GroundClass::kDirt);
  EXPECT_EQ(w.groundAt(Vec2(0, 4.5)), GroundClass::kAsphalt);  // turned 90 deg: 10 m along y
  EXPECT_EQ(w.groundAt(Vec2(4.5, 0)), GroundClass::kDirt);
  EXPECT_EQ(w.groundAt(Vec2(12.5, 12.5)), GroundClass::kWater);  // along the 45 deg major axis
  EXPECT_EQ(w.groundAt(Vec2(12.5, 7.5)), GroundClass::kDirt);
  const Obstacle& car = w.obstacles[0];
  EXPECT_EQ(car.shape, Obstacle::Shape::kBox);
  EXPECT_TRUE(car.half_size.isApprox(Vec2(2.25, 0.9)));
  EXPECT_DOUBLE_EQ(car.height, 1.5);
  const Obstacle& wall = w.obstacles[1];
  EXPECT_EQ(wall.points.size(), 4u);  // closed: back to the first point
  EXPECT_EQ(wall.points.back(), wall.points.front());
  EXPECT_DOUBLE_EQ(wall.thickness, 0.3);
  EXPECT_TRUE(wall.footprintContains(Vec2(-7.5, -7.5)));  // on the closing segment
  EXPECT_TRUE(w.obstacles[2].colour.isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
  EXPECT_NEAR(w.mission.start_yaw, -kPi / 2, 1e-12);
  EXPECT_EQ(w.mission.prior_goal, Vec2(14, -12));
  EXPECT_DOUBLE_EQ(w.mission.d_reach, 0.8);
  EXPECT_DOUBLE_EQ(w.mission.time_limit, 120.0);
}

TEST(WorldLoader, SplitsLongTrailsAndWallsWithoutChangingTheirGround) {
  std::string points;
  std::vector<Vec2> line;
  for (int i = 0; i <= 40; ++i) {
    line.emplace_back(-18 + 0.9 * i, 6 * std::sin(0.3 * i));
    points += (i ? ", [" : "[") + std::to_string(line.back().x()) + ", " +
              std::to_string(line.back().y()) + "]";
  }
  const World w =
      parseWorld(kHeader + "ground:\n  - {class: gravel, shape: trail, width: 1.5, points: [" +
                     points + "]}\nobstacles:\n  - {kind: wall, thickness: 0.2, points: [" +
                     points + "]}\n" + "mission:\n  start: [0, 15]\n  goal_point: [0, -15]\n",
                 "long.yaml");
  EXPECT_GT(w.ground.size(), 1u);
  EXPECT_GT(w.obstacles.size(), 1u);
  for (size_t i = 1; i < w.obstacles.size(); ++i)
    EXPECT_EQ(w.obstacles[i].points.front(), w.obstacles[i - 1].points.back());
  for (size_t i = 1; i < line.size(); ++i)
    for (double t : {0.0, 0.3, 0.7}) {
      const Vec2 p = line[i - 1] + t * (line[i] - line[i - 1]);
      const Vec2 n =
          Vec2(line[i - 1].y() - line[i].y(), line[i].x() - line[i - 1].x()).normalized();
      EXPECT_EQ(w.groundAt(p + 0.7 * n), GroundClass::kGravel);
      EXPECT_TRUE(blockedByAnyObstacle(w, p + 0.09 * n));
    }
}

TEST(WorldLoader, ExpandsTheProceduralBlockBySeedAndKeepsItsDistances) {
  auto yaml = [](int seed) {
    return "name: p\nextent: {min: [-40, -40], max: [40, 40]}\n"
           "ground:\n  - {class: dirt, shape: trail, width: 2, points: [[-40, 0], [40, 0]]}\n"
           "  - {class: water, shape: circle, center: [20, 20], radius: 6}\n"
           "obstacles:\n  - {kind: fence, points: [[-30, -20], [30, -20]]}\n"
           "procedural:\n  seed: " +
           std::to_string(seed) +
           "\n"
           "  tree_clusters: {count: 40, trees_per_cluster: [2, 6], radius: 5}\n"
           "  bushes: {count: 20, radius: [1, 2]}\n"
           "  rocks: {count: 30}\n"
           "  keep_clear: {start: 6, goal: 8, trails: 2, obstacles: 3}\n"
           "mission:\n  start: [-30, 10]\n  goal_point: [30, 10]\n";
  };
  const World a = parseWorld(yaml(5), "p.yaml"), b = parseWorld(yaml(5), "p.yaml");
  const World c = parseWorld(yaml(6), "p.yaml");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t k = 0; k < a.obstacles.size(); ++k)
    EXPECT_EQ(a.obstacles[k].center, b.obstacles[k].center);
  EXPECT_NE(a.obstacles.back().center, c.obstacles.back().center);
  int trees = 0, rocks = 0, bushes = 0;
  for (size_t k = 1; k < a.obstacles.size(); ++k) {
    const Obstacle& o = a.obstacles[k];
    trees += o.kind == ObstacleKind::kTree;
    rocks += o.kind == ObstacleKind::kRock;
    EXPECT_GE((o.center - a.mission.start).norm(), 6.0 + o.radius);
    EXPECT_GE((o.center - a.goalPosition()).norm(), 8.0 + o.radius);
    EXPECT_GE(std::abs(o.center.y()), 1.0 + 2.0 + o.radius);  // the trail
    EXPECT_GE(segmentDistance(o.center, Vec2(-30, -20), Vec2(30, -20)) - 0.075, 3.0 + o.radius);
    EXPECT_GT((o.center - Vec2(20, 20)).norm(), 6.0);  // the pond
  }
  for (const GroundRegion& r : a.ground) bushes += r.ground == GroundClass::kBush;
  EXPECT_GT(trees, 40);
  EXPECT_GT(rocks, 10);
  EXPECT_GT(bushes, 5);
}
