#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>

#include <gtest/gtest.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/grid/grid_line.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

namespace {

SyntheticScene cluttered() {
  SyntheticScene scene;
  scene.circles = {{{4.0, 2.0}, 0.8}, {{-3.0, -4.0}, 1.2}, {{6.0, -5.0}, 0.5}, {{-6.0, 5.0}, 1.0}};
  scene.walls = {{{2.0, -8.0}, {2.0, -3.0}, 0.3}, {{-8.0, 1.0}, {-4.0, 1.0}, 0.2}};
  return scene;
}

LocalMap openField(double cx, double cy, int n = 120) {
  Pose2D origin{cx - n * 0.05, cy - n * 0.05, 0.0};
  return LocalMap(n, n, 0.1, origin, std::vector<float>(size_t(n) * n, 1.0f), 0.5f);
}

std::map<NodeId, NavNode> snapshot(const NavGraph& g) {
  std::map<NodeId, NavNode> out;
  g.forEachNode([&](const NavNode& v) { out[v.id] = v; });
  return out;
}

}  // namespace

TEST(NavGraph, SamplesNodesWithClearanceAndOutsideEachOthersFreeRadius) {
  NavGraph graph;
  const LocalMap map = cluttered().sense({0, 0}, LocalMapSensor{});
  graph.update(map);
  ASSERT_GT(graph.numNodes(), 5u);
  const auto nodes = snapshot(graph);
  for (const auto& [id, v] : nodes) {
    int ix, iy;
    ASSERT_TRUE(map.worldToCell(v.position, ix, iy));
    EXPECT_GT(std::min(graph.sdfObstacle().at(ix, iy), graph.sdfUnknown().at(ix, iy)), 0.5f);
    EXPECT_LE(v.free_radius, 4.0f);
    for (const auto& [other_id, u] : nodes) {
      if (other_id < id) {
        EXPECT_GT((v.position - u.position).norm(), u.free_radius);
      }
    }
  }
}

TEST(NavGraph, FrontierPointsLieInUnknownCellsAndGoWhenKnown) {
  NavGraph graph;
  const LocalMap map = cluttered().sense({0, 0}, LocalMapSensor{});
  graph.update(map);
  size_t points = 0;
  graph.forEachNode([&](const NavNode& v) {
    EXPECT_EQ(v.isFrontier(), !v.frontier_points.empty());
    for (const auto& pf : v.frontier_points) {
      int ix, iy;
      ASSERT_TRUE(map.worldToCell(pf.cast<double>(), ix, iy));
      EXPECT_EQ(map.state(ix, iy), CellState::kUnknown);
      ++points;
    }
  });
  ASSERT_GT(points, 100u);
  // The same place seen as an open field: every frontier point inside it is known now.
  graph.update(openField(0, 0, 260));
  graph.forEachNode([&](const NavNode& v) { EXPECT_FALSE(v.isFrontier()) << v.id; });
}

TEST(NavGraph, APocketBehindAGapNarrowerThanTheRobotHoldsNoFrontierPoint) {
  // A known open field, 12 x 12 m, with two unknown pockets walled in by obstacles: one
  // open through a 0.2 m gap (the robot's half width, edge_clearance, is 0.3 m), one
  // through a 1.6 m gap.
  const int n = 120;
  std::vector<float> t(size_t(n) * n, 1.0f);
  auto pocket = [&](int y0, int gap) {
    for (int y = y0 - 3; y < y0 + 13; ++y)
      for (int x = 87; x < 103; ++x) {
        const bool inside = x >= 90 && x < 100 && y >= y0 && y < y0 + 10;
        const bool opening = x < 90 && y >= y0 + 5 - gap / 2 && y < y0 + 5 + (gap + 1) / 2;
        t[size_t(y) * n + x] = inside ? -1.0f : (opening ? 1.0f : 0.0f);
      }
  };
  pocket(20, 2);   // y 2.0-3.0 m, gap 0.2 m
  pocket(80, 16);  // y 8.0-9.0 m, gap 1.6 m
  const LocalMap map(n, n, 0.1, Pose2D{0.0, 0.0, 0.0}, t, 0.5f);
  NavGraph graph;
  graph.update(map);
  ASSERT_GT(graph.numNodes(), 5u);
  size_t narrow = 0, wide = 0;
  graph.forEachNode([&](const NavNode& v) {
    for (const auto& pf : v.frontier_points) (pf.y() < 5.0f ? narrow : wide)++;
  });
  EXPECT_EQ(narrow, 0u);
  EXPECT_GT(wide, 0u);
}

