#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/planning/coarse_grid.h"
#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_core/planning/visual_cost_layer.h"

using namespace wildos;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest ratio of the 8-connected (octile) path length to the straight line.
const double kOctile = std::sqrt(4.0 - 2.0 * std::sqrt(2.0));

PlanningGraph randomLayout(std::mt19937& rng, int n, double extent, double max_re) {
  std::uniform_real_distribution<double> coord(-extent, extent);
  std::uniform_real_distribution<float> re(0.0f, static_cast<float>(max_re));
  std::uniform_real_distribution<float> offset(-6.0f, 6.0f);
  PlanningGraph g;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    std::vector<Eigen::Vector2f> points;
    if (i % 2 == 0)
      for (int k = 0; k < 4; ++k)
        points.push_back(p.cast<float>() + Eigen::Vector2f(offset(rng), offset(rng)));
    const bool frontier = !points.empty();
    g.addNode(NodeId(i), p, re(rng), frontier, points);
  }
  return g;
}

// The plain statement of the coarse grid on the same cells: explored = centre in
// a disc, tested per cell and node; distances by Bellman-Ford sweeps until
// nothing changes; the same seeding, corner rule and opening of the explored
// region around a goal that lies in it.
struct ReferenceGrid {
  int w = 0, h = 0;
  std::vector<uint8_t> explored;
  std::vector<double> dist;
};

ReferenceGrid referenceGrid(const PlanningGraph& g, const CoarseGrid& layout,
                            const Eigen::Vector2d& goal) {
  ReferenceGrid ref;
  ref.w = layout.width();
  ref.h = layout.height();
  const double cs = layout.cellSize();
  auto centre = [&](int x, int y) {
    return Eigen::Vector2d(layout.origin() + cs * Eigen::Vector2d(x + 0.5, y + 0.5));
  };
  ref.explored.assign(size_t(ref.w) * ref.h, 0);
  for (int y = 0; y < ref.h; ++y)
    for (int x = 0; x < ref.w; ++x)
      for (NodeIndex i = 0; i < g.numNodes(); ++i)
        if ((centre(x, y) - g.node(i).position).norm() <= g.node(i).explored_radius)
          ref.explored[y * ref.w + x] = 1;
  ref.dist.assign(ref.explored.size(), kInf);
  const Eigen::Vector2d lo = layout.origin();
  const Eigen::Vector2d hi = lo + cs * Eigen::Vector2d(ref.w, ref.h);
  const int gx = static_cast<int>(std::floor((goal.x() - lo.x()) / cs));
  const int gy = static_cast<int>(std::floor((goal.y() - lo.y()) / cs));
  if (goal.x() >= lo.x() && goal.x() < hi.x() && goal.y() >= lo.y() && goal.y() < hi.y()) {
    ref.dist[gy * ref.w + gx] = (centre(gx, gy) - goal).norm();  // explored or not
  } else {
    for (int y = 0; y < ref.h; ++y) {
      for (int x = 0; x < ref.w; ++x) {
        const bool faces = (x == 0 && goal.x() < lo.x()) ||
                           (x == ref.w - 1 && goal.x() >= hi.x()) ||
                           (y == 0 && goal.y() < lo.y()) || (y == ref.h - 1 && goal.y() >= hi.y());
        if (faces && !ref.explored[y * ref.w + x])
          ref.dist[y * ref.w + x] = (centre(x, y) - goal).norm();
      }
    }
  }
  std::vector<uint8_t> opened(ref.explored.size(), 0);
  const bool goal_inside =
      goal.x() >= lo.x() && goal.x() < hi.x() && goal.y() >= lo.y() && goal.y() < hi.y();
  if (goal_inside && ref.explored[gy * ref.w + gx]) {
    opened[gy * ref.w + gx] = 1;
    for (bool grew = true; grew;) {
      grew = false;
      for (int y = 0; y < ref.h; ++y)
        for (int x = 0; x < ref.w; ++x) {
          if (!ref.explored[y * ref.w + x] || opened[y * ref.w + x]) continue;
          const bool touches = (x > 0 && opened[y * ref.w + x - 1]) ||
                               (x + 1 < ref.w && opened[y * ref.w + x + 1]) ||
                               (y > 0 && opened[(y - 1) * ref.w + x]) ||
                               (y + 1 < ref.h && opened[(y + 1) * ref.w + x]);
          if (touches) opened[y * ref.w + x] = 1, grew = true;
        }
    }
  }
  auto free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < ref.w && y < ref.h &&
           (!ref.explored[y * ref.w + x] || opened[y * ref.w + x]);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < ref.h; ++y) {
      for (int x = 0; x < ref.w; ++x) {
        const double d = ref.dist[y * ref.w + x];
        if (std::isinf(d)) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
            if (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))) continue;
            const double nd = d + cs * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
            double& target = ref.dist[(y + dy) * ref.w + x + dx];
            if (nd < target - 1e-9) target = nd, changed = true;
          }
        }
      }
    }
  }
  return ref;
}

