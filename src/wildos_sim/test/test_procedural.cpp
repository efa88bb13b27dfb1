#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_raster.h"

using namespace wildos_sim;

namespace {

using Kind = ProceduralSpec::Kind;

ProceduralSpec spec(Kind kind, uint32_t seed, double size = 150.0, double distance = 90.0) {
  ProceduralSpec s;
  s.kind = kind;
  s.seed = seed;
  s.size = Vec2(size, size);
  s.goal_distance = distance;
  return s;
}

void expectSameWorld(const World& a, const World& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.default_ground, b.default_ground);
  ASSERT_EQ(a.ground.size(), b.ground.size());
  for (size_t i = 0; i < a.ground.size(); ++i) {
    const GroundRegion &p = a.ground[i], &q = b.ground[i];
    ASSERT_EQ(p.ground, q.ground);
    ASSERT_EQ(p.shape, q.shape);
    ASSERT_EQ(p.points, q.points);
    ASSERT_EQ(p.center, q.center);
    ASSERT_EQ(p.radii, q.radii);
    ASSERT_EQ(p.yaw, q.yaw);
    ASSERT_EQ(p.width, q.width);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle &p = a.obstacles[i], &q = b.obstacles[i];
    ASSERT_EQ(p.kind, q.kind);
    ASSERT_EQ(p.shape, q.shape);
    ASSERT_EQ(p.center, q.center);
    ASSERT_EQ(p.radius, q.radius);
    ASSERT_EQ(p.half_size, q.half_size);
    ASSERT_EQ(p.yaw, q.yaw);
    ASSERT_EQ(p.points, q.points);
    ASSERT_EQ(p.height, q.height);
    ASSERT_EQ(p.colour, q.colour);
    ASSERT_EQ(p.object, q.object);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    EXPECT_EQ(a.objects[i].position, b.objects[i].position);
  }
  EXPECT_EQ(a.mission.start, b.mission.start);
  EXPECT_EQ(a.mission.start_yaw, b.mission.start_yaw);
  EXPECT_EQ(a.mission.prior_goal, b.mission.prior_goal);
  EXPECT_EQ(a.mission.goal_object, b.mission.goal_object);
}

const Obstacle& goalFootprint(const World& w) {
  const TargetObject* t = w.object(w.mission.goal_object);
  EXPECT_NE(t, nullptr);
  return w.obstacles.at(t->obstacle);
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

double distanceToFootprint(const Obstacle& o, const Vec2& p) {
  if (o.shape == Obstacle::Shape::kCylinder) return (p - o.center).norm() - o.radius;
  const Vec2 d = p - o.center;
  const Vec2 q(std::abs(std::cos(o.yaw) * d.x() + std::sin(o.yaw) * d.y()),
               std::abs(-std::sin(o.yaw) * d.x() + std::cos(o.yaw) * d.y()));
  return (q - o.half_size).cwiseMax(0.0).norm();
}

// Independent of the library's check: on a 0.1 m raster, cells closer than `clearance` to a
// blocked cell (the goal object aside) or to the edge are unsafe; flood the safe cells
// from the start and look for one within d_reach of the goal object's footprint.
bool referenceReachable(const World& w, double clearance) {
  const WorldRaster r(w, 0.1);
  const int goal = w.object(w.mission.goal_object)->obstacle;
  const int width = r.width(), height = r.height();
  const int reach = static_cast<int>(std::ceil(clearance / 0.1));
  std::vector<uint8_t> unsafe(static_cast<size_t>(width) * height, 0);
  std::vector<std::pair<int, int>> disc;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (std::hypot(dx, dy) * 0.1 < clearance) disc.emplace_back(dx, dy);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool edge = std::min({x, y, width - 1 - x, height - 1 - y}) < reach;
      const bool blocked = r.blocked(x, y) && r.obstacleIndex(x, y) != goal;
      if (edge) unsafe[r.index(x, y)] = 1;
      if (!blocked) continue;
      for (const auto& [dx, dy] : disc) {
        const int nx = x + dx, ny = y + dy;
        if (r.inside(nx, ny)) unsafe[r.index(nx, ny)] = 1;
      }
    }
  const Obstacle& target = w.obstacles[goal];
  int sx, sy;
  if (!r.cellOf(w.mission.start, sx, sy) || unsafe[r.index(sx, sy)]) return false;
  std::vector<uint8_t> seen(unsafe.size(), 0);
  std::vector<std::pair<int, int>> queue{{sx, sy}};
  seen[r.index(sx, sy)] = 1;
  for (size_t head = 0; head < queue.size(); ++head) {
    const auto [x, y] = queue[head];
    if (distanceToFootprint(target, r.cellCenter(x, y)) <= w.mission.d_reach) return true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (!r.inside(nx, ny) || unsafe[r.index(nx, ny)] || seen[r.index(nx, ny)]) continue;
        seen[r.index(nx, ny)] = 1;
        queue.emplace_back(nx, ny);
      }
  }
  return false;
}

