// One plan of the scored-graph planner (Algorithm 9: coarse grid, d~ of every
// frontier, Dijkstra to the auxiliary goal, local goal) on navigation graphs of
// 1,000 and 10,000 nodes grown by NavGraph along the kilometre-long forest route
// of the navigation-graph benchmark, with 100 or 1,000 frontier nodes (and all of
// the frontiers the graph has), for a goal ahead of the robot and one behind it;
// and the copy of a NavGraph into a PlanningGraph. BM_PlanVisualWall: the same plan
// with and without a VisualCostLayer that holds a river the cameras saw ahead.
//
// Why grown graphs rather than synthesised layouts: the planner's cost depends on
// the node density (about 10 nodes per metre of route), the degree (about 40
// neighbours), the explored radii (which set the free cells of the coarse grid)
// and the number of frontier points per node; NavGraph gives all of them as the
// robot would. The frontier count is set by keeping every k-th frontier node
// (spread along the route) and turning the others into explored nodes.

#include <map>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>

#include "wildos_core/graph/nav_graph.h"
#include "scoring_scenes.h"
#include "strip_graph.h"
#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_core/planning/visual_cost_layer.h"
#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

namespace {

struct Grown {
  NavGraph graph;
  Eigen::Vector2d robot;  // where the robot is after growing it
};

// The graphs after driving until they have 1,000 and 10,000 nodes (one drive).
const std::map<size_t, Grown>& grownGraphs() {
  static const std::map<size_t, Grown> graphs = [] {
    const auto line = meanderingRoute(1100.0, 15.0, 120.0);
    const SyntheticScene scene =
        SyntheticScene::forest(7, {-20, -40}, {1120, 40}, 3.5, 0.4, line, 1.5);
    const auto poses = resampleRoute(line, 0.2);  // 5 Hz local maps at 1 m/s
    std::map<size_t, Grown> out;
    NavGraph graph;
    RollingMap rolling;
    for (size_t k = 0; k < poses.size(); ++k) {
      graph.update(rolling.integrate(scene.sense(poses[k], LocalMapSensor{})));
      for (size_t n : {size_t(1000), size_t(10000)})
        if (graph.numNodes() >= n && !out.count(n)) out.emplace(n, Grown{graph, poses[k]});
      if (out.size() == 2) break;
    }
    return out;
  }();
  return graphs;
}

// frontiers = 0 keeps every frontier the graph has. 80 % of the kept frontiers
// carry 16 random heading scores (the worst case for the search: well-scored
// frontiers anywhere along the route), the rest are unscored (s_def).
PlanningGraph planningGraph(const NavGraph& nav, size_t frontiers) {
  size_t total = 0;
  nav.forEachNode([&](const NavNode& v) { total += v.isFrontier(); });
  const size_t keep = frontiers == 0 ? total : std::min(frontiers, total);
  PlanningGraph g;
  g.reserve(nav.numNodes());
  size_t seen = 0;
  nav.forEachNode([&](const NavNode& v) {
    // Keep frontier number seen when it crosses the next multiple of total/keep.
    bool frontier = false;
    if (v.isFrontier()) {
      frontier = (seen * keep) / total != ((seen + 1) * keep) / total;
      ++seen;
    }
    g.addNode(v.id, v.position, v.explored_radius, frontier,
              frontier ? v.frontier_points : std::vector<Eigen::Vector2f>{});
  });
  nav.forEachNode([&](const NavNode& v) {
    for (const NavEdge& e : v.edges)
      if (e.to > v.id) g.addEdge(v.id, e.to, e.cost);
  });
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (NodeIndex i : g.frontierIndices()) {
    if (unit(rng) >= 0.8f) continue;
    std::vector<float> s(16);
    for (float& x : s) x = unit(rng);
    g.setScores(g.node(i).id, s, 5.0f);
  }
  return g;
}

// Args: nodes, frontier nodes (0 = all the graph has), goal (0 = 300 m ahead of
// the robot beyond the route's end, outside the coarse grid; 1 = 40 m beside the
// route's start, a kilometre behind the robot, inside the grid).
void BM_Plan(benchmark::State& state) {
  const Grown& grown = grownGraphs().at(static_cast<size_t>(state.range(0)));
  const PlanningGraph graph = planningGraph(grown.graph, static_cast<size_t>(state.range(1)));
  const Eigen::Vector2d goal = state.range(2) == 0
                                   ? Eigen::Vector2d(grown.robot + Eigen::Vector2d(300.0, 50.0))
                                   : Eigen::Vector2d(20.0, 40.0);
  ScoredGraphPlanner planner;
  PlanResult result;
  for (auto _ : state) {
    result = planner.plan(graph, grown.robot, goal);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["nodes"] = static_cast<double>(graph.numNodes());
  state.counters["edges"] = static_cast<double>(graph.numEdges());
  state.counters["frontiers"] = static_cast<double>(graph.numFrontierNodes());
  state.counters["grid_cells"] =
      static_cast<double>(planner.coarseGrid().width()) * planner.coarseGrid().height();
  int gx, gy;
  state.counters["goal_in_grid"] = planner.coarseGrid().worldToCell(goal, gx, gy);
  state.counters["path_nodes"] = static_cast<double>(result.node_path.size());
  state.counters["exact"] = result.status == PlanStatus::kExactSolution;
  state.counters["approximate"] = result.status == PlanStatus::kApproximateSolution;
}
BENCHMARK(BM_Plan)
    ->ArgNames({"nodes", "frontiers", "goal_behind"})
    ->Args({1000, 100, 0})
    ->Args({1000, 0, 0})
    ->Args({10000, 100, 0})
    ->Args({10000, 1000, 0})
    ->Args({10000, 0, 0})
    ->Args({1000, 100, 1})
    ->Args({10000, 1000, 1})
    ->Args({10000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// A river 10 m wide, 20-30 m ahead of the robot (+x, where the route and the far
// goal lie) and 300 m long across the route, with a 6 m ford 40 m to its left,
// as the simulator's rig (three 270 x 480 cameras, 70 deg, yaw -60 / 0 / +60 deg,
// 0.7 m up) sees it in five frames over the last 16 m of the drive; then the
// graph's explored discs contradict it, as the ROS layer would.
std::unique_ptr<VisualCostLayer> riverAhead(const Grown& grown, const PlanningGraph& graph) {
  auto layer = std::make_unique<VisualCostLayer>();
  const Eigen::Vector2d robot = grown.robot;
  auto inRiver = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - robot;
    const bool ford = d.y() >= 40.0 && d.y() <= 46.0;
    return d.x() >= 20.0 && d.x() <= 30.0 && std::abs(d.y()) <= 150.0 && !ford;
  };
  const double mount = 0.7, hfov = 70.0 * M_PI / 180.0, side = 60.0 * M_PI / 180.0;
  for (int k = 4; k >= 0; --k) {
    const Eigen::Vector2d base = robot - Eigen::Vector2d(4.0 * k, 0.0);
    std::vector<PinholeCamera> cams;
    std::vector<cv::Mat> images;
    for (int i = 0; i < 3; ++i) {
      const double yaw = (i - 1) * side;
      cams.push_back(scenes::forwardCamera(270, 480, {base.x(), base.y(), mount}, yaw, 0.0, hfov));
      const int horizon = scenes::horizonRow(cams.back());
      cv::Mat T = scenes::realisticMaps(270, 480, horizon, uint32_t(31 + i)).T;
      const Eigen::Matrix3d M = cams.back().pose().linear() * cams.back().K().inverse();
      for (int r = 0; r < T.rows; ++r)
        for (int c = 0; c < T.cols; ++c) {
          const Eigen::Vector3d ray = M * Eigen::Vector3d(c, r, 1.0);
          if (ray.z() >= 0.0) continue;
          if (inRiver(base + mount / -ray.z() * ray.head<2>())) T.at<float>(r, c) = 0.1f;
        }
      images.push_back(T);
    }
    std::vector<TraversabilityView> views;
    for (int i = 0; i < 3; ++i) views.push_back({cams[i], &images[i]});
    layer->integrate(views, base, 0.0);
  }
  layer->contradict(graph);
  return layer;
}

// Args: nodes, frontier nodes (0 = all), with the layer (0 = none); goal 300 m ahead.
void BM_PlanVisualWall(benchmark::State& state) {
  const Grown& grown = grownGraphs().at(static_cast<size_t>(state.range(0)));
  const PlanningGraph graph = planningGraph(grown.graph, static_cast<size_t>(state.range(1)));
  const Eigen::Vector2d goal = grown.robot + Eigen::Vector2d(300.0, 50.0);
  static const std::unique_ptr<VisualCostLayer> layer = riverAhead(grown, graph);
  ScoredGraphPlanner planner;
  if (state.range(2)) planner.setVisualCostLayer(layer.get());
  PlanResult result;
  for (auto _ : state) {
    result = planner.plan(graph, grown.robot, goal);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["nodes"] = static_cast<double>(graph.numNodes());
  state.counters["frontiers"] = static_cast<double>(graph.numFrontierNodes());
  state.counters["layer_blocked"] = static_cast<double>(layer->numBlocked());
  state.counters["grid_cells"] =
      static_cast<double>(planner.coarseGrid().width()) * planner.coarseGrid().height();
  state.counters["cost"] = result.cost;
}
BENCHMARK(BM_PlanVisualWall)
    ->ArgNames({"nodes", "frontiers", "layer"})
    ->Args({10000, 1000, 0})
    ->Args({10000, 1000, 1})
    ->Args({10000, 0, 0})
    ->Args({10000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// What the ROS layer pays per cycle before planning: copying the graph.
void BM_PlanningGraphFromNavGraph(benchmark::State& state) {
  const Grown& grown = grownGraphs().at(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    PlanningGraph g = PlanningGraph::fromNavGraph(grown.graph);
    benchmark::DoNotOptimize(g.numEdges());
  }
}
BENCHMARK(BM_PlanningGraphFromNavGraph)
    ->ArgNames({"nodes"})
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The soak's case (docs/soak-2km.md): one plan with the shipped scored_graph.yaml
// parameters on a strip of growing length (100 m, 1 km, 2 km; ~4.5 nodes/m, side
// frontiers never explored), the robot at the head of the strip and the goal 2.1 km
// from the start, beyond it. Issue 21 wants the time at 2 km <= 1.3 x that at 100 m.
ScoredGraphPlannerParams shippedParams() {
  ScoredGraphPlannerParams p;
  p.alpha = 20.0;
  p.epsilon = 0.001;
  p.s_def = 0.3;
  p.bin_lookahead = 10.0;
  p.score_horizon = 10.0;
  p.distance_weight = 2.0;
  p.start_radius = 2.0;
  p.commitment.enabled = true;
  p.commitment.cost_ratio = 1.2;
  p.commitment.radius = 10.0;
  p.commitment.grace_plans = 8;
  return p;
}

// Beyond 2 km (issue 25's 10 km) the goal is 100 m beyond the head. exhaustive 1: d~ of
// every frontier on a grid over the whole strip, as every plan did before the lazy exits
// (the same decisions: test_scored_graph_planner_lazy; the `chosen` counter).
Eigen::Vector2d stripGoal(double length) { return {std::max(2100.0, length + 100.0), 0.0}; }

void BM_PlanStrip(benchmark::State& state) {
  const double length = static_cast<double>(state.range(0));
  const StripLayout layout = stripLayout(length, 5);
  PlanningGraph graph = stripGraph(layout);
  scoreStrip(graph, 6);
  const Eigen::Vector2d robot(length - 2.0, 0.0), goal = stripGoal(length);
  ScoredGraphPlannerParams params = shippedParams();
  params.exhaustive = state.range(1) != 0;
  ScoredGraphPlanner planner(params);
  PlanResult result;
  for (auto _ : state) {
    result = planner.plan(graph, robot, goal);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["nodes"] = static_cast<double>(graph.numNodes());
  state.counters["edges"] = static_cast<double>(graph.numEdges());
  state.counters["frontiers"] = static_cast<double>(graph.numFrontierNodes());
  state.counters["grid_cells"] =
      static_cast<double>(planner.coarseGrid().width()) * planner.coarseGrid().height();
  state.counters["window_cells"] = static_cast<double>(planner.coarseGrid().windowCells());
  state.counters["chosen"] = static_cast<double>(result.chosen_frontier.value_or(0));
}
BENCHMARK(BM_PlanStrip)->ArgNames({"metres", "exhaustive"})
    ->ArgsProduct({{100, 1000, 2000, 5000, 10000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The nodelet's copy of a graph message into a PlanningGraph (toPlanningGraph), on the
// same strips; bulk 1: the edges by PlanningGraph::addEdges (now), 0: by addEdge (before).
void BM_CopyStrip(benchmark::State& state) {
  const StripLayout layout = stripLayout(static_cast<double>(state.range(0)), 5);
  for (auto _ : state) {
    PlanningGraph g = stripGraph(layout, PlanningGraph::kDefaultNumBins, state.range(1) != 0);
    benchmark::DoNotOptimize(g.numEdges());
  }
  state.counters["edges"] = static_cast<double>(layout.edges.size());
}
BENCHMARK(BM_CopyStrip)->ArgNames({"metres", "bulk"})->ArgsProduct({{100, 1000, 2000, 5000, 10000}, {1}})
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// What the planner nodelet does per graph message on the strips, in the planner's core:
// copy the message into a PlanningGraph, hand it to the plugin, plan. before 1: the
// edges one by one (addEdge) and the plugin's second deep copy (setProblem took a const
// reference); before 0: addEdges and a move. Both plan with this build's planner.
void BM_MessageStrip(benchmark::State& state) {
  const double length = static_cast<double>(state.range(0));
  const bool before = state.range(1) != 0;
  const StripLayout layout = stripLayout(length, 5);
  const Eigen::Vector2d robot(length - 2.0, 0.0), goal(2100.0, 0.0);
  ScoredGraphPlanner planner(shippedParams());
  PlanningGraph held;  // the plugin's problem_.graph
  PlanResult result;
  for (auto _ : state) {
    PlanningGraph graph = stripGraph(layout, PlanningGraph::kDefaultNumBins, !before);
    scoreStrip(graph, 6);
    if (before)
      held = graph;
    else
      held = std::move(graph);
    result = planner.plan(held, robot, goal);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["chosen"] = static_cast<double>(result.chosen_frontier.value_or(0));
}
BENCHMARK(BM_MessageStrip)->ArgNames({"metres", "before"})->ArgsProduct({{100, 1000, 2000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

// One planning cycle of the nodelet per graph message, on the strips up to 10 km: the
// copy of the message into a PlanningGraph (with its scores), the move into the plugin
// and the plan, exhaustive 1 (before) or lazy exits 0 (now). Issue 25's target: 10 km /
// 100 m <= 1.3.
void BM_PlanCycleStrip(benchmark::State& state) {
  const double length = static_cast<double>(state.range(0));
  const StripLayout layout = stripLayout(length, 5);
  const Eigen::Vector2d robot(length - 2.0, 0.0), goal = stripGoal(length);
  ScoredGraphPlannerParams params = shippedParams();
  params.exhaustive = state.range(1) != 0;
  ScoredGraphPlanner planner(params);
  PlanningGraph held;  // the plugin's problem_.graph
  PlanResult result;
  for (auto _ : state) {
    PlanningGraph graph = stripGraph(layout);
    scoreStrip(graph, 6);
    held = std::move(graph);
    result = planner.plan(held, robot, goal);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["nodes"] = static_cast<double>(layout.nodes.size());
  state.counters["chosen"] = static_cast<double>(result.chosen_frontier.value_or(0));
}
BENCHMARK(BM_PlanCycleStrip)->ArgNames({"metres", "exhaustive"})
    ->ArgsProduct({{100, 1000, 2000, 5000, 10000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
