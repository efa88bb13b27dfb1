#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/planning/planning_graph.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

namespace {

SyntheticScene cluttered() {
  SyntheticScene scene;
  scene.circles = {{{4.0, 2.0}, 0.8}, {{-3.0, -4.0}, 1.2}, {{6.0, -5.0}, 0.5}};
  scene.walls = {{{2.0, -8.0}, {2.0, -3.0}, 0.3}};
  return scene;
}

PlanningGraph randomGraph(uint32_t seed, int n, double extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-extent, extent);
  PlanningGraph g;
  for (int i = 0; i < n; ++i)
    g.addNode(NodeId(3 * i + 1), {coord(rng), coord(rng)}, 1.0f, i % 3 == 0);
  return g;
}

}  // namespace

TEST(PlanningGraph, CopiesNodesEdgesAndFrontiersOfANavigationGraph) {
  NavGraph nav;
  nav.update(cluttered().sense({0, 0}, LocalMapSensor{}));
  ASSERT_GT(nav.numNodes(), 5u);
  ASSERT_GT(nav.numEdges(), 5u);
  const PlanningGraph g = PlanningGraph::fromNavGraph(nav);
  EXPECT_EQ(g.numNodes(), nav.numNodes());
  EXPECT_EQ(g.numEdges(), nav.numEdges());
  EXPECT_EQ(g.numBins(), 16);
  size_t frontiers = 0;
  nav.forEachNode([&](const NavNode& v) {
    const auto i = g.indexOf(v.id);
    ASSERT_TRUE(i.has_value()) << v.id;
    const PlanningNode& u = g.node(*i);
    EXPECT_EQ(u.id, v.id);
    EXPECT_EQ(u.position, v.position);
    EXPECT_EQ(u.explored_radius, v.explored_radius);
    EXPECT_EQ(u.is_frontier, v.isFrontier());
    EXPECT_EQ(u.frontier_points, v.frontier_points);
    EXPECT_FALSE(g.hasScores(*i));
    frontiers += v.isFrontier();
    // Same neighbours with the same costs, each edge seen from both ends.
    std::multiset<std::pair<NodeId, float>> expected, copied;
    for (const NavEdge& e : v.edges) expected.insert({e.to, e.cost});
    for (const PlanningEdge& e : g.edges(*i)) copied.insert({g.node(e.to).id, e.cost});
    EXPECT_EQ(copied, expected) << v.id;
  });
  EXPECT_EQ(g.numFrontierNodes(), frontiers);
  ASSERT_GT(frontiers, 0u);
  for (NodeIndex i : g.frontierIndices()) EXPECT_TRUE(g.node(i).is_frontier);
}

TEST(PlanningGraph, RejectsDuplicateIdsAndInvalidNodes) {
  PlanningGraph g;
  g.addNode(7, {0, 0}, 1.0f, false);
  EXPECT_THROW(g.addNode(7, {1, 1}, 1.0f, false), std::invalid_argument);
  EXPECT_THROW(g.addNode(8, {std::nan(""), 0}, 1.0f, false), std::invalid_argument);
  EXPECT_THROW(g.addNode(9, {0, 0}, -1.0f, false), std::invalid_argument);
  EXPECT_EQ(g.numNodes(), 1u);
  EXPECT_THROW(PlanningGraph(0), std::invalid_argument);
}