// A wall across a 40 m x 20 m field at x = 0 with one opening of `gap` metres.
World wallWithGap(double gap) {
  World w;
  w.min = Vec2(-20, -10);
  w.max = Vec2(20, 10);
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kPolyline;
  wall.thickness = 0.3;
  const double h = 0.5 * (gap + wall.thickness);  // the wall's rounded ends leave `gap` open
  wall.points = {Vec2(0, -12), Vec2(0, gap > 0 ? -h : 12)};
  w.obstacles.push_back(wall);
  if (gap > 0) {
    wall.points = {Vec2(0, h), Vec2(0, 12)};
    w.obstacles.push_back(wall);
  }
  w.mission.start = Vec2(-15, 0);
  w.mission.goal_point = Vec2(15, 0);
  return w;
}

}  // namespace

TEST(Procedural, GivesTheSameWorldForTheSameSeed) {
  for (Kind kind : {Kind::kOffRoad, Kind::kUrban}) {
    ProceduralSpec s = spec(kind, 42);
    s.prior_goal_error = 12.0;
    expectSameWorld(generateWorld(s), generateWorld(s));
  }
}

TEST(Procedural, GivesDifferentWorldsForDifferentSeeds) {
  for (Kind kind : {Kind::kOffRoad, Kind::kUrban}) {
    std::vector<World> worlds;
    for (uint32_t seed = 1; seed <= 4; ++seed) worlds.push_back(generateWorld(spec(kind, seed)));
    for (size_t i = 0; i < worlds.size(); ++i)
      for (size_t j = i + 1; j < worlds.size(); ++j) {
        EXPECT_NE(worlds[i].mission.start, worlds[j].mission.start);
        const bool same_layout =
            worlds[i].obstacles.size() == worlds[j].obstacles.size() &&
            worlds[i].obstacles.front().center == worlds[j].obstacles.front().center;
        EXPECT_FALSE(same_layout) << "seeds " << i + 1 << " and " << j + 1;
      }
  }
}

TEST(Procedural, PlacesStartAndGoalOnFreeGroundTheRequestedDistanceApart) {
  for (Kind kind : {Kind::kOffRoad, Kind::kUrban})
    for (uint32_t seed = 1; seed <= 6; ++seed) {
      const double distance = 40.0 + 15.0 * seed;
      const World w = generateWorld(spec(kind, seed, 160.0, distance));
      const Vec2 start = w.mission.start, goal = w.goalPosition();
      EXPECT_NEAR((goal - start).norm(), distance, 1e-6);
      EXPECT_TRUE(isTraversable(w.groundAt(start)));
      EXPECT_TRUE(isTraversable(w.groundAt(goal)));
      for (const Obstacle& o : w.obstacles) {
        EXPECT_FALSE(o.footprintContains(start)) << obstacleKindName(o.kind) << " on the start";
        if (o.object < 0) {
          EXPECT_FALSE(o.footprintContains(goal)) << obstacleKindName(o.kind);
        }
      }
      EXPECT_FALSE(WorldRaster(w, 0.25).blockedAt(start));
    }
}

TEST(Procedural, ConnectsStartAndGoalWithClearance) {
  for (Kind kind : {Kind::kOffRoad, Kind::kUrban})
    for (double density : {1.0, 16.0})  // most dense ones need the generator to clear a way
      for (uint32_t seed = 1; seed <= 4; ++seed) {
        ProceduralSpec s = spec(kind, seed, 120.0, 80.0);
        s.density = density;
        const World w = generateWorld(s);
        EXPECT_TRUE(goalReachable(w, s.clearance, s.check_resolution));
        EXPECT_TRUE(referenceReachable(w, s.clearance))
            << (kind == Kind::kUrban ? "urban" : "off-road") << " seed " << seed << " density "
            << density;
      }
}

