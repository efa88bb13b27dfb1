// One full navigation-graph update (SDFs + Algorithms 2-5) on a 200 x 200 local
// map with N_samples = 1000, for graphs of 100, 1,000 and 10,000 nodes grown
// along a kilometre-long route through a synthetic forest; and the SDFs alone.
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

namespace {

struct Route {
  SyntheticScene scene;
  std::vector<Eigen::Vector2d> poses;
};

const Route& route() {
  static const Route r = [] {
    Route out;
    const auto line = meanderingRoute(1100.0, 15.0, 120.0);
    out.scene = SyntheticScene::forest(7, {-20, -40}, {1120, 40}, 3.5, 0.4, line, 1.5);
    out.poses = resampleRoute(line, 0.2);  // 5 Hz local maps at 1 m/s
    return out;
  }();
  return r;
}

// The graph after driving until it has at least n nodes, and the map of the next step.
struct Grown {
  NavGraph graph;
  LocalMap next_map;
  double driven_m = 0.0;
};

const Grown& grownTo(size_t n, bool literal_sampling = false) {
  static std::map<std::pair<size_t, bool>, std::unique_ptr<Grown>> cache;
  auto& slot = cache[{n, literal_sampling}];
  if (!slot) {
    const Route& r = route();
    NavGraphParams params;
    params.require_settled_free_radius = !literal_sampling;
    NavGraph graph(params);
    RollingMap rolling;
    size_t k = 0;
    for (; k + 1 < r.poses.size() && graph.numNodes() < n; ++k) {
      graph.update(rolling.integrate(r.scene.sense(r.poses[k], LocalMapSensor{})));
    }
    const LocalMap next = rolling.integrate(r.scene.sense(r.poses[k], LocalMapSensor{}));
    slot = std::make_unique<Grown>(Grown{graph, next, 0.2 * k});
  }
  return *slot;
}

void BM_NavGraphUpdate(benchmark::State& state) {
  const Grown& grown = grownTo(static_cast<size_t>(state.range(0)), state.range(1) != 0);
  NavGraphUpdateStats last;
  for (auto _ : state) {
    state.PauseTiming();
    NavGraph graph = grown.graph;
    state.ResumeTiming();
    last = graph.update(grown.next_map);
    benchmark::DoNotOptimize(last);
  }
  state.counters["nodes"] = static_cast<double>(grown.graph.numNodes());
  state.counters["edges"] = static_cast<double>(grown.graph.numEdges());
  state.counters["driven_m"] = grown.driven_m;
  state.counters["local_nodes"] = static_cast<double>(last.local_nodes);
  state.counters["bytes_per_node"] =
      static_cast<double>(grown.graph.memoryBytes()) / grown.graph.numNodes();
  state.counters["sdf_ms"] = last.sdf_ms;
  state.counters["sample_ms"] = last.sample_ms;
  state.counters["frontier_ms"] = last.frontier_ms;
  state.counters["edges_ms"] = last.edges_ms;
}
// Second argument 1: Algorithm 3 read literally (require_settled_free_radius off),
// the baseline that shows what the settled-radius refinement saves.
BENCHMARK(BM_NavGraphUpdate)
    ->ArgNames({"nodes", "literal"})
    ->Args({100, 0})->Args({1000, 0})->Args({10000, 0})->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_SignedDistanceFields(benchmark::State& state) {
  const LocalMap map = route().scene.sense(route().poses[200], LocalMapSensor{});
  std::vector<uint8_t> obstacle(map.states().size()), unknown(map.states().size());
  for (size_t i = 0; i < obstacle.size(); ++i) {
    obstacle[i] = map.state(i) == CellState::kObstacle;
    unknown[i] = map.state(i) == CellState::kUnknown;
  }
  SignedDistanceField sdf_obs, sdf_unk;
  for (auto _ : state) {
    sdf_obs.compute(obstacle, map.width(), map.height(), map.resolution(), false);
    sdf_unk.compute(unknown, map.width(), map.height(), map.resolution(), true);
    benchmark::DoNotOptimize(sdf_unk.values().data());
  }
}
BENCHMARK(BM_SignedDistanceFields)->Unit(benchmark::kMicrosecond)->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
