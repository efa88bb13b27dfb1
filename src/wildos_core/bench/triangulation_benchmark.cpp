// One GoalTriangulator update (adding a view) with max_views = 350 views of
// N_p = 1000 particles already held, so the new view also evicts the oldest:
// the new ray against 349,000 old particles (and the dropped ray's term taken
// off them), 1000 new particles against 350 rays, the weighted sums, and for the
// robust estimator the MSAC + IRLS over 350 rays. The literal reference
// (ReferenceGoalTriangulator: every particle against every ray) is the baseline.
//
// The views circle the object at 70 m (1.25 m apart), so every view sees it and
// every one is kept; the triangulator is copied outside the timed region.

#include <random>

#include <benchmark/benchmark.h>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/goal_triangulator.h"
#include "wildos_core/triangulation/reference_goal_triangulator.h"

using namespace wildos;
using namespace wildos::testing;

namespace {

constexpr int kHeld = 350;

const Scenario& views() {
  static const Scenario sc = [] {
    std::mt19937 rng(1);
    ScenarioParams p;
    p.false_positive = true;
    return circleScenario(70.0, kHeld + 1, p, rng);
  }();
  return sc;
}

GoalTriangulatorParams params(int estimator) {
  GoalTriangulatorParams p;
  p.estimator = estimator == 0 ? TriangulationEstimator::kRayWeightedMean
                               : TriangulationEstimator::kRobustRayIntersection;
  return p;
}

template <class Triangulator>
Triangulator held(int estimator) {
  Triangulator t(params(estimator));
  for (int i = 0; i < kHeld; ++i) {
    const SyntheticView& v = views().views[size_t(i)];
    t.addView(v.K, v.T_world_optical, v.mask, v.stamp);
  }
  return t;
}

template <class Triangulator>
void addOneView(benchmark::State& state) {
  const Triangulator base = held<Triangulator>(int(state.range(0)));
  const SyntheticView& next = views().views[kHeld];
  for (auto _ : state) {
    state.PauseTiming();
    Triangulator t = base;
    state.ResumeTiming();
    const bool kept = t.addView(next.K, next.T_world_optical, next.mask, next.stamp);
    benchmark::DoNotOptimize(kept);
    benchmark::DoNotOptimize(t.estimate());
    state.PauseTiming();
    if (!kept || t.numViews() != size_t(kHeld)) state.SkipWithError("view not kept");
    state.counters["particles"] = double(t.particles().size());
    state.ResumeTiming();
  }
}

// Arg: 0 = the paper's ray-weighted mean, 1 = robust ray intersection.
void BM_AddView(benchmark::State& state) { addOneView<GoalTriangulator>(state); }
void BM_AddViewLiteralReference(benchmark::State& state) { addOneView<ReferenceGoalTriangulator>(state); }

}  // namespace

BENCHMARK(BM_AddView)->ArgName("robust")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(BM_AddViewLiteralReference)
    ->ArgName("robust")
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3);

BENCHMARK_MAIN();