TEST(Procedural, PutsTheRequestedObjectAtTheGoalAndG0AtTheRequestedError) {
  for (const char* name : {"water tank", "orange flag", "garbage container", "golf cart", "sign"})
    for (double error : {0.0, 15.0, 20.0}) {
      ProceduralSpec s = spec(Kind::kOffRoad, 9);
      s.goal_object = name;
      s.prior_goal_error = error;
      const World w = generateWorld(s);
      ASSERT_EQ(w.mission.goal_object, name);
      const TargetObject* t = w.object(name);
      ASSERT_NE(t, nullptr);
      const Obstacle& o = goalFootprint(w);
      EXPECT_EQ(o.kind, ObstacleKind::kObject);
      EXPECT_EQ(&w.objects.at(o.object), t);
      EXPECT_TRUE(o.footprintContains(t->position));
      EXPECT_NEAR((w.mission.prior_goal - w.goalPosition()).norm(), error, 1e-9);
      const Vec2& g0 = w.mission.prior_goal;
      EXPECT_TRUE(g0.x() >= w.min.x() && g0.y() >= w.min.y() && g0.x() <= w.max.x() &&
                  g0.y() <= w.max.y());
    }
}

// Its speed is measured by `./wildos bench sim`, not asserted here (a busy CI machine).
TEST(Procedural, GeneratesAndRasterisesA500mWorld) {
  for (Kind kind : {Kind::kOffRoad, Kind::kUrban}) {
    const World w = generateWorld(spec(kind, 5, 500.0, 350.0));
    const WorldRaster r(w, 0.1);
    EXPECT_EQ(r.width(), 5000);
    EXPECT_GT(w.obstacles.size(), 300u) << (kind == Kind::kUrban ? "urban" : "off-road");  // a full world
  }
}

// A long drive needs a long world: a strip (~procedural_width) fits a goal along it, where a
// square as long would pass the raster limit. Only starts near an end heading along the strip
// fit, so placing them takes many tries (64 failed for some seeds of this narrow strip).
TEST(Procedural, FitsALongGoalAlongAStrip) {
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    ProceduralSpec s = spec(Kind::kOffRoad, seed);
    s.size = Vec2(1200.0, 60.0);
    s.goal_distance = 1100.0;
    const World w = generateWorld(s);
    const Vec2 start = w.mission.start, goal = w.goalPosition();
    EXPECT_NEAR((goal - start).norm(), 1100.0, 1e-6) << "seed " << seed;
    for (const Vec2& p : {start, goal})
      EXPECT_TRUE((p.array() > w.min.array()).all() && (p.array() < w.max.array()).all()) << "seed " << seed;
  }
}

// The soak's world: 2.2 km x 200 m with the goal 2 km away, reachable.
TEST(Procedural, GeneratesTheSoakStrip) {
  ProceduralSpec s = spec(Kind::kOffRoad, 1);
  s.size = Vec2(2200.0, 200.0);
  s.goal_distance = 2000.0;
  const World w = generateWorld(s);
  EXPECT_NEAR((w.goalPosition() - w.mission.start).norm(), 2000.0, 1e-6);
  EXPECT_TRUE(goalReachable(w));
  EXPECT_GT(w.obstacles.size(), 1000u);  // cluttered along its whole length
}

TEST(Procedural, RejectsSpecsThatCannotBeMet) {
  EXPECT_THROW(generateWorld(spec(Kind::kOffRoad, 1, 100.0, 400.0)), std::invalid_argument);
  EXPECT_THROW(generateWorld(spec(Kind::kUrban, 1, 100.0, 400.0)), std::invalid_argument);
  EXPECT_THROW(generateWorld(spec(Kind::kOffRoad, 1, -5.0, 10.0)), std::invalid_argument);
  ProceduralSpec s = spec(Kind::kOffRoad, 1);
  s.prior_goal_error = -1.0;
  EXPECT_THROW(generateWorld(s), std::invalid_argument);
}