TEST(NavGraph, AssignsEachFrontierPointToTheNearestNodeThatSeesIt) {
  NavGraph graph;
  const LocalMap map = cluttered().sense({0, 0}, LocalMapSensor{});
  graph.update(map);
  const auto nodes = snapshot(graph);
  graph.forEachNode([&](const NavNode& v) {
    for (const auto& pf : v.frontier_points) {
      const Eigen::Vector2d p = pf.cast<double>();
      const double d = (v.position - p).norm();
      for (const auto& [id, u] : nodes) {
        if ((u.position - p).norm() >= d - 1e-4 || id == v.id) continue;
        int tx, ty;
        map.worldToCell(p, tx, ty);
        const bool visible = walkLine(map, u.position, p, [&](int i) {
          return i == map.index(tx, ty) || map.state(i) == CellState::kFree;
        });
        EXPECT_FALSE(visible) << "node " << id << " is nearer (" << (u.position - p).norm() << " < " << d << ") and sees the point owned by " << v.id;
      }
    }
  });
}

TEST(NavGraph, EveryEdgeIsCollisionFreeOnTheMapThatBuiltIt) {
  NavGraph graph;
  const LocalMap map = cluttered().sense({0, 0}, LocalMapSensor{});
  graph.update(map);
  ASSERT_GT(graph.numEdges(), 5u);
  graph.forEachNode([&](const NavNode& v) {
    for (const NavEdge& e : v.edges) {
      const NavNode* u = graph.node(e.to);
      ASSERT_NE(u, nullptr);
      EXPECT_LE((u->position - v.position).norm(), 8.0 + 1e-9);
      EXPECT_GE(e.cost, (u->position - v.position).norm() - 1e-4);
      const bool free = walkLine(map, v.position, u->position, [&](int i) {
        return map.state(i) == CellState::kFree && graph.sdfObstacle().at(i) > 0.3f;
      });
      EXPECT_TRUE(free) << v.id << " - " << e.to;
    }
  });
}

TEST(NavGraph, RemovesNodesThatEndInsideObstaclesWithTheirEdges) {
  NavGraph graph;
  graph.update(openField(0, 0, 200));
  std::vector<NodeId> buried;
  graph.forEachNode([&](const NavNode& v) {
    if (v.position.x() < 0.0) buried.push_back(v.id);
  });
  ASSERT_GT(buried.size(), 2u);
  // A rock appears over the left half of the map.
  const int n = 200;
  std::vector<float> t(n * n, 1.0f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n / 2; ++x) t[y * n + x] = 0.0f;
  const LocalMap rock(n, n, 0.1, Pose2D{-10.0, -10.0, 0.0}, t, 0.5f);
  const auto stats = graph.update(rock);
  EXPECT_GE(stats.nodes_removed, static_cast<int>(buried.size()));
  for (NodeId id : buried) EXPECT_EQ(graph.node(id), nullptr);
  graph.forEachNode([&](const NavNode& v) {
    EXPECT_GE(v.position.x(), 0.0) << "node " << v.id << " inside the rock";
    for (const NavEdge& e : v.edges) EXPECT_NE(graph.node(e.to), nullptr);
  });
}

TEST(NavGraph, KeepsNodesWhoseCellBecameUnknown) {
  NavGraph graph;
  graph.update(openField(0, 0));
  const size_t before = graph.numNodes();
  const int n = 120;
  const LocalMap blind(n, n, 0.1, Pose2D{-6.0, -6.0, 0.0}, std::vector<float>(n * n, NAN), 0.5f);
  graph.update(blind);
  EXPECT_EQ(graph.numNodes(), before);
}

TEST(NavGraph, IsDeterministicForAGivenSeed) {
  const SyntheticScene scene = cluttered();
  NavGraph a, b;
  for (double x = 0; x < 6; x += 0.5) {
    a.update(scene.sense({x, 0}, LocalMapSensor{}));
    b.update(scene.sense({x, 0}, LocalMapSensor{}));
  }
  const auto na = snapshot(a), nb = snapshot(b);
  ASSERT_EQ(na.size(), nb.size());
  for (const auto& [id, v] : na) {
    EXPECT_EQ(v.position, nb.at(id).position);
    EXPECT_EQ(v.frontier_points.size(), nb.at(id).frontier_points.size());
    EXPECT_EQ(v.edges.size(), nb.at(id).edges.size());
  }
}