double referenceSafeDistance(const ReferenceGrid& ref, const CoarseGrid& layout,
                             const std::vector<Eigen::Vector2f>& points,
                             const Eigen::Vector2d& goal) {
  const double cs = layout.cellSize();
  double best = kInf;
  for (const Eigen::Vector2f& pf : points) {
    const Eigen::Vector2d p = pf.cast<double>();
    const int px = static_cast<int>(std::floor((p.x() - layout.origin().x()) / cs));
    const int py = static_cast<int>(std::floor((p.y() - layout.origin().y()) / cs));
    double d = kInf;
    for (int y = py - 1; y <= py + 1; ++y)
      for (int x = px - 1; x <= px + 1; ++x)
        if (x >= 0 && y >= 0 && x < ref.w && y < ref.h) {
          const Eigen::Vector2d c = layout.origin() + cs * Eigen::Vector2d(x + 0.5, y + 0.5);
          d = std::min(d, ref.dist[y * ref.w + x] + (p - c).norm());
        }
    best = std::min(best, std::max(d, (p - goal).norm()));
  }
  return best;
}

// One node without explored space: the grid is all unexplored.
PlanningGraph openSpace() {
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 0.0f, false);
  return g;
}

double safeDistanceOf(const PlanningGraph& g, const Eigen::Vector2d& p,
                      const Eigen::Vector2d& goal) {
  CoarseGrid grid;
  grid.build(g);
  grid.computeDistances(goal);
  return grid.safeDistance({p.cast<float>()});
}

// Explored cells x in [0, 1), y in [-20, 7): one cell per node, at its centre.
PlanningGraph exploredWall() {
  PlanningGraph g;
  for (int k = -20; k <= 6; ++k) g.addNode(NodeId(k + 20), {0.5, k + 0.5}, 0.4f, false);
  return g;
}

// A layer that has seen, frame after frame, an untraversable line of cells x = 0
// for y in [-y_extent, y_extent), but for the gap cells y in [gap_lo, gap_hi).
VisualCostLayer visualWall(int y_extent, int gap_lo, int gap_hi) {
  VisualCostLayer layer;
  std::vector<GroundSample> wall;
  for (int y = -y_extent; y < y_extent; ++y)
    if (y < gap_lo || y >= gap_hi) wall.push_back({{0.5, y + 0.5}, 0.05f});
  for (int k = 0; k < layer.params().min_observations; ++k) layer.integrate(wall);
  return layer;
}

}  // namespace

TEST(CoarseGrid, CoversEveryDiscAndFrontierPointPlusTheMarginOnTheCellLattice) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const PlanningGraph g = randomLayout(rng, 15, 40.0, 8.0);
    CoarseGridParams params;
    params.cell_size = trial % 2 ? 1.0 : 0.75;
    CoarseGrid grid(params);
    grid.build(g);
    const double cs = params.cell_size;
    EXPECT_NEAR(std::remainder(grid.origin().x(), cs), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(grid.origin().y(), cs), 0.0, 1e-9);
    const Eigen::Vector2d lo = grid.origin().array() + params.margin;
    const Eigen::Vector2d hi =
        (grid.origin() + cs * Eigen::Vector2d(grid.width(), grid.height())).array() - params.margin;
    for (NodeIndex i = 0; i < g.numNodes(); ++i) {
      const PlanningNode& v = g.node(i);
      EXPECT_TRUE(((v.position.array() - v.explored_radius) >= lo.array() - 1e-9).all());
      EXPECT_TRUE(((v.position.array() + v.explored_radius) <= hi.array() + 1e-9).all());
      for (const auto& p : v.frontier_points) {
        EXPECT_TRUE((p.cast<double>().array() >= lo.array() - 1e-6).all());
        EXPECT_TRUE((p.cast<double>().array() <= hi.array() + 1e-6).all());
      }
    }
    // Not much more than that: at most one cell of snapping on each side.
    const Eigen::Vector2d size = cs * Eigen::Vector2d(grid.width(), grid.height());
    double min_x = kInf, max_x = -kInf;
    for (NodeIndex i = 0; i < g.numNodes(); ++i) {
      min_x = std::min(min_x, g.node(i).position.x() - g.node(i).explored_radius);
      max_x = std::max(max_x, g.node(i).position.x() + g.node(i).explored_radius);
      for (const auto& p : g.node(i).frontier_points) {
        min_x = std::min(min_x, double(p.x()));
        max_x = std::max(max_x, double(p.x()));
      }
    }
    EXPECT_LE(size.x(), max_x - min_x + 2 * params.margin + 2 * cs + 1e-9);
  }
}

