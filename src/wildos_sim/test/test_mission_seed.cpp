#include "wildos_sim/world/mission_seed.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_sim/planning/geodesic.h"
#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_loader.h"
#include "wildos_sim/world/world_raster.h"

#ifndef WILDOS_SIM_WORLDS_DIR
#error "compile with -DWILDOS_SIM_WORLDS_DIR=\"<package>/worlds\""
#endif

using namespace wildos_sim;

namespace {

World scenario(const std::string& name) {
  return loadWorld(std::string(WILDOS_SIM_WORLDS_DIR) + "/" + name + ".yaml");
}

const std::vector<std::string> kSeededScenarios{"river_crossing", "fence_gate", "visible_dead_end",
                                                "turn_away_detour"};

// No blocked cell within `radius` of p.
bool bodyClear(const World& w, const Vec2& p, double radius) {
  const WorldRaster raster(w, 0.1);
  for (double dy = -radius; dy <= radius; dy += 0.05)
    for (double dx = -radius; dx <= radius; dx += 0.05)
      if (dx * dx + dy * dy <= radius * radius && raster.blockedAt(p + Vec2(dx, dy))) return false;
  return true;
}

// A small field: the start in the south, the flag in the north, a pond between.
std::string field(const std::string& mission_keys, const std::string& extra = "") {
  return "name: field\n"
         "extent: {min: [-30, -10], max: [30, 60]}\n"
         "ground:\n"
         "  - {class: water, shape: circle, center: [0, 25], radius: 6}\n" +
         extra +
         "objects:\n"
         "  - {name: orange flag, shape: cylinder, position: [0, 50], radius: 0.3, height: 2}\n"
         "mission:\n"
         "  start: [0, 0]\n"
         "  start_yaw_deg: 90\n"
         "  goal_object: orange flag\n" +
         mission_keys;
}

std::string errorOf(World w, uint32_t seed) {
  try {
    applyMissionSeed(w, seed);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MissionSeed, AWorldWithoutVariationKeysIsTheSameForEverySeed) {
  for (const char* name : {"open_field", "fence_corridor", "dead_end", "object_search"}) {
    SCOPED_TRACE(name);
    const World file = scenario(name);
    EXPECT_FALSE(file.mission.variation.any());
    for (uint32_t seed : {0u, 1u, 7u}) {
      World w = file;
      applyMissionSeed(w, seed);
      EXPECT_EQ(w.mission.start, file.mission.start);
      EXPECT_EQ(w.mission.start_yaw, file.mission.start_yaw);
      EXPECT_EQ(w.mission.prior_goal, file.mission.prior_goal);
      ASSERT_EQ(w.obstacles.size(), file.obstacles.size());
      for (size_t i = 0; i < w.obstacles.size(); ++i)
        EXPECT_EQ(w.obstacles[i].center, file.obstacles[i].center);
    }
  }
}

TEST(MissionSeed, TenSeedsGiveTenDifferentSolvableMissions) {
  for (const std::string& name : kSeededScenarios) {
    SCOPED_TRACE(name);
    const World file = scenario(name);
    const MissionVariation& v = file.mission.variation;
    ASSERT_TRUE(v.any());
    std::set<std::pair<double, double>> starts, priors, first_trees;
    for (uint32_t seed = 1; seed <= 10; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      World w = file;
      ASSERT_NO_THROW(applyMissionSeed(w, seed));
      const Mission& m = w.mission;
      starts.emplace(m.start.x(), m.start.y());
      priors.emplace(m.prior_goal.x(), m.prior_goal.y());
      ASSERT_GT(w.obstacles.size(), file.obstacles.size()) << "no seeded clutter";
      const Vec2 tree = w.obstacles[file.obstacles.size()].center;
      first_trees.emplace(tree.x(), tree.y());
      // Within the ranges the file gives.
      EXPECT_LE(std::abs(m.start.x() - file.mission.start.x()), v.start_jitter.x() + 1e-9);
      EXPECT_LE(std::abs(m.start.y() - file.mission.start.y()), v.start_jitter.y() + 1e-9);
      EXPECT_LE(std::abs(m.start_yaw - file.mission.start_yaw), v.start_yaw_jitter + 1e-9);
      const double error = (m.prior_goal - w.goalPosition()).norm();
      if (v.prior_goal_error) {
        EXPECT_GE(error, v.prior_goal_error->first - 1e-9);
        EXPECT_LE(error, v.prior_goal_error->second + 1e-9);
        // A drawn g0 is never inside an obstacle or on untraversable ground.
        EXPECT_TRUE(isTraversable(w.groundAt(m.prior_goal)));
        for (const Obstacle& o : w.obstacles) EXPECT_FALSE(o.footprintContains(m.prior_goal));
      } else {
        EXPECT_EQ(m.prior_goal, file.mission.prior_goal);  // the goal itself
      }
      // The start never is, and the goal stays reachable.
      EXPECT_TRUE(bodyClear(w, m.start, 0.6));
      EXPECT_TRUE(goalReachable(w, 0.6, 0.25));
    }
    EXPECT_EQ(starts.size(), 10u);
    EXPECT_EQ(priors.size(), v.prior_goal_error ? 10u : 1u);
    EXPECT_EQ(first_trees.size(), 10u);
  }
}

TEST(MissionSeed, TheSameSeedGivesTheSameMission) {
  const World file = scenario("fence_gate");
  World a = file, b = file;
  applyMissionSeed(a, 3);
  applyMissionSeed(b, 3);
  EXPECT_EQ(a.mission.start, b.mission.start);
  EXPECT_EQ(a.mission.start_yaw, b.mission.start_yaw);
  EXPECT_EQ(a.mission.prior_goal, b.mission.prior_goal);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) EXPECT_EQ(a.obstacles[i].center, b.obstacles[i].center);
  ASSERT_EQ(a.ground.size(), b.ground.size());
}

TEST(MissionSeed, EachKeyVariesOnlyWhatItSays) {
  const World jitter_only = parseWorld(field("  start_jitter: [2, 1, 10]\n"), "field.yaml");
  World w = jitter_only;
  applyMissionSeed(w, 5);
  EXPECT_NE(w.mission.start, jitter_only.mission.start);
  EXPECT_EQ(w.mission.prior_goal, jitter_only.mission.prior_goal);  // the goal itself
  EXPECT_EQ(w.obstacles.size(), jitter_only.obstacles.size());

  const World prior_only = parseWorld(field("  prior_goal_error: 12\n"), "field.yaml");
  w = prior_only;
  applyMissionSeed(w, 5);
  EXPECT_EQ(w.mission.start, prior_only.mission.start);
  EXPECT_NEAR((w.mission.prior_goal - w.goalPosition()).norm(), 12.0, 1e-9);
}

TEST(MissionSeed, AJitteredStartKeepsClearOfObstaclesAndWater) {
  // The jitter box is mostly pond and rocks: every start drawn lies on the free rest.
  const World file = parseWorld(
      field("  start_jitter: [4, 4, 0]\n",
            "  - {class: water, shape: rectangle, center: [-2.5, 0], size: [3, 8]}\n"
            "obstacles:\n"
            "  - {kind: rock, center: [2.5, 2.5], radius: 1.2}\n"
            "  - {kind: rock, center: [2.5, -2.5], radius: 1.2}\n"),
      "field.yaml");
  for (uint32_t seed = 0; seed < 20; ++seed) {
    World w = file;
    applyMissionSeed(w, seed);
    EXPECT_TRUE(bodyClear(w, w.mission.start, 0.6)) << "seed " << seed << ": " << w.mission.start.transpose();
  }
}

TEST(MissionSeed, SeededClutterComesFromTheMissionSeedAndKeepsTheStartFree) {
  const std::string clutter =
      "procedural:\n"
      "  seed: from_mission\n"
      "  rocks: {count: 40, radius: [0.3, 0.6]}\n"
      "  keep_clear: {start: 3, goal: 3}\n";
  const World file = parseWorld(field("", "") + clutter, "field.yaml");
  ASSERT_TRUE(file.mission.variation.seeded_clutter);
  World a = file, b = file;
  applyMissionSeed(a, 1);
  applyMissionSeed(b, 2);
  ASSERT_GT(a.obstacles.size(), file.obstacles.size());
  ASSERT_GT(b.obstacles.size(), file.obstacles.size());
  EXPECT_NE(a.obstacles.back().center, b.obstacles.back().center);
  for (const World* w : {&a, &b})
    for (size_t i = file.obstacles.size(); i < w->obstacles.size(); ++i)
      EXPECT_GT((w->obstacles[i].center - w->mission.start).norm(), 3.0);
}

TEST(MissionSeed, FailsClearlyWhenNoDrawFits) {
  // Both worlds are changed after loading: the loader itself refuses a goal no way leads to.
  // The start stands on a speck of grass in a pond: the body fits nowhere in the box.
  World wet = parseWorld(field("  start_jitter: [1, 1, 0]\n"), "field.yaml");
  for (const auto& [ground, size] : {std::make_pair(GroundClass::kWater, 6.0), std::make_pair(GroundClass::kGrass, 0.4)}) {
    GroundRegion r;
    r.ground = ground;
    r.shape = GroundRegion::Shape::kRectangle;
    r.radii = Vec2::Constant(0.5 * size);
    wet.ground.push_back(r);
  }
  const std::string error = errorOf(wet, 4);
  EXPECT_NE(error.find("world 'field', mission seed 4"), std::string::npos) << error;
  EXPECT_NE(error.find("start_jitter"), std::string::npos) << error;

  // The flag inside a closed fence ring: reachable from no start.
  World fenced = parseWorld(field("  start_jitter: [1, 1, 0]\n"), "field.yaml");
  Obstacle fence;
  fence.kind = ObstacleKind::kFence;
  fence.shape = Obstacle::Shape::kPolyline;
  fence.thickness = 0.15;
  std::vector<Vec2> ring = sampleEllipseArc(Vec2(0, 50), Vec2(4, 4), 0.0, 0.0, 2.0 * M_PI, 0.5);
  ring.back() = ring.front();
  addPolylineObstacle(fenced, fence, ring);
  const std::string unreachable = errorOf(fenced, 1);
  EXPECT_NE(unreachable.find("reaches the goal"), std::string::npos) << unreachable;
}