TEST(Procedural, RefusesASizeBeyondTheRasterLimitNamingIt) {
  ProceduralSpec s = spec(Kind::kOffRoad, 1);
  s.size = Vec2(1e6, 1e6);  // ~procedural_size: 1e14 cells, a bad_alloc once rasterised
  try {
    generateWorld(s);
    ADD_FAILURE() << "a 1000 km world was generated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kMaxRasterCells"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- the prior goal g0

TEST(PlacePrior, LiesTheErrorAwayInsideTheExtentAndOutsideObstaclesAndWater) {
  World w;
  w.min = Vec2(-30, -30);
  w.max = Vec2(6, 30);  // cuts off the east of the 10 m circle round the goal
  Obstacle building;
  building.kind = ObstacleKind::kBuilding;
  building.shape = Obstacle::Shape::kBox;
  building.center = Vec2(0, -15);
  building.half_size = Vec2(20, 14.5);  // the whole south half of the circle, y < -0.5
  w.obstacles.push_back(building);
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kCircle;
  pond.center = Vec2(-10, 0);
  pond.radii = Vec2(4, 4);
  w.ground.push_back(pond);
  const Vec2 goal(0, 0);
  std::set<std::pair<double, double>> distinct;
  for (uint32_t seed = 0; seed < 40; ++seed) {
    const Vec2 g0 = placePrior(w, goal, 10.0, seed);
    EXPECT_NEAR((g0 - goal).norm(), 10.0, 1e-9);
    EXPECT_LE(g0.x(), 6.0) << "seed " << seed;
    EXPECT_GE(g0.y(), -0.5) << "seed " << seed;
    EXPECT_TRUE(isTraversable(w.groundAt(g0))) << "seed " << seed;
    EXPECT_EQ(g0, placePrior(w, goal, 10.0, seed)) << "not deterministic";
    distinct.insert({g0.x(), g0.y()});
  }
  EXPECT_GT(distinct.size(), 10u) << "the seed does not choose the direction";
  EXPECT_EQ(placePrior(w, goal, 0.0, 3), goal);
  // A circle that lies wholly inside the building: no g0 fits.
  EXPECT_THROW(placePrior(w, Vec2(0, -15), 5.0, 1), std::invalid_argument);
}

TEST(Reachability, NeedsAnOpeningTwiceTheClearanceWide) {
  EXPECT_FALSE(goalReachable(wallWithGap(0.0), 0.6, 0.1));
  EXPECT_FALSE(goalReachable(wallWithGap(1.15), 0.6, 0.1));  // narrower than 2 x 0.6 m
  EXPECT_FALSE(goalReachable(wallWithGap(1.15), 0.6, 0.02));
  EXPECT_TRUE(goalReachable(wallWithGap(1.15), 0.3, 0.1));
  // Wide enough with the documented margin of 4.3 cells.
  EXPECT_TRUE(goalReachable(wallWithGap(1.2 + 4.3 * 0.1), 0.6, 0.1));
  EXPECT_TRUE(goalReachable(wallWithGap(1.2 + 4.3 * 0.25), 0.6, 0.25));
  EXPECT_EQ(shortestPathLength(wallWithGap(1.0), 0.6, 0.1),
            std::numeric_limits<double>::infinity());
}

TEST(Reachability, MeasuresTheDetour) {
  World open = wallWithGap(2.0);
  open.obstacles.clear();
  const double straight = shortestPathLength(open, 0.6, 0.1);
  EXPECT_NEAR(straight, 30.0 - open.mission.d_reach, 0.3);
  World detour = wallWithGap(2.0);
  detour.obstacles[1].points = {Vec2(0, 6), Vec2(0, 12)};  // the opening moves to y = 0..6
  detour.obstacles[0].points = {Vec2(0, -12), Vec2(0, 3)};
  const double around = shortestPathLength(detour, 0.6, 0.1);
  const double euclidean = 2.0 * std::hypot(15.0, 4.5) - open.mission.d_reach;
  EXPECT_GT(around, euclidean - 0.5);
  EXPECT_LT(around, 1.08 * euclidean);  // the 8-connected grid's overestimate
}

TEST(Reachability, ExemptsOnlyTheGoalObjectFromClearance) {
  // A water tank fills the only opening. As the goal it is reached from the start side; as
  // a mere object it closes the way to a flag beyond the wall.
  World w = wallWithGap(2.0);
  w.mission.goal_point.reset();
  TargetSpec tank = targetPreset("water tank");
  tank.position = Vec2(0, 0);
  addTargetObject(w, tank);
  TargetSpec flag = targetPreset("orange flag");
  flag.position = Vec2(15, 0);
  addTargetObject(w, flag);
  w.mission.goal_object = "water tank";
  EXPECT_TRUE(goalReachable(w, 0.6, 0.1));
  EXPECT_TRUE(referenceReachable(w, 0.6));
  w.mission.goal_object = "orange flag";
  EXPECT_FALSE(goalReachable(w, 0.6, 0.1));
  EXPECT_FALSE(referenceReachable(w, 0.6));
  w.obstacles.erase(w.obstacles.begin() + w.objects[0].obstacle);  // the tank goes away
  w.objects.erase(w.objects.begin());
  w.objects[0].obstacle = 2;
  w.obstacles[2].object = 0;
  EXPECT_TRUE(goalReachable(w, 0.6, 0.1));
}

TEST(Reachability, SaysYesOnlyWhereTheFineReferenceAgrees) {
  // Random fields of posts and short wall pieces: whenever the coarse check finds a way, so does
  // the exact-clearance reference on a fine grid.
  std::mt19937 rng(3);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); };
  int yes = 0, no = 0;
  for (int n = 0; n < 30; ++n) {
    World w;
    w.min = Vec2(-15, -15);
    w.max = Vec2(15, 15);
    w.mission.start = Vec2(-12, 0);
    TargetSpec t = targetPreset("orange flag");
    t.position = Vec2(12, 0);
    addTargetObject(w, t);
    w.mission.goal_object = t.name;
    for (int k = 0; k < 60; ++k) {
      Obstacle o;
      o.shape = k % 3 ? Obstacle::Shape::kCylinder : Obstacle::Shape::kPolyline;
      o.center = Vec2(u(-9, 9), u(-14, 14));
      o.radius = u(0.2, 1.2);
      o.points = {o.center, o.center + Vec2(u(-4, 4), u(-4, 4))};
      o.thickness = 0.2;
      w.obstacles.push_back(o);
    }
    const bool coarse = goalReachable(w, 0.6, 0.25);
    if (coarse) {
      EXPECT_TRUE(referenceReachable(w, 0.6)) << "world " << n;
    }
    (coarse ? yes : no)++;
  }
  EXPECT_GT(yes, 3);  // both answers occurred, so the test says something
  EXPECT_GT(no, 3);
}