TEST(CoarseGrid, MarksExactlyTheCellsWhoseCentreLiesInAnExploredDisc) {
  std::mt19937 rng(2);
  size_t explored_cells = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const PlanningGraph g = randomLayout(rng, 25, 30.0, 7.0);
    CoarseGrid grid;
    grid.build(g);
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        bool inside = false;
        for (NodeIndex i = 0; i < g.numNodes(); ++i)
          inside |=
              (grid.cellCenter(x, y) - g.node(i).position).norm() <= g.node(i).explored_radius;
        ASSERT_EQ(grid.explored(x, y), inside) << "trial " << trial << " cell " << x << "," << y;
        explored_cells += inside;
      }
    }
  }
  EXPECT_GT(explored_cells, 1000u);
}

TEST(CoarseGrid, DistancesMatchABruteForceRelaxationOnRandomLayouts) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> goal_coord(-90.0, 90.0);
  int goals_outside = 0, goals_explored = 0, checked_points = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const PlanningGraph g = randomLayout(rng, 20, 25.0, 9.0);
    CoarseGrid grid;
    grid.build(g);
    Eigen::Vector2d goal(goal_coord(rng), goal_coord(rng));
    // Every third goal sits next to a node, most often inside its explored disc.
    if (trial % 3 == 0) goal = g.node(trial % g.numNodes()).position + Eigen::Vector2d(0.3, -0.2);
    grid.computeDistances(goal);
    int gx, gy;
    if (!grid.worldToCell(goal, gx, gy)) {
      ++goals_outside;
    } else {
      goals_explored += grid.explored(gx, gy);
    }
    const ReferenceGrid ref = referenceGrid(g, grid, goal);
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const double expected = ref.dist[y * ref.w + x];
        const double got = grid.distance(x, y);
        if (std::isinf(expected)) {
          ASSERT_TRUE(std::isinf(got)) << "trial " << trial << " cell " << x << "," << y;
        } else {
          ASSERT_NEAR(got, expected, 1e-4 * (1.0 + expected))
              << "trial " << trial << " cell " << x << "," << y;
        }
      }
    }
    for (NodeIndex i : g.frontierIndices()) {
      const double expected = referenceSafeDistance(ref, grid, g.node(i).frontier_points, goal);
      const double got = grid.safeDistance(g, i);
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(got));
      } else {
        EXPECT_NEAR(got, expected, 1e-4 * (1.0 + expected));
      }
      ++checked_points;
    }
  }
  // Every seeding rule was exercised.
  EXPECT_GT(goals_outside, 10);
  EXPECT_LT(goals_outside, 40);
  EXPECT_GE(goals_explored, 5);
  EXPECT_GT(checked_points, 200);
}

TEST(CoarseGrid, SafeDistanceIsNeverShorterThanTheStraightLine) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coord(-60.0, 60.0);
  std::uniform_real_distribution<float> point(-35.0f, 35.0f);
  for (int trial = 0; trial < 40; ++trial) {
    const PlanningGraph g = randomLayout(rng, 20, 25.0, 8.0);
    CoarseGrid grid;
    grid.build(g);
    const Eigen::Vector2d goal(coord(rng), coord(rng));
    grid.computeDistances(goal);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2f p(point(rng), point(rng));
      const double d = grid.safeDistance({p});
      EXPECT_GE(d, (p.cast<double>() - goal).norm() - 1e-9);
    }
  }
}

TEST(CoarseGrid, SafeDistanceIsTheStraightLineInOpenSpace) {
  const PlanningGraph g = openSpace();
  const Eigen::Vector2d goal(3.5, 2.5);
  // Along the grid axes and diagonals the 8-connected path is the straight line.
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-6.5, 2.5), Eigen::Vector2d(3.5, -7.5), Eigen::Vector2d(-5.5, -6.5),
        Eigen::Vector2d(9.2, 8.3), Eigen::Vector2d(-4.1, 2.7)}) {
    const double euclidean = (p - goal).norm();
    const double d = safeDistanceOf(g, p, goal);
    EXPECT_GE(d, euclidean - 1e-6) << p.transpose();
    EXPECT_LE(d, euclidean + 1.0) << p.transpose();
  }
  // In any other direction it is longer by the octile factor at most, plus a cell.
  for (double a = 0.0; a < 2.0 * M_PI; a += 0.1) {
    const Eigen::Vector2d p = goal + 6.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
    const double d = safeDistanceOf(g, p, goal);
    EXPECT_GE(d, 6.0 - 1e-6) << a;
    EXPECT_LE(d, kOctile * 6.0 + 1.0) << a;
  }
}