TEST(PlanningGraph, EdgesAreUndirectedAndInvalidOnesAreRejected) {
  PlanningGraph g;
  const NodeIndex a = g.addNode(10, {0, 0}, 1.0f, false);
  const NodeIndex b = g.addNode(20, {3, 4}, 1.0f, true);
  g.addEdge(10, 20, 5.5f);
  EXPECT_EQ(g.numEdges(), 1u);
  ASSERT_EQ(g.edges(a).size(), 1u);
  ASSERT_EQ(g.edges(b).size(), 1u);
  EXPECT_EQ(g.edges(a)[0].to, b);
  EXPECT_EQ(g.edges(b)[0].to, a);
  EXPECT_FLOAT_EQ(g.edges(b)[0].cost, 5.5f);
  EXPECT_THROW(g.addEdge(10, 99, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.addEdge(10, 10, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.addEdge(10, 20, -1.0f), std::invalid_argument);
  EXPECT_THROW(g.addEdge(10, 20, std::numeric_limits<float>::infinity()), std::invalid_argument);
  EXPECT_EQ(g.numEdges(), 1u);
}

TEST(PlanningGraph, HeadingBinIsTheNearestBinCentreAndWraps) {
  const double w = 2.0 * M_PI / 16;
  auto dir = [](double a) { return Eigen::Vector2d(std::cos(a), std::sin(a)); };
  EXPECT_EQ(PlanningGraph::headingBin({1, 0}, 16), 0);
  EXPECT_EQ(PlanningGraph::headingBin({0, 1}, 16), 4);
  EXPECT_EQ(PlanningGraph::headingBin({-1, 0}, 16), 8);
  EXPECT_EQ(PlanningGraph::headingBin({-1, -0.0}, 16), 8);  // atan2 = -pi
  EXPECT_EQ(PlanningGraph::headingBin({0, -1}, 16), 12);
  EXPECT_EQ(PlanningGraph::headingBin(dir(0.4 * w), 16), 0);
  EXPECT_EQ(PlanningGraph::headingBin(dir(0.6 * w), 16), 1);
  EXPECT_EQ(PlanningGraph::headingBin(dir(-0.4 * w), 16), 0);
  EXPECT_EQ(PlanningGraph::headingBin(dir(-0.6 * w), 16), 15);
  // Against a brute-force search for the angularly nearest bin centre.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int n : {1, 4, 16, 72}) {
    for (int k = 0; k < 500; ++k) {
      const double a = angle(rng);
      int best = 0;
      double best_gap = 1e9;
      for (int b = 0; b < n; ++b) {
        const double gap = std::abs(std::remainder(a - b * 2.0 * M_PI / n, 2.0 * M_PI));
        if (gap < best_gap) best_gap = gap, best = b;
      }
      EXPECT_EQ(PlanningGraph::headingBin(3.0 * dir(a), n), best) << a << " " << n;
    }
  }
}

TEST(PlanningGraph, ScoresAreAbsentUntilSetAndCanBeReplacedAndCleared) {
  PlanningGraph g(4);
  const NodeIndex a = g.addNode(1, {0, 0}, 1.0f, true);
  const NodeIndex b = g.addNode(2, {5, 0}, 1.0f, true);
  EXPECT_FALSE(g.hasScores(a));
  EXPECT_EQ(g.scores(a), nullptr);
  EXPECT_TRUE(std::isinf(g.scoreDistance(a)));

  g.setScores(1, {0.1f, 0.2f, 0.3f, 0.4f}, 6.0f);
  ASSERT_TRUE(g.hasScores(a));
  EXPECT_FLOAT_EQ(g.scores(a)[2], 0.3f);
  EXPECT_FLOAT_EQ(g.scoreDistance(a), 6.0f);
  EXPECT_FALSE(g.hasScores(b));

  g.setScores(1, {0.9f, 0.8f, 0.7f, 0.6f}, 2.0f);
  EXPECT_FLOAT_EQ(g.scores(a)[0], 0.9f);
  EXPECT_FLOAT_EQ(g.scoreDistance(a), 2.0f);

  // A cleared slot is reused without disturbing the other nodes' scores.
  g.clearScores(1);
  EXPECT_FALSE(g.hasScores(a));
  g.setScores(2, {0.5f, 0.5f, 0.5f, 0.25f}, std::numeric_limits<float>::infinity());
  EXPECT_FALSE(g.hasScores(a));
  ASSERT_TRUE(g.hasScores(b));
  EXPECT_FLOAT_EQ(g.scores(b)[3], 0.25f);
  EXPECT_TRUE(std::isinf(g.scoreDistance(b)));
  g.setScores(1, {0.1f, 0.1f, 0.1f, 0.1f}, 1.0f);
  EXPECT_FLOAT_EQ(g.scores(b)[3], 0.25f);
  EXPECT_FLOAT_EQ(g.scores(a)[3], 0.1f);

  EXPECT_THROW(g.setScores(1, {0.1f}, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.setScores(42, {0.1f, 0.1f, 0.1f, 0.1f}, 1.0f), std::invalid_argument);
}

TEST(PlanningGraph, RefusesScoresThatAreNotFiniteAndKeepsTheEarlierOnes) {
  PlanningGraph g(4);
  const NodeIndex a = g.addNode(1, {0, 0}, 1.0f, true);
  const NodeIndex b = g.addNode(2, {5, 0}, 1.0f, true);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(g.setScores(2, {0.1f, nan, 0.3f, 0.4f}, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.setScores(2, {0.1f, 0.2f, inf, 0.4f}, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.setScores(2, {-inf, 0.2f, 0.3f, 0.4f}, 1.0f), std::invalid_argument);
  EXPECT_THROW(g.setScores(2, {0.1f, 0.2f, 0.3f, 0.4f}, nan), std::invalid_argument);
  EXPECT_THROW(g.setScores(2, {0.1f, 0.2f, 0.3f, 0.4f}, -1.0f), std::invalid_argument);
  EXPECT_FALSE(g.hasScores(b));  // nothing half-written
  g.setScores(1, {0.1f, 0.2f, 0.3f, 0.4f}, 6.0f);
  EXPECT_THROW(g.setScores(1, {nan, nan, nan, nan}, 1.0f), std::invalid_argument);
  ASSERT_TRUE(g.hasScores(a));
  EXPECT_FLOAT_EQ(g.scores(a)[0], 0.1f);
  EXPECT_FLOAT_EQ(g.scoreDistance(a), 6.0f);
}

TEST(PlanningGraph, NearestNodeMatchesABruteForceSearch) {
  const PlanningGraph g = randomGraph(11, 400, 100.0);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> coord(-400.0, 400.0);
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    double best = 1e18;
    for (NodeIndex i = 0; i < g.numNodes(); ++i)
      best = std::min(best, (g.node(i).position - p).norm());
    const auto found = g.nearestNode(p);
    ASSERT_TRUE(found.has_value());
    EXPECT_DOUBLE_EQ((g.node(*found).position - p).norm(), best) << p.transpose();
  }
  EXPECT_FALSE(g.nearestNode({std::nan(""), 0.0}).has_value());
  EXPECT_FALSE(PlanningGraph().nearestNode({0, 0}).has_value());
  // Far outside the graph the answer is still the nearest node.
  const Eigen::Vector2d far(1e6, -1e6);
  double best = 1e18;
  for (NodeIndex i = 0; i < g.numNodes(); ++i)
    best = std::min(best, (g.node(i).position - far).norm());
  const auto found = g.nearestNode(far);
  ASSERT_TRUE(found.has_value());
  EXPECT_DOUBLE_EQ((g.node(*found).position - far).norm(), best);
}

TEST(PlanningGraph, NodesWithinARadiusMatchABruteForceSearch) {
  const PlanningGraph g = randomGraph(21, 300, 50.0);
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> coord(-60.0, 60.0);
  std::uniform_real_distribution<double> radius(0.0, 15.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    const double r = radius(rng);
    std::vector<NodeIndex> found;
    g.nodesWithin(p, r, found);
    std::set<NodeIndex> expected;
    for (NodeIndex i = 0; i < g.numNodes(); ++i)
      if ((g.node(i).position - p).norm() <= r) expected.insert(i);
    EXPECT_EQ(std::set<NodeIndex>(found.begin(), found.end()), expected);
    EXPECT_EQ(found.size(), expected.size());
  }
}

TEST(PlanningGraph, LooksUpDenseAndSparseIdsAlike) {
  PlanningGraph g;
  const std::vector<NodeId> ids = {5, 4000000000u, 70000, 1, 123456789, 0};
  for (size_t k = 0; k < ids.size(); ++k)
    EXPECT_EQ(g.addNode(ids[k], {double(k), 0.0}, 0.0f, false), NodeIndex(k));
  for (size_t k = 0; k < ids.size(); ++k) {
    ASSERT_TRUE(g.indexOf(ids[k]).has_value()) << ids[k];
    EXPECT_EQ(*g.indexOf(ids[k]), NodeIndex(k));
    EXPECT_THROW(g.addNode(ids[k], {0.0, 0.0}, 0.0f, false), std::invalid_argument);
  }
  EXPECT_FALSE(g.indexOf(2).has_value());
  EXPECT_FALSE(g.indexOf(4000000001u).has_value());
  g.addEdge(4000000000u, 0, 1.0f);
  g.addEdge(123456789, 70000, 2.0f);
  EXPECT_EQ(g.edges(*g.indexOf(0))[0].to, *g.indexOf(4000000000u));
  EXPECT_EQ(g.numEdges(), 2u);
}

// addEdges is the planner nodelet's copy of a message's edges: the same adjacency, in
// the same order (the searches break ties by it), as addEdge edge by edge, with the
// edges that name an unknown node skipped as the nodelet skipped them.
TEST(PlanningGraph, AddEdgesBuildsExactlyWhatAddEdgeOneByOneBuilds) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 5 + static_cast<int>(unit(rng) * 200);
    PlanningGraph one, bulk;
    std::vector<NodeId> ids;
    for (int i = 0; i < n; ++i) {
      // Dense ids, and some far beyond them (the sparse table).
      const NodeId id = unit(rng) < 0.1 ? NodeId(5000000 + i) : NodeId(3 * i + 1);
      ids.push_back(id);
      const Eigen::Vector2d p(100.0 * unit(rng), 100.0 * unit(rng));
      one.addNode(id, p, 2.0f, false);
      bulk.addNode(id, p, 2.0f, false);
    }
    one.addEdge(ids[0], ids[1], 1.0f);  // a list that is not empty before
    bulk.addEdge(ids[0], ids[1], 1.0f);
    std::vector<PlanningGraph::IdEdge> edges;
    size_t unknown = 0;
    for (int k = 0, m = static_cast<int>(unit(rng) * 6 * n); k < m; ++k) {
      const NodeId a = ids[static_cast<size_t>(unit(rng) * n)];
      NodeId b = ids[static_cast<size_t>(unit(rng) * n)];
      if (a == b) continue;
      if (unit(rng) < 0.05) {
        b = NodeId(900000 + k);  // a node the message does not carry
        ++unknown;
      }
      edges.push_back({a, b, static_cast<float>(10.0 * unit(rng))});
    }
    for (const PlanningGraph::IdEdge& e : edges)
      if (one.indexOf(e.a) && one.indexOf(e.b)) one.addEdge(e.a, e.b, e.cost);
    EXPECT_EQ(bulk.addEdges(edges), unknown);
    ASSERT_EQ(bulk.numEdges(), one.numEdges());
    for (NodeIndex i = 0; i < one.numNodes(); ++i) {
      ASSERT_EQ(bulk.edges(i).size(), one.edges(i).size()) << "trial " << trial;
      for (size_t k = 0; k < one.edges(i).size(); ++k) {
        EXPECT_EQ(bulk.edges(i)[k].to, one.edges(i)[k].to);
        EXPECT_EQ(bulk.edges(i)[k].cost, one.edges(i)[k].cost);
      }
    }
  }
}

TEST(PlanningGraph, AddEdgesRefusesABadEdgeAndThenAddsNone) {
  PlanningGraph g;
  g.addNode(1, {0.0, 0.0}, 1.0f, false);
  g.addNode(2, {1.0, 0.0}, 1.0f, false);
  g.addNode(3, {2.0, 0.0}, 1.0f, false);
  EXPECT_THROW(g.addEdges({{1, 2, 1.0f}, {2, 2, 1.0f}}), std::invalid_argument);
  EXPECT_THROW(g.addEdges({{1, 2, 1.0f}, {2, 3, -1.0f}}), std::invalid_argument);
  EXPECT_THROW(g.addEdges({{1, 2, 1.0f}, {2, 3, std::numeric_limits<float>::quiet_NaN()}}),
               std::invalid_argument);
  EXPECT_EQ(g.numEdges(), 0u);
  EXPECT_EQ(g.addEdges({{1, 2, 1.0f}, {2, 7, 1.0f}, {2, 3, 0.5f}}), 1u);
  EXPECT_EQ(g.numEdges(), 2u);
  EXPECT_EQ(g.edges(1).size(), 2u);
}

TEST(PlanningGraph, NodesInABoxMatchABruteForceSearch) {
  const PlanningGraph g = randomGraph(31, 300, 50.0);
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> coord(-60.0, 60.0), size(0.0, 40.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d lo(coord(rng), coord(rng));
    const Eigen::Vector2d hi = lo + Eigen::Vector2d(size(rng), size(rng));
    std::vector<NodeIndex> found;
    g.nodesInBox(lo, hi, found);
    std::set<NodeIndex> expected;
    for (NodeIndex i = 0; i < g.numNodes(); ++i) {
      const Eigen::Vector2d& p = g.node(i).position;
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y()) expected.insert(i);
    }
    EXPECT_EQ(std::set<NodeIndex>(found.begin(), found.end()), expected);
    EXPECT_EQ(found.size(), expected.size());
  }
}