TEST(ScatterClutter, KeepsClearOfStartGoalTrailsAndObstaclesAndOffWater) {
  World w;
  w.min = Vec2(-40, -40);
  w.max = Vec2(40, 40);
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kCircle;
  pond.center = Vec2(20, 20);
  pond.radii = Vec2(8, 8);
  w.ground.push_back(pond);
  addTrail(w, GroundClass::kDirt, {Vec2(-40, -10), Vec2(0, -5), Vec2(40, 10)}, 2.0);
  Obstacle fence;
  fence.kind = ObstacleKind::kFence;
  fence.shape = Obstacle::Shape::kPolyline;
  fence.points = {Vec2(-30, 30), Vec2(10, 30)};
  fence.thickness = 0.15;
  w.obstacles.push_back(fence);
  w.mission.start = Vec2(-20, 0);
  w.mission.goal_point = Vec2(25, -25);

  ClutterSpec c;
  c.seed = 77;
  c.tree_clusters = 60;
  c.bushes = 40;
  c.rocks = 60;
  c.clear_start = 6.0;
  c.clear_goal = 7.0;
  c.clear_trails = 2.0;
  c.clear_obstacles = 3.0;
  c.corridors.push_back({{Vec2(-20, 0), Vec2(-20, 40)}, 6.0});
  World a = w;
  scatterClutter(c, a);
  World b = w;
  scatterClutter(c, b);
  expectSameWorld(a, b);
  c.seed = 78;
  World other = w;
  scatterClutter(c, other);
  EXPECT_NE(other.obstacles.back().center, a.obstacles.back().center);

  int trees = 0, rocks = 0, bushes = 0;
  auto check = [&](const Vec2& p, double r, const char* what) {
    EXPECT_GE((p - w.mission.start).norm(), 6.0 + r) << what;
    EXPECT_GE((p - *w.mission.goal_point).norm(), 7.0 + r) << what;
    EXPECT_GE(segmentDistance(p, Vec2(-20, 0), Vec2(-20, 40)), 3.0 + r)
        << what << " in the corridor";
    const double trail = std::min(segmentDistance(p, Vec2(-40, -10), Vec2(0, -5)),
                                  segmentDistance(p, Vec2(0, -5), Vec2(40, 10)));
    EXPECT_GE(trail, 1.0 + 2.0 + r) << what << " by the trail";
    EXPECT_GE(segmentDistance(p, Vec2(-30, 30), Vec2(10, 30)) - 0.075, 3.0 + r)
        << what << " by the fence";
    EXPECT_GT((p - pond.center).norm(), 8.0) << what << " in the pond";
  };
  for (size_t k = 1; k < a.obstacles.size(); ++k) {
    const Obstacle& o = a.obstacles[k];
    check(o.center, o.radius, obstacleKindName(o.kind));
    trees += o.kind == ObstacleKind::kTree;
    rocks += o.kind == ObstacleKind::kRock;
  }
  for (size_t k = w.ground.size(); k < a.ground.size(); ++k) {
    ASSERT_EQ(a.ground[k].ground, GroundClass::kBush);
    check(a.ground[k].center, a.ground[k].radii.x(), "bush");
    EXPECT_GT((a.ground[k].center - pond.center).norm(), 8.0 + a.ground[k].radii.x());
    ++bushes;
  }
  EXPECT_GT(trees, 60);
  EXPECT_GT(rocks, 20);
  EXPECT_GT(bushes, 10);
}

