// One vision frame into the VisualCostLayer: three cameras 270 x 480 (H x W) laid
// out like the simulator's rig (70 deg field of view, yaw -60 / 0 / +60 deg, 0.7 m
// up, level), each with a realistic T_vis (sky above the horizon, ground with
// trees, rocks and bushes) crossed by a river 30-40 m away, at strides 2, 4 and 8
// (4 is the default). Also what the ROS layer pays around it: contradict() with the
// explored discs of 10,000 graph nodes, the window's scroll by one cell, and one
// LiDAR local map (40 x 40 m at 0.1 m, rotated) as evidence.
// Counters: blocks that reached the ground, cells updated per frame.

#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "scoring_scenes.h"
#include "wildos_core/grid/local_map.h"
#include "wildos_core/planning/visual_cost_layer.h"

using namespace wildos;

namespace {

struct Frame {
  std::vector<PinholeCamera> cameras;
  std::vector<cv::Mat> T;
  std::vector<TraversabilityView> views() const {
    std::vector<TraversabilityView> out;
    for (size_t i = 0; i < cameras.size(); ++i) out.push_back({cameras[i], &T[i]});
    return out;
  }
};

const Frame& frame() {
  static const Frame f = [] {
    Frame out;
    const double mount = 0.7, hfov = 70.0 * M_PI / 180.0, side = 60.0 * M_PI / 180.0;
    for (int i = 0; i < 3; ++i) {
      const double yaw = (i - 1) * side;
      const PinholeCamera cam = scenes::forwardCamera(
          270, 480, {0.1 * std::cos(yaw), 0.1 * std::sin(yaw), mount}, yaw, 0.0, hfov);
      cv::Mat T = scenes::realisticMaps(270, 480, scenes::horizonRow(cam), uint32_t(21 + i)).T;
      // The river: ground pixels whose flat-ground point lies 30-40 m away.
      const Eigen::Matrix3d M = cam.pose().linear() * cam.K().inverse();
      for (int r = 0; r < T.rows; ++r)
        for (int c = 0; c < T.cols; ++c) {
          const Eigen::Vector3d ray = M * Eigen::Vector3d(c, r, 1.0);
          if (ray.z() >= 0.0) continue;
          const double range = mount / -ray.z() * ray.head<2>().norm();
          if (range >= 30.0 && range <= 40.0) T.at<float>(r, c) = 0.1f;
        }
      out.cameras.push_back(cam);
      out.T.push_back(T);
    }
    return out;
  }();
  return f;
}

void BM_IntegrateFrame(benchmark::State& state) {
  VisualCostLayerParams params;
  params.stride = static_cast<int>(state.range(0));
  VisualCostLayer layer(params);
  const std::vector<TraversabilityView> views = frame().views();
  VisualFrameStats stats;
  for (auto _ : state) {
    stats = layer.integrate(views, Eigen::Vector2d::Zero(), 0.0);
    benchmark::DoNotOptimize(stats.cells_updated);
  }
  state.counters["samples"] = static_cast<double>(stats.samples);
  state.counters["cells_updated"] = static_cast<double>(stats.cells_updated);
  state.counters["blocked"] = static_cast<double>(layer.numBlocked());
}
BENCHMARK(BM_IntegrateFrame)
    ->ArgNames({"stride"})
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// 10,000 discs of 3-8 m along a 1 km route, a third of them inside the window.
void BM_Contradict(benchmark::State& state) {
  VisualCostLayer layer;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(-800.0, 200.0), across(-15.0, 15.0), r(3.0, 8.0);
  std::vector<TraversableDisc> discs;
  for (int i = 0; i < 10000; ++i) discs.push_back({{along(rng), across(rng)}, r(rng)});
  for (auto _ : state) layer.contradict(discs);
}
BENCHMARK(BM_Contradict)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_RecenterOneCell(benchmark::State& state) {
  VisualCostLayer layer;
  double x = 0.0;
  for (auto _ : state) layer.recenter({x += 1.0, 0.0});
}
BENCHMARK(BM_RecenterOneCell)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// 400 x 400 cells of 0.1 m: a quarter unknown, 5 % obstacles, the rest free.
void BM_IntegrateLocalMap(benchmark::State& state) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<float> t(400 * 400);
  for (float& v : t) {
    const double r = u(rng);
    v = r < 0.25 ? -1.0f : (r < 0.3 ? 0.0f : 1.0f);
  }
  const LocalMap map(400, 400, 0.1, Pose2D{-14.0, -24.0, 0.4}, t, 0.5f);
  VisualCostLayer layer;
  layer.recenter(Eigen::Vector2d::Zero());
  VisualFrameStats stats;
  for (auto _ : state) {
    stats = layer.integrate(map);
    benchmark::DoNotOptimize(stats.cells_updated);
  }
  state.counters["cells_updated"] = static_cast<double>(stats.cells_updated);
}
BENCHMARK(BM_IntegrateLocalMap)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