TEST(CoarseGrid, AWallOfExploredCellsForcesTheHandComputedDetour) {
  CoarseGrid grid;
  grid.build(exploredWall());
  const Eigen::Vector2d goal(6.5, 0.5), p(-5.5, 0.5);
  grid.computeDistances(goal);
  // Around the top of the wall, without squeezing past its corner cell (0, 6):
  // (-6, 0) -> (-1, 7): 5 diagonal + 2 straight; (-1, 7) -> (1, 7): 2 straight;
  // (1, 7) -> (6, 0): 5 diagonal + 2 straight.
  const double expected = 2.0 * (5.0 * std::sqrt(2.0) + 2.0) + 2.0;
  EXPECT_NEAR(grid.safeDistance({p.cast<float>()}), expected, 1e-4);
  EXPECT_GT(expected, (p - goal).norm() + 8.0);
}

TEST(CoarseGrid, ADiscBetweenPointAndGoalCostsTheWayAroundIt) {
  PlanningGraph g;
  g.addNode(0, {0.0, 0.0}, 5.0f, false);
  const Eigen::Vector2d p(-8.0, 0.0), goal(8.0, 0.0);
  const double d = safeDistanceOf(g, p, goal);
  // The taut string around a disc of radius r: two tangents and the arc between
  // the tangent points.
  const double c = 8.0;
  auto around = [c](double r) {
    return 2.0 * std::sqrt(c * c - r * r) + r * (M_PI - 2.0 * std::acos(r / c));
  };
  // The grid path is no shorter than the string around the disc less the hop
  // from p to a cell centre; its cell centres stay outside the disc and its steps
  // between them at most half a cell diagonal further out.
  EXPECT_GE(d, around(5.0) - 1.0);
  EXPECT_LE(d, kOctile * around(5.0 + std::sqrt(0.5)) + 1.0);
  EXPECT_GT(d, (p - goal).norm() + 2.0);
}

TEST(CoarseGrid, AGoalOutsideTheGridIsReachedThroughTheBorderFacingIt) {
  const PlanningGraph open = openSpace();
  // Straight along a row to the right border, then the straight line to the goal.
  EXPECT_NEAR(safeDistanceOf(open, {3.5, 0.5}, {100.5, 0.5}), 97.0, 1e-3);
  EXPECT_NEAR(safeDistanceOf(open, {3.5, 0.5}, {3.5, -150.5}), 151.0, 1e-3);
  // Beyond a corner: two borders face the goal.
  const Eigen::Vector2d corner(100.0, 80.0), p(-2.0, 3.0);
  const double d = safeDistanceOf(open, p, corner);
  EXPECT_GE(d, (p - corner).norm() - 1e-6);
  EXPECT_LE(d, (p - corner).norm() + 1.5);

  // A point east of a wide explored disc, the goal far to the west: the way
  // leads around the disc first.
  PlanningGraph disc;
  disc.addNode(0, {0.0, 0.0}, 6.0f, false);
  const Eigen::Vector2d q(7.5, 0.5), west(-100.0, 0.5);
  const double around = safeDistanceOf(disc, q, west);
  EXPECT_TRUE(std::isfinite(around));
  EXPECT_GT(around, (q - west).norm() + 1.0);
}

TEST(CoarseGrid, TheRoutePointLeadsRoundAWallNotAtIt) {
  // From west of the wall, the way to the goal east of it first runs north to the
  // wall's top end (y = 7).
  CoarseGrid grid;
  grid.build(exploredWall());
  const Eigen::Vector2d goal(6.5, 0.5), p(-5.5, 0.5);
  grid.computeDistances(goal);
  const auto along = grid.routePoint({p.cast<float>()}, 4.0);
  ASSERT_TRUE(along.has_value());
  EXPECT_GT(along->y() - p.y(), 2.0);   // north ...
  EXPECT_LT(along->x(), 0.0);           // ... still west of the wall
  // Farther than the whole way: the goal itself.
  const auto whole = grid.routePoint({p.cast<float>()}, 100.0);
  ASSERT_TRUE(whole.has_value());
  EXPECT_NEAR((*whole - goal).norm(), 0.0, 1e-9);
}