TEST(NavGraph, StaysConnectedAndRemembersFrontiersBehindTheRobot) {
  const auto route = meanderingRoute(80.0, 5.0, 40.0);
  const SyntheticScene scene =
      SyntheticScene::forest(3, {-15, -25}, {95, 25}, 6.0, 0.4, route, 2.0);
  NavGraph graph;
  for (const auto& p : resampleRoute(route, 0.5)) graph.update(scene.sense(p, LocalMapSensor{}));
  // One connected component.
  const auto ids = graph.nodeIds();
  std::set<NodeId> seen{ids.front()};
  std::queue<NodeId> open;
  open.push(ids.front());
  while (!open.empty()) {
    for (const NavEdge& e : graph.node(open.front())->edges)
      if (seen.insert(e.to).second) open.push(e.to);
    open.pop();
  }
  EXPECT_EQ(seen.size(), ids.size());
  // Frontier nodes near the start (far outside the last map) are still frontier nodes.
  size_t remembered = 0;
  graph.forEachNode([&](const NavNode& v) { remembered += v.isFrontier() && v.position.x() < 10; });
  EXPECT_GT(remembered, 0u);
}

TEST(NavGraph, UpdateTouchesOnlyNodesNearTheMap) {
  const auto route = meanderingRoute(300.0, 0.0, 100.0);
  const SyntheticScene scene =
      SyntheticScene::forest(5, {-15, -25}, {315, 25}, 5.0, 0.4, route, 2.0);
  NavGraph graph;
  size_t local_at_50m = 0, local_at_end = 0;
  for (const auto& p : resampleRoute(route, 1.0)) {
    const auto stats = graph.update(scene.sense(p, LocalMapSensor{}));
    if (std::abs(p.x() - 50.0) < 0.5) local_at_50m = stats.local_nodes;
    local_at_end = stats.local_nodes;
  }
  ASSERT_GT(graph.numNodes(), 4 * local_at_end);
  EXPECT_LT(local_at_end, 2 * local_at_50m);
}

TEST(NavGraph, NearestNodeMatchesBruteForce) {
  NavGraph graph;
  const SyntheticScene scene = cluttered();
  for (double x = -5; x < 30; x += 1.0) graph.update(scene.sense({x, 0.3 * x}, LocalMapSensor{}));
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(3, 1), Eigen::Vector2d(100, -40),
                                  Eigen::Vector2d(-30, 12), Eigen::Vector2d(12, 4)}) {
    double best = INFINITY;
    NodeId best_id = 0;
    graph.forEachNode([&](const NavNode& v) {
      if ((v.position - q).norm() < best) best = (v.position - q).norm(), best_id = v.id;
    });
    ASSERT_TRUE(graph.nearestNode(q).has_value());
    EXPECT_EQ(*graph.nearestNode(q), best_id);
  }
  EXPECT_FALSE(NavGraph().nearestNode({0, 0}).has_value());
}

// The working buffers (SDFs and their scratch, coverage, explored, owned) are sized by the
// local map and counted apart from the graph: they stay put over a drive, the graph grows.
TEST(NavGraph, WorkingBytesFollowTheMapNotTheDistanceDriven) {
  NavGraph graph;
  EXPECT_EQ(graph.workingBytes(), 0u);
  const int n = 120;
  graph.update(openField(0.0, 0.0, n));
  const size_t working = graph.workingBytes();
  const size_t graph_bytes = graph.memoryBytes();
  // Two float SDFs, int32 coverage, byte explored and owned maps over n x n cells at least.
  EXPECT_GE(working, size_t(n) * n * (2 * sizeof(float) + sizeof(int32_t) + 2));
  for (int i = 1; i <= 40; ++i) graph.update(openField(3.0 * i, 0.0, n));
  EXPECT_EQ(graph.workingBytes(), working);
  EXPECT_GT(graph.memoryBytes(), graph_bytes + 10 * sizeof(NavNode));
  // A larger map needs larger buffers.
  graph.update(openField(130.0, 0.0, 2 * n));
  EXPECT_GE(graph.workingBytes(), 3 * working);
}
