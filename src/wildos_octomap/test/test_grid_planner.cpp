// GridPlanner: unknown is not free, clearance closes gaps narrower than the
// robot, the Dijkstra field and A* agree on every reachable cell, and paths
// are 8-connected chains of traversable cells.
#include <random>

#include <gtest/gtest.h>

#include "wildos_octomap/grid_planner.h"

using namespace wildos_octomap;

namespace {

// A 10 m x 6 m free room with a wall across x = 5 that has a gap of `gap` metres.
ProjectedGrid2D room(double gap) {
  ProjectedGrid2D g({0.0, 0.0}, {9.99, 5.99}, 0.1);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) g.set(x, y, Cell::kFree);
  const int gap_cells = static_cast<int>(std::lround(gap / 0.1));
  for (int y = 0; y < g.height(); ++y)
    if (y < 30 - gap_cells / 2 || y >= 30 + (gap_cells + 1) / 2) g.set(50, y, Cell::kOccupied);
  return g;
}

size_t cell(const ProjectedGrid2D& g, double x, double y) {
  int cx, cy;
  EXPECT_TRUE(g.cellOf({x, y}, cx, cy));
  return g.index(cx, cy);
}

}  // namespace

TEST(GridPlanner, ThroughAWideGapNotANarrowOne) {
  const auto wide = room(1.2);
  GridPlanner planner(wide, {2.05, 1.05});
  const DistanceField f = planner.distancesFrom();
  const size_t goal = cell(wide, 8.05, 1.05);
  ASSERT_TRUE(f.reachable(goal));
  EXPECT_GT(f.distance[goal], 6.0 + 1e-3);  // a detour through the gap at y = 3
  const auto path = planner.pathTo(f, goal);
  ASSERT_GE(path.size(), 2u);
  for (size_t i = 1; i < path.size(); ++i) EXPECT_LE((path[i] - path[i - 1]).norm(), 0.1 * M_SQRT2 + 1e-9);
  for (const auto& p : path) EXPECT_TRUE(planner.traversable(cell(wide, p.x(), p.y())));

  const auto narrow = room(0.5);  // narrower than 2 x clearance
  GridPlanner blocked(narrow, {2.05, 1.05});
  EXPECT_FALSE(blocked.distancesFrom().reachable(cell(narrow, 8.05, 1.05)));
}

TEST(GridPlanner, UnknownIsNotFreeExceptUnderTheRobot) {
  ProjectedGrid2D g({0.0, 0.0}, {5.99, 5.99}, 0.1);  // all unknown
  GridPlanner planner(g, {3.05, 3.05});
  const DistanceField f = planner.distancesFrom();
  EXPECT_TRUE(f.reachable(cell(g, 3.45, 3.05)));    // within start_radius
  EXPECT_FALSE(f.reachable(cell(g, 4.55, 3.05)));   // beyond it
  GridPlanner outside(g, {30.0, 3.0});
  EXPECT_EQ(outside.startCell(), -1);
  EXPECT_EQ(outside.distancesFrom().start, -1);
}

TEST(GridPlanner, AStarAgreesWithDijkstra) {
  std::mt19937 rng(11);
  std::bernoulli_distribution wall(0.04), unknown(0.1);
  ProjectedGrid2D g({0.0, 0.0}, {7.99, 7.99}, 0.1);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      g.set(x, y, wall(rng) ? Cell::kOccupied : unknown(rng) ? Cell::kUnknown : Cell::kFree);
  GridPlannerParams p;
  p.clearance = 0.1;
  GridPlanner planner(g, {0.55, 0.55}, p);
  const DistanceField f = planner.distancesFrom();
  std::uniform_int_distribution<size_t> any(0, g.size() - 1);
  int reachable = 0;
  for (int i = 0; i < 200; ++i) {
    const size_t goal = any(rng);
    double length;
    const auto path = planner.astar(goal, length);
    if (!f.reachable(goal)) {
      EXPECT_TRUE(path.empty());
      continue;
    }
    ++reachable;
    EXPECT_NEAR(length, f.distance[goal], 1e-3);
    EXPECT_EQ(path.size() > 0, true);
  }
  EXPECT_GT(reachable, 50);
}
