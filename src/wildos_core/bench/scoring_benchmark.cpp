// One frame of frontier scoring (Algorithm 8's scoring step, Eqs. 9-13): 50 frontier
// nodes on the ground 2-9 m around the robot, three cameras 540 x 960 (H x W) laid
// out like the simulator's rig (70 deg field of view, yaw -60 / 0 / +60 deg, 0.7 m
// up), each with realistic maps: sky above the horizon, traversable ground below
// with trees, rocks and bushes, a broken visual-frontier band just below the horizon;
// 45 nodes show ground at their pixel, 5 are occluded by an obstacle in front.
// The fast FrontierScorer at downscale 1/4, 1/2 and 1 (with and without the gap check)
// and the literal ReferenceFrontierScorer; counters: (node, camera) pairs scored, those
// re-scored at full resolution, and the max |fast - reference| over all bins.

#include <algorithm>
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "scoring_scenes.h"
#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/reference_frontier_scorer.h"

using namespace wildos;

namespace {

struct Scene {
  std::vector<PinholeCamera> cameras;
  std::vector<scenes::Maps> maps;
  std::vector<FrontierNode> nodes;
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();

  std::vector<CameraFrame> frames() const {
    std::vector<CameraFrame> out;
    for (size_t i = 0; i < cameras.size(); ++i) out.push_back({cameras[i], &maps[i].T, &maps[i].F});
    return out;
  }
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    const double mount = 0.7, hfov = 70.0 * M_PI / 180.0, side = 60.0 * M_PI / 180.0;
    for (int i = 0; i < 3; ++i) {
      const double yaw = (i - 1) * side;
      out.cameras.push_back(scenes::forwardCamera(540, 960, {0.1 * std::cos(yaw), 0.1 * std::sin(yaw), mount},
                                                  yaw, 0.0, hfov));
      out.maps.push_back(scenes::realisticMaps(540, 960, scenes::horizonRow(out.cameras.back()),
                                               uint32_t(11 + i), 12, 4, 45, 18));
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> dist(2.0, 9.0), bearing(-1.65, 1.65);
    // Every node in view of some camera (the worst case). A frontier node stands on
    // free ground, so its pixel mostly shows ground; every 10th is occluded (its
    // pixel on an obstacle in front of it).
    size_t occluded = 0;
    for (NodeId id = 1; out.nodes.size() < 50; ++id) {
      const double d = dist(rng), a = bearing(rng);
      FrontierNode v;
      v.id = id;
      v.position = {d * std::cos(a), d * std::sin(a), 0.0};
      bool seen = false, on_ground = true;
      for (size_t c = 0; c < out.cameras.size(); ++c)
        if (const auto px = out.cameras[c].projectToPixel(v.position)) {
          seen = true;
          on_ground = on_ground && out.maps[c].T.at<float>(px->row, px->col) > 0.9f;
        }
      const bool want_occluded = occluded * 10 < out.nodes.size();
      if (!seen || on_ground == want_occluded) continue;
      occluded += !on_ground;
      out.nodes.push_back(v);
    }
    return out;
  }();
  return s;
}

const std::vector<NodeScore>& referenceScores() {
  static const std::vector<NodeScore> r =
      ReferenceFrontierScorer().score(scene().frames(), scene().nodes, scene().robot);
  return r;
}

double maxDifference(const std::vector<NodeScore>& a, const std::vector<NodeScore>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < a[i].scores.size() && k < b[i].scores.size(); ++k)
      worst = std::max(worst, double(std::abs(a[i].scores[k] - b[i].scores[k])));
  return worst;
}

// Args: 1 / downscale, gap check (1 on, 0 off).
void BM_FrontierScorer(benchmark::State& state) {
  ScoringParams p;
  p.downscale = 1.0 / double(state.range(0));
  p.gap_tolerance = state.range(1) ? 0.01f : 1.0f;
  FrontierScorer scorer(p);
  const Scene& s = scene();
  const auto frames = s.frames();
  std::vector<NodeScore> result;
  for (auto _ : state) {
    result = scorer.score(frames, s.nodes, s.robot);
    benchmark::DoNotOptimize(result.data());
  }
  state.counters["pairs"] = double(scorer.lastStats().evaluations);
  state.counters["full_res"] = double(scorer.lastStats().full_resolution);
  state.counters["visited"] = double(scorer.lastStats().cells_visited);
  state.counters["max_diff"] = maxDifference(result, referenceScores());
}
BENCHMARK(BM_FrontierScorer)
    ->Args({4, 1})
    ->Args({4, 0})
    ->Args({2, 1})
    ->Args({2, 0})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_ReferenceFrontierScorer(benchmark::State& state) {
  const ReferenceFrontierScorer scorer;
  const Scene& s = scene();
  const auto frames = s.frames();
  for (auto _ : state) {
    auto result = scorer.score(frames, s.nodes, s.robot);
    benchmark::DoNotOptimize(result.data());
  }
}
BENCHMARK(BM_ReferenceFrontierScorer)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