TEST(CoarseGrid, TheRoutePointLiesOnAShortestWayOnRandomLayouts) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-25.0, 25.0);
  int checked = 0;
  for (int layout = 0; layout < 20; ++layout) {
    const PlanningGraph g = randomLayout(rng, 30, 20.0, 4.0);
    CoarseGrid grid;
    grid.build(g);
    const Eigen::Vector2d goal(coord(rng), coord(rng));
    grid.computeDistances(goal);
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector2f p(coord(rng), coord(rng));
      const double d = grid.safeDistance({p});
      const double lookahead = 6.0;
      const auto along = grid.routePoint({p}, lookahead);
      ASSERT_EQ(along.has_value(), std::isfinite(d));
      if (!std::isfinite(d) || d < lookahead + 3.0) continue;
      // lookahead metres of the way are behind: what is left is d~ less about that.
      // Slack: the descent walks cell centres, and d~ adds the hop from a point to a
      // cell of its 3 x 3 neighbourhood (up to 1.5 cell diagonals) at either end.
      const double rest = grid.safeDistance({along->cast<float>()});
      const double slack = 3.0 * std::sqrt(2.0);
      EXPECT_LE(rest, d - lookahead + slack) << "layout " << layout;
      EXPECT_GE(rest, d - lookahead - slack) << "layout " << layout;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// way() is the planner's one pass for d~ and the route point of a frontier node:
// it must give bit for bit what safeDistance and routePoint give apart, or the
// planner's choices would change.
TEST(CoarseGrid, TheWayIsExactlySafeDistanceAndRoutePointOnRandomLayouts) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coord(-40.0, 40.0);
  std::uniform_real_distribution<float> offset(-5.0f, 5.0f);
  int finite = 0, infinite = 0;
  for (int layout = 0; layout < 40; ++layout) {
    const PlanningGraph g = randomLayout(rng, 40, 25.0, 6.0);
    CoarseGrid grid;
    grid.build(g);
    EXPECT_TRUE(std::isinf(grid.way(g.node(0).frontier_points, 5.0).distance));  // no search yet
    const Eigen::Vector2d goal(coord(rng), coord(rng));  // inside and outside the grid
    grid.computeDistances(goal);
    for (int k = 0; k < 60; ++k) {
      std::vector<Eigen::Vector2f> points;
      if (k < static_cast<int>(g.numNodes())) {
        points = g.node(static_cast<NodeIndex>(k)).frontier_points;
      } else {
        const Eigen::Vector2f c(coord(rng), coord(rng));
        for (int m = 0; m < 1 + k % 5; ++m) points.push_back(c + Eigen::Vector2f(offset(rng), offset(rng)));
      }
      if (k % 7 == 0) points.push_back(Eigen::Vector2f(NAN, 0.0f));  // skipped by both
      for (double lookahead : {0.0, 3.0, 10.0, 40.0}) {
        const CoarseGrid::Way way = grid.way(points, lookahead);
        const double d = grid.safeDistance(points);
        EXPECT_EQ(way.distance, d) << "layout " << layout << " set " << k;
        if (lookahead <= 0.0) {
          EXPECT_FALSE(way.route_point.has_value());
          continue;
        }
        const auto along = grid.routePoint(points, lookahead);
        ASSERT_EQ(way.route_point.has_value(), along.has_value()) << "layout " << layout;
        if (along) {
          EXPECT_EQ(way.route_point->x(), along->x());
          EXPECT_EQ(way.route_point->y(), along->y());
        }
        (std::isfinite(d) ? finite : infinite)++;
      }
    }
  }
  EXPECT_GT(finite, 1000);
  EXPECT_GT(infinite, 10);
}

TEST(CoarseGrid, NoRoutePointWithoutAWay) {
  CoarseGrid grid;
  EXPECT_FALSE(grid.routePoint({Eigen::Vector2f(1.0f, 1.0f)}, 5.0).has_value());  // no search yet
}

TEST(CoarseGrid, AGoalInExploredSpaceIsReachedThroughItsOwnExploredRegionOnly) {
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 4.0f, false);    // the goal's explored region
  g.addNode(1, {-20.5, 0.5}, 4.0f, false);  // another one, on the way
  CoarseGrid grid;
  grid.build(g);
  const Eigen::Vector2d goal(0.9, 0.7);
  grid.computeDistances(goal);
  int gx, gy;
  ASSERT_TRUE(grid.worldToCell(goal, gx, gy));
  EXPECT_TRUE(grid.explored(gx, gy));  // still reported explored after the search
  // From the west along the row, into the goal's region: 11 cells and the hop.
  const Eigen::Vector2d p(-10.5, 0.5);
  EXPECT_NEAR(grid.safeDistance({p.cast<float>()}), 11.0 + (grid.cellCenter(gx, gy) - goal).norm(),
              1e-4);
  // Farther west the straight line crosses the other region: around it.
  const Eigen::Vector2d q(-30.5, 0.5);
  const double d = grid.safeDistance({q.cast<float>()});
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_GT(d, (q - goal).norm() + 1.0);
  // The opening lasts for that search only.
  grid.computeDistances({30.5, 0.5});
  EXPECT_TRUE(std::isinf(grid.distance(gx, gy)));
}