// The extents the coarse grid lays itself over, kept as nodes are added: the same as a
// walk over every node (the grid's own loop before), NaN frontier points left out.
TEST(PlanningGraph, ExtentsMatchAWalkOverEveryNode) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> coord(-80.0, 80.0), radius(0.0, 8.0);
  std::uniform_real_distribution<float> offset(-9.0f, 9.0f);
  PlanningGraph g;
  EXPECT_FALSE(g.extentLo().allFinite());
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    std::vector<Eigen::Vector2f> points;
    for (int k = 0; k < i % 4; ++k) points.push_back(p.cast<float>() + Eigen::Vector2f(offset(rng), offset(rng)));
    if (i % 17 == 0) points.push_back(Eigen::Vector2f(std::nanf(""), 1.0f));
    g.addNode(NodeId(i), p, static_cast<float>(radius(rng)), !points.empty(), points);
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double max_r = 0.0, reach = 0.0;
  for (NodeIndex i = 0; i < g.numNodes(); ++i) {
    const PlanningNode& v = g.node(i);
    lo = lo.cwiseMin(v.position - Eigen::Vector2d::Constant(v.explored_radius));
    hi = hi.cwiseMax(v.position + Eigen::Vector2d::Constant(v.explored_radius));
    max_r = std::max(max_r, double(v.explored_radius));
    for (const Eigen::Vector2f& p : v.frontier_points) {
      if (!p.allFinite()) continue;
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
      reach = std::max(reach, (p.cast<double>() - v.position).norm());
    }
  }
  EXPECT_EQ(g.extentLo(), lo);
  EXPECT_EQ(g.extentHi(), hi);
  EXPECT_EQ(g.maxExploredRadius(), max_r);
  EXPECT_EQ(g.maxFrontierReach(), reach);
}
