// ScoredGraphPlanner's lazy exits (params.exhaustive false, the default) against the
// exhaustive plan (d~ of every frontier on a grid over the whole graph, as every plan
// computed it before): the same status, chosen frontier, path, costs, runner-up and
// commitment over sequences of growing random graphs, with the robot and the goal moving
// and the graph changing behind the robot (frontiers explored, edges removed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "strip_graph.h"
#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_core/planning/visual_cost_layer.h"

namespace wildos {
namespace {

bool near(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-6 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

void expectSameChoice(const std::optional<FrontierChoice>& a, const std::optional<FrontierChoice>& b,
                      const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a) return;
  EXPECT_EQ(a->id, b->id) << what;
  EXPECT_EQ(a->bin, b->bin) << what;
  EXPECT_TRUE(near(a->score, b->score)) << what;
  EXPECT_TRUE(near(a->safe_distance, b->safe_distance)) << what << " " << a->safe_distance << " " << b->safe_distance;
  EXPECT_TRUE(near(a->path_cost, b->path_cost)) << what;
  EXPECT_TRUE(near(a->cost, b->cost)) << what << " " << a->cost << " " << b->cost;
}

void expectSamePlan(const PlanResult& lazy, const PlanResult& ref, const PlanningGraph& g,
                    const Eigen::Vector2d& robot, const Eigen::Vector2d& goal, double report_radius,
                    const std::string& what) {
  ASSERT_EQ(lazy.status, ref.status) << what;
  EXPECT_EQ(lazy.start_node, ref.start_node) << what;
  EXPECT_EQ(lazy.chosen_frontier, ref.chosen_frontier) << what;
  EXPECT_EQ(lazy.node_path, ref.node_path) << what;
  ASSERT_EQ(lazy.path.size(), ref.path.size()) << what;
  for (size_t k = 0; k < lazy.path.size(); ++k) EXPECT_LT((lazy.path[k] - ref.path[k]).norm(), 1e-9) << what;
  EXPECT_LT((lazy.local_goal - ref.local_goal).norm(), 1e-9) << what;
  EXPECT_TRUE(near(lazy.cost, ref.cost)) << what << " " << lazy.cost << " vs " << ref.cost;
  EXPECT_EQ(lazy.held_by_commitment, ref.held_by_commitment) << what;
  EXPECT_EQ(lazy.visual_layer_ignored, ref.visual_layer_ignored) << what;
  expectSameChoice(lazy.chosen, ref.chosen, what + " chosen");
  expectSameChoice(lazy.runner_up, ref.runner_up, what + " runner-up");
  // Every edge the lazy plan reports with a finite cost is the exhaustive one, in node order.
  std::vector<const FrontierEdge*> by_id(g.numNodes() + 2, nullptr);
  for (const FrontierEdge& e : ref.frontier_edges) by_id[*g.indexOf(e.id)] = &e;
  std::optional<NodeIndex> last;
  for (const FrontierEdge& e : lazy.frontier_edges) {
    const NodeIndex i = *g.indexOf(e.id);
    if (last) {
      EXPECT_LT(*last, i) << what;
    }
    last = i;
    const FrontierEdge* r = by_id[i];
    ASSERT_NE(r, nullptr) << what;
    EXPECT_EQ(e.blacklisted, r->blacklisted) << what;
    if (std::isinf(e.safe_distance) && std::isfinite(r->safe_distance)) {
      // Not resolved: then its d~ is beyond the window, far more than the way ahead.
      EXPECT_GT(r->safe_distance, (robot - goal).norm() + 30.0) << what;
      continue;
    }
    EXPECT_EQ(e.bin, r->bin) << what;
    EXPECT_TRUE(near(e.safe_distance, r->safe_distance)) << what;
    EXPECT_TRUE(near(e.cost, r->cost)) << what;
  }
  // ... and every frontier near the robot is there (the nodelet's decision record).
  if (!ref.frontier_edges.empty()) {
    std::vector<NodeIndex> nearby;
    g.nodesWithin(robot, report_radius, nearby);
    for (NodeIndex i : nearby) {
      if (!g.node(i).is_frontier) continue;
      bool found = false;
      for (const FrontierEdge& e : lazy.frontier_edges) found = found || e.id == g.node(i).id;
      EXPECT_TRUE(found) << what << ": frontier " << g.node(i).id << " near the robot not reported";
    }
  }
}

// A graph grown along a wandering drive: nodes around the robot's track, frontiers at
// the edge of the driven corridor and ahead, some with scores; behind the robot, old
// frontiers get explored and edges go.
struct Drive {
  std::mt19937 rng;
  StripLayout layout;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  double heading = 0.0;
  NodeId next_id = 1;
  explicit Drive(unsigned seed) : rng(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

  void step(double metres, double width) {
    heading += uniform(-0.25, 0.25);
    const Eigen::Vector2d dir(std::cos(heading), std::sin(heading)), side(-dir.y(), dir.x());
    const int n = static_cast<int>(metres * 2.0);
    for (int k = 0; k < n; ++k) {
      StripNode v;
      v.id = next_id++;
      const double along = uniform(0.0, metres), across = uniform(-width / 2, width / 2);
      v.position = robot + along * dir + across * side;
      v.explored_radius = static_cast<float>(uniform(2.0, 6.0));
      v.frontier = std::abs(across) > width / 2 - 3.0 || uniform(0, 1) < 0.05;
      if (v.frontier) {
        const double centre = std::atan2(across >= 0 ? side.y() : -side.y(), across >= 0 ? side.x() : -side.x());
        const int points = 1 + static_cast<int>(uniform(0, 6));
        for (int p = 0; p < points; ++p) {
          const double a = centre + uniform(-0.8, 0.8);
          v.frontier_points.push_back(
              (v.position + v.explored_radius * Eigen::Vector2d(std::cos(a), std::sin(a))).cast<float>());
        }
      }
      layout.nodes.push_back(v);
    }
    robot += metres * dir;
    // Edges from the new nodes to every node within 6 m (costs a little above the length).
    const size_t first = layout.nodes.size() - static_cast<size_t>(n);
    for (size_t i = first; i < layout.nodes.size(); ++i)
      for (size_t j = 0; j < i; ++j) {
        const double d = (layout.nodes[i].position - layout.nodes[j].position).norm();
        if (d <= 6.0) layout.edges.push_back({layout.nodes[j].id, layout.nodes[i].id, static_cast<float>(d * uniform(1.0, 1.3))});
      }
    // Behind the robot: some frontiers explored, some edges removed.
    for (StripNode& v : layout.nodes) {
      if (v.frontier && (v.position - robot).norm() > 15.0 && uniform(0, 1) < 0.05) {
        v.frontier = false;
        v.frontier_points.clear();
      }
    }
    for (size_t k = 0; k < layout.edges.size();) {
      if (uniform(0, 1) < 0.01) {
        layout.edges[k] = layout.edges.back();
        layout.edges.pop_back();
      } else {
        ++k;
      }
    }
  }

  PlanningGraph graph(unsigned score_seed) {
    PlanningGraph g = stripGraph(layout);
    std::mt19937 r(score_seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (NodeIndex i : g.frontierIndices()) {
      if (unit(r) >= 0.7f) continue;
      std::vector<float> s(static_cast<size_t>(g.numBins()));
      for (float& x : s) x = unit(r);
      g.setScores(g.node(i).id, s, 5.0f);
    }
    return g;
  }
};

ScoredGraphPlannerParams shipped() {
  ScoredGraphPlannerParams p;
  p.bin_lookahead = 10.0;
  p.score_horizon = 10.0;
  p.distance_weight = 2.0;
  p.start_radius = 2.0;
  p.commitment.enabled = true;
  p.commitment.radius = 10.0;
  p.commitment.grace_plans = 8;
  return p;
}

void runDrive(const ScoredGraphPlannerParams& base, unsigned seed, int steps,
              const VisualCostLayer* layer = nullptr) {
  ScoredGraphPlannerParams lazy_params = base, ref_params = base;
  lazy_params.exhaustive = false;
  ref_params.exhaustive = true;
  ScoredGraphPlanner lazy(lazy_params), ref(ref_params);
  lazy.setVisualCostLayer(layer);
  ref.setVisualCostLayer(layer);
  Drive drive(seed);
  std::mt19937 rng(seed + 1000);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector2d goal(300.0, 40.0);
  int approximate = 0, exact = 0;
  for (int t = 0; t < steps; ++t) {
    drive.step(4.0 + 4.0 * unit(rng), 24.0);
    PlanningGraph g = drive.graph(seed * 100 + static_cast<unsigned>(t));
    // Now and then the goal moves: far ahead, behind the robot, or into the graph.
    const double u = unit(rng);
    if (u < 0.1) goal = drive.robot + Eigen::Vector2d(unit(rng) * 400 - 200, unit(rng) * 400 - 200);
    else if (u < 0.15) goal = drive.layout.nodes[static_cast<size_t>(unit(rng) * drive.layout.nodes.size())].position;
    const GoalMode mode = unit(rng) < 0.1 ? GoalMode::kSearchAround : GoalMode::kReach;
    if (unit(rng) < 0.05 && g.numFrontierNodes() > 0) {  // a failed frontier and its neighbours
      std::vector<NodeId> bl;
      const NodeIndex f = g.frontierIndices()[static_cast<size_t>(unit(rng) * g.numFrontierNodes())];
      std::vector<NodeIndex> around;
      g.nodesWithin(g.node(f).position, 5.0, around);
      for (NodeIndex i : around) bl.push_back(g.node(i).id);
      lazy.setBlacklist(bl);
      ref.setBlacklist(bl);
    }
    const Eigen::Vector2d robot = drive.robot + Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
    const PlanResult a = lazy.plan(g, robot, goal, mode);
    const PlanResult b = ref.plan(g, robot, goal, mode);
    const std::string what = "seed " + std::to_string(seed) + " step " + std::to_string(t) + " (" +
                             std::to_string(g.numNodes()) + " nodes)";
    expectSamePlan(a, b, g, robot, goal, base.report_radius, what);
    if (::testing::Test::HasFailure()) return;
    approximate += b.status == PlanStatus::kApproximateSolution;
    exact += b.status == PlanStatus::kExactSolution;
  }
  // The drive exercised what it is for.
  EXPECT_GT(approximate, steps / 3);
}

TEST(ScoredGraphPlannerLazy, SameAsExhaustiveShippedParams) {
  for (unsigned seed = 1; seed <= 6; ++seed) runDrive(shipped(), seed, 60);
}

TEST(ScoredGraphPlannerLazy, SameAsExhaustivePaperParams) {
  ScoredGraphPlannerParams p;  // Algorithm 9: z d~, the straight heading, no commitment
  for (unsigned seed = 11; seed <= 14; ++seed) runDrive(p, seed, 60);
}

TEST(ScoredGraphPlannerLazy, SameAsExhaustiveVanilla) {
  ScoredGraphPlannerParams p = shipped();
  p.constant_z = 2.0;
  p.distance_weight = 1.0;
  for (unsigned seed = 21; seed <= 23; ++seed) runDrive(p, seed, 60);
}

// A river the cameras saw across the way, 60 m ahead of the start (with a ford, or
// without one over 400 m): the window is laid over the layer's blocked cells as the
// whole grid is, and the plan is the same.
TEST(ScoredGraphPlannerLazy, SameAsExhaustiveWithAVisualLayer) {
  for (const bool ford : {true, false}) {
    VisualCostLayer layer;
    std::vector<GroundSample> river;
    for (double y = -200.0; y < 200.0; y += 0.5)
      if (!ford || y < 10.0 || y > 14.0) river.push_back({{60.5, y}, 0.05f});
    for (int k = 0; k < layer.params().min_observations; ++k) layer.integrate(river);
    ASSERT_TRUE(layer.blocked(Eigen::Vector2d(60.5, -50.25)));
    for (unsigned seed = 31; seed <= 33; ++seed) runDrive(shipped(), seed, 25, &layer);
  }
}

// On the soak's strip the lazy plan's grid is a window near the head of the strip, not
// the whole strip, and it does not grow with the strip's length.
TEST(ScoredGraphPlannerLazy, WorkDoesNotGrowWithTheStripBehind) {
  size_t cells[2] = {0, 0}, full_cells = 0;
  const double lengths[2] = {300.0, 3000.0};
  for (int k = 0; k < 2; ++k) {
    const StripLayout layout = stripLayout(lengths[k], 5);
    PlanningGraph g = stripGraph(layout);
    scoreStrip(g, 6);
    const Eigen::Vector2d robot(lengths[k] - 2.0, 0.0), goal(lengths[k] + 100.0, 0.0);
    ScoredGraphPlannerParams p = shipped();
    ScoredGraphPlanner lazy(p);
    p.exhaustive = true;
    ScoredGraphPlanner ref(p);
    const PlanResult a = lazy.plan(g, robot, goal), b = ref.plan(g, robot, goal);
    expectSamePlan(a, b, g, robot, goal, p.report_radius, "strip " + std::to_string(lengths[k]));
    cells[k] = lazy.coarseGrid().windowCells();
    full_cells = size_t(ref.coarseGrid().width()) * size_t(ref.coarseGrid().height());
    std::printf("strip %.0f m: window %zu cells of %d x %d, exact radius %.1f, %zu edges of %zu\n", lengths[k],
                cells[k], lazy.coarseGrid().width(), lazy.coarseGrid().height(), lazy.coarseGrid().exactRadius(),
                a.frontier_edges.size(), b.frontier_edges.size());
    EXPECT_LT(a.frontier_edges.size(), b.frontier_edges.size() / 2 + 1);
  }
  // Ten times the strip, not ten times the window (the longer one grew once, for the
  // runner-up's bound); and a small part of its whole grid.
  EXPECT_LT(cells[1], cells[0] * 2);
  EXPECT_LT(cells[1] * 20, full_cells);
  EXPECT_GT(cells[1], 0u);
}

}  // namespace
}  // namespace wildos