TEST(CoarseGrid, PointsEnclosedByExploredSpaceCannotReachTheGoal) {
  PlanningGraph g;
  for (int k = 0; k < 40; ++k) {
    const double a = 2.0 * M_PI * k / 40;
    g.addNode(NodeId(k), 10.0 * Eigen::Vector2d(std::cos(a), std::sin(a)), 2.5f, false);
  }
  CoarseGrid grid;
  grid.build(g);
  grid.computeDistances({30.0, 0.0});
  EXPECT_TRUE(std::isinf(grid.safeDistance({Eigen::Vector2f(0.3f, -0.4f)})));
  EXPECT_TRUE(std::isfinite(grid.safeDistance({Eigen::Vector2f(14.0f, 0.0f)})));
  // One reachable point is enough for the node.
  EXPECT_TRUE(std::isfinite(
      grid.safeDistance({Eigen::Vector2f(0.3f, -0.4f), Eigen::Vector2f(14.0f, 0.0f)})));
}

TEST(CoarseGrid, AFrontierPointInAnExploredCellUsesTheFreeCellBesideIt) {
  PlanningGraph g;
  g.addNode(0, {0.0, 0.0}, 3.0f, true, {Eigen::Vector2f(2.9f, 0.2f)});
  CoarseGrid grid;
  grid.build(g);
  const Eigen::Vector2d goal(20.5, 0.5);
  grid.computeDistances(goal);
  int ix, iy;
  ASSERT_TRUE(grid.worldToCell({2.9, 0.2}, ix, iy));
  ASSERT_TRUE(grid.explored(ix, iy));
  ASSERT_FALSE(grid.explored(ix + 1, iy));
  const double d = grid.safeDistance(g, 0);
  EXPECT_GE(d, (Eigen::Vector2d(2.9, 0.2) - goal).norm());
  EXPECT_LE(d, (Eigen::Vector2d(2.9, 0.2) - goal).norm() + 1.0);
}

TEST(CoarseGrid, ANodeTakesItsBestFrontierPointOrElseItsPosition) {
  PlanningGraph g;
  g.addNode(
      0, {0.0, 0.0}, 0.0f, true,
      {Eigen::Vector2f(-5.5f, 0.5f), Eigen::Vector2f(4.5f, 0.5f), Eigen::Vector2f(0.5f, 6.5f)});
  g.addNode(1, {-3.5, 0.5}, 0.0f, true);
  CoarseGrid grid;
  grid.build(g);
  const Eigen::Vector2d goal(9.5, 0.5);
  grid.computeDistances(goal);
  double min_single = kInf;
  for (const auto& p : g.node(0).frontier_points)
    min_single = std::min(min_single, grid.safeDistance({p}));
  EXPECT_NEAR(grid.safeDistance(g, 0), min_single, 1e-9);
  EXPECT_NEAR(grid.safeDistance(g, 0), 5.0, 1e-4);
  EXPECT_NEAR(grid.safeDistance(g, 1), 13.0, 1e-4);
}

TEST(CoarseGrid, RejectsBadInputAndAnswersInfinityBeforeASearch) {
  EXPECT_THROW(CoarseGrid(CoarseGridParams{0.0, 10.0, 100}), std::invalid_argument);
  EXPECT_THROW(CoarseGrid(CoarseGridParams{1.0, -1.0, 100}), std::invalid_argument);
  CoarseGrid grid;
  const PlanningGraph g = openSpace();
  grid.build(g);
  EXPECT_FALSE(grid.hasDistances());
  EXPECT_TRUE(std::isinf(grid.safeDistance({Eigen::Vector2f(1.0f, 1.0f)})));
  EXPECT_THROW(grid.computeDistances({std::nan(""), 0.0}), std::invalid_argument);

  PlanningGraph huge;
  huge.addNode(0, {0.0, 0.0}, 0.0f, false);
  huge.addNode(1, {1e5, 1e5}, 0.0f, false);
  EXPECT_THROW(grid.build(huge), std::length_error);

  CoarseGrid empty;
  empty.build(PlanningGraph());
  empty.computeDistances({0.0, 0.0});
  EXPECT_EQ(empty.width(), 0);
  EXPECT_TRUE(std::isinf(empty.safeDistance({Eigen::Vector2f(0.0f, 0.0f)})));
}