TEST(DistractorFences, AddGreyFencesThatKeepClearOfTheGoal) {
  const World plain = generateWorld(spec(Kind::kOffRoad, 7));
  World w = plain;
  EXPECT_TRUE(addDistractorFences(w, 0, 3).empty());
  EXPECT_EQ(w.obstacles.size(), plain.obstacles.size());
  const std::vector<Vec2> points = addDistractorFences(w, 3, 3);
  ASSERT_GT(w.obstacles.size(), plain.obstacles.size());
  ASSERT_FALSE(points.empty());
  const Vec2 goal = w.goalPosition();
  for (const Vec2& p : points) EXPECT_GE((p - goal).norm(), 4.0);
  for (size_t k = plain.obstacles.size(); k < w.obstacles.size(); ++k) {
    const Obstacle& o = w.obstacles[k];
    EXPECT_EQ(o.kind, ObstacleKind::kFence);
    EXPECT_NEAR(o.colour.x(), o.colour.y(), 1e-6);  // grey
    EXPECT_GE(o.height, 1.2);
    for (size_t i = 1; i < o.points.size(); ++i) EXPECT_LE((o.points[i] - o.points[i - 1]).norm(), 0.5 + 1e-9);
  }
  World again = plain;
  EXPECT_EQ(addDistractorFences(again, 3, 3), points);  // a seed gives the same fences

  World tiny;  // 10 m across, the goal in the middle: no ring can keep 4 m clear of it
  tiny.min = Vec2(-5, -5);
  tiny.max = Vec2(5, 5);
  addTargetObject(tiny, targetPreset("water tank"));
  tiny.mission.goal_object = "water tank";
  EXPECT_TRUE(addDistractorFences(tiny, 2, 3).empty());
}

TEST(TargetObjects, AreObstaclesLinkedBothWays) {
  World w;
  addTargetObject(w, targetPreset("water tank"));
  TargetSpec sign = targetPreset("sign");
  sign.name = "red sign";
  sign.position = Vec2(3, 4);
  sign.yaw = 0.5;
  addTargetObject(w, sign);
  ASSERT_EQ(w.objects.size(), 2u);
  ASSERT_EQ(w.obstacles.size(), 2u);
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const Obstacle& o = w.obstacles.at(w.objects[i].obstacle);
    EXPECT_EQ(o.kind, ObstacleKind::kObject);
    EXPECT_EQ(o.object, static_cast<int>(i));
    EXPECT_TRUE(o.footprintContains(w.objects[i].position));
  }
  const Obstacle& board = w.obstacles[1];
  EXPECT_EQ(board.shape, Obstacle::Shape::kBox);
  EXPECT_DOUBLE_EQ(board.half_size.y(), 0.05);  // a thin board
  EXPECT_GE(board.height, 2.0);
  EXPECT_TRUE(board.footprintContains(Vec2(3, 4) + 0.55 * Vec2(std::cos(0.5), std::sin(0.5))));
  EXPECT_FALSE(board.footprintContains(Vec2(3, 4) + 0.2 * Vec2(-std::sin(0.5), std::cos(0.5))));
}