TEST(CoarseGrid, AVisualWallWithOneGapIsPassedThroughTheGap) {
  // The robot's graph is one node in open space; the cameras saw a wall 60 m long
  // between the point and the goal, open only at y in [20, 22).
  const PlanningGraph g = openSpace();
  const VisualCostLayer wall = visualWall(30, 20, 22);
  ASSERT_TRUE(wall.blocked({0.5, 0.5}));
  ASSERT_FALSE(wall.blocked({0.5, 20.5}));
  const Eigen::Vector2d p(-8.5, 0.5), goal(9.5, 0.5);

  // Without the layer: the straight line.
  CoarseGrid plain;
  plain.build(g);
  plain.computeDistances(goal);
  const double straight = plain.safeDistance({p.cast<float>()});
  EXPECT_NEAR(straight, 18.0, 1e-4);

  // With it: the grid grows over the wall, and the way leads through the gap:
  // at least the taut string p -> (0, 20) -> (1, 20) -> goal, at most its octile
  // length.
  CoarseGrid grid;
  grid.setVisualCostLayer(&wall);
  grid.build(g);
  grid.computeDistances(goal);
  int ix, iy;
  ASSERT_TRUE(grid.worldToCell({0.5, -29.5}, ix, iy));
  EXPECT_TRUE(grid.visuallyBlocked(ix, iy));
  EXPECT_FALSE(grid.explored(ix, iy));
  ASSERT_TRUE(grid.worldToCell({0.5, 20.5}, ix, iy));
  EXPECT_FALSE(grid.visuallyBlocked(ix, iy));
  const double through_gap = 2.0 * std::hypot(8.5, 19.5) + 1.0;
  const double d = grid.safeDistance({p.cast<float>()});
  EXPECT_GE(d, through_gap - 1.0);
  EXPECT_LE(d, kOctile * through_gap + 2.0);
  // Round the ends of the wall would be longer still: the gap was taken.
  const double round_the_end = 2.0 * std::hypot(8.5, 29.5) + 1.0;
  EXPECT_LT(d, round_the_end - 5.0);
  // No cell of the wall was entered.
  for (int y = -30; y < 30; ++y) {
    if (y == 20 || y == 21) continue;
    ASSERT_TRUE(grid.worldToCell({0.5, y + 0.5}, ix, iy));
    EXPECT_TRUE(std::isinf(grid.distance(ix, iy))) << y;
  }
  // Closing the gap sends the way round an end of the wall.
  const VisualCostLayer closed = visualWall(30, 0, 0);
  grid.setVisualCostLayer(&closed);
  grid.build(g);
  grid.computeDistances(goal);
  const double closed_d = grid.safeDistance({p.cast<float>()});
  EXPECT_GE(closed_d, round_the_end - 1.0);
  EXPECT_LE(closed_d, kOctile * round_the_end + 2.0);
  // Back to no layer: today's grid.
  grid.setVisualCostLayer(nullptr);
  grid.build(g);
  grid.computeDistances(goal);
  EXPECT_NEAR(grid.safeDistance({p.cast<float>()}), straight, 1e-9);
}

TEST(CoarseGrid, ALayerWithNothingBlockedChangesNothing) {
  std::mt19937 rng(5);
  VisualCostLayer unsure;  // evidence everywhere, but never enough to block
  std::vector<GroundSample> samples;
  for (int y = -40; y < 40; ++y)
    for (int x = -40; x < 40; ++x) samples.push_back({{x + 0.5, y + 0.5}, 0.1f});
  unsure.integrate(samples);
  ASSERT_EQ(unsure.numBlocked(), 0u);
  for (int trial = 0; trial < 10; ++trial) {
    const PlanningGraph g = randomLayout(rng, 20, 25.0, 8.0);
    const Eigen::Vector2d goal(60.0 - 12.0 * trial, 7.0 * trial - 30.0);
    CoarseGrid plain, layered;
    layered.setVisualCostLayer(&unsure);
    plain.build(g);
    layered.build(g);
    plain.computeDistances(goal);
    layered.computeDistances(goal);
    ASSERT_EQ(plain.width(), layered.width());
    ASSERT_EQ(plain.height(), layered.height());
    for (int y = 0; y < plain.height(); ++y)
      for (int x = 0; x < plain.width(); ++x)
        ASSERT_EQ(plain.distance(x, y), layered.distance(x, y));
    for (NodeIndex i : g.frontierIndices())
      EXPECT_EQ(plain.safeDistance(g, i), layered.safeDistance(g, i));
  }
}

TEST(CoarseGrid, AFrontierPointInAVisuallyBlockedCellStartsFromTheFreeCellsBesideIt) {
  const PlanningGraph g = openSpace();
  const VisualCostLayer wall = visualWall(30, 20, 22);
  CoarseGrid grid;
  grid.setVisualCostLayer(&wall);
  grid.build(g);
  const Eigen::Vector2d goal(10.5, 0.5), on_wall(0.6, 0.5);
  grid.computeDistances(goal);
  int ix, iy;
  ASSERT_TRUE(grid.worldToCell(on_wall, ix, iy));
  ASSERT_TRUE(grid.visuallyBlocked(ix, iy));
  // The cell east of it is free and on the goal's side: about the straight line.
  const double d = grid.safeDistance({on_wall.cast<float>()});
  EXPECT_GE(d, (on_wall - goal).norm() - 1e-6);
  EXPECT_LE(d, (on_wall - goal).norm() + 1.0);
}

TEST(CoarseGrid, AGoalSeenAsUntraversableIsStillReached) {
  // The goal object itself looks untraversable: a 5 x 5 m blob around it.
  VisualCostLayer layer;
  std::vector<GroundSample> blob;
  for (int y = -2; y <= 2; ++y)
    for (int x = 18; x <= 22; ++x) blob.push_back({{x + 0.5, y + 0.5}, 0.0f});
  for (int k = 0; k < 5; ++k) layer.integrate(blob);
  const Eigen::Vector2d goal(20.5, 0.5), p(-5.5, 0.5);
  CoarseGrid grid;
  grid.setVisualCostLayer(&layer);
  grid.build(openSpace());
  grid.computeDistances(goal);
  EXPECT_NEAR(grid.safeDistance({p.cast<float>()}), 26.0, 1e-4);
  int ix, iy;
  ASSERT_TRUE(grid.worldToCell(goal, ix, iy));
  EXPECT_TRUE(grid.visuallyBlocked(ix, iy));  // opened for that search only
  // Without the clearance it would be sealed.
  CoarseGridParams sealed_params;
  sealed_params.visual_goal_clearance = 0.0;
  CoarseGrid sealed(sealed_params);
  sealed.setVisualCostLayer(&layer);
  sealed.build(openSpace());
  sealed.computeDistances(goal);
  EXPECT_TRUE(std::isinf(sealed.safeDistance({p.cast<float>()})));
  EXPECT_THROW(CoarseGrid(CoarseGridParams{1.0, 10.0, 100, -1.0}), std::invalid_argument);
}

TEST(CoarseGrid, ThePlannerForwardsItsVisualLayerToTheGrid) {
  ScoredGraphPlanner planner;
  const VisualCostLayer wall = visualWall(30, 20, 22);
  planner.setVisualCostLayer(&wall);
  EXPECT_EQ(planner.coarseGrid().visualCostLayer(), &wall);
  planner.setVisualCostLayer(nullptr);
  EXPECT_EQ(planner.coarseGrid().visualCostLayer(), nullptr);
}

// A window round the goal: every distance and d~ up to its exact radius is the whole
// grid's, bit for bit, with the route point; a larger one is larger on the whole grid too.
TEST(CoarseGrid, AWindowRoundTheGoalGivesTheWholeGridsDistancesWithinItsRadius) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0, beyond = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const PlanningGraph g = randomLayout(rng, 120, 60.0, 7.0);
    const Eigen::Vector2d goal(unit(rng) * 200 - 100, unit(rng) * 200 - 100);  // inside or outside
    const double radius = 5.0 + unit(rng) * 80.0;
    CoarseGrid full, window;
    full.build(g);
    full.computeDistances(goal);
    window.buildWindow(g, goal, radius);
    window.computeDistances(goal);
    ASSERT_EQ(window.width(), full.width());
    ASSERT_EQ(window.height(), full.height());
    ASSERT_EQ(window.origin(), full.origin());
    if (std::isinf(window.exactRadius())) {
      EXPECT_EQ(window.windowCells(), size_t(full.width()) * full.height());
    } else {
      EXPECT_EQ(window.exactRadius(), radius);
      EXPECT_LT(window.windowCells(), size_t(full.width()) * full.height());
    }
    const double exact = window.exactRadius();
    for (int iy = 0; iy < full.height(); ++iy)
      for (int ix = 0; ix < full.width(); ++ix) {
        const float d = full.distance(ix, iy), w = window.distance(ix, iy);
        if (d <= exact) {
          ASSERT_EQ(w, d) << ix << "," << iy;
          ASSERT_EQ(window.explored(ix, iy), full.explored(ix, iy));
        }
        if (w <= exact) {
          ASSERT_EQ(w, d);
        }
        ASSERT_GE(w, d);
      }
    for (NodeIndex i : g.frontierIndices()) {
      const CoarseGrid::Way a = full.way(g.node(i).frontier_points, 10.0);
      const CoarseGrid::Way b = window.way(g.node(i).frontier_points, 10.0);
      if (a.distance <= exact) {
        ++compared;
        EXPECT_EQ(b.distance, a.distance);
        ASSERT_EQ(b.route_point.has_value(), a.route_point.has_value());
        if (a.route_point) {
          EXPECT_EQ(*b.route_point, *a.route_point);
        }
      } else {
        ++beyond;
        EXPECT_GT(b.distance, exact);
      }
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(beyond, 200);
}
