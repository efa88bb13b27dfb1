// The visual memory over a 1 km mission: a straight 1 km drive with a graph node every
// 2 m (500 nodes), ExploRFM at 1.4 Hz at 1 m/s on three cameras (4200 camera frames), each
// frame 8 x 10 patches (128 x 160 input) of D-dimensional features: a scene feature that
// drifts along the route plus patch noise, and 40 objects (2 x 2 patches) each seen on
// 30 frames. The memory is filled through addFrame (pooling, caps and budget) once.
//   BM_Query: a retrospective query for one object (its views, the robust estimator);
//   BM_QueryBroad: a query near the scene feature itself (thousands of hits, max_hits);
//   BM_AddFrame: pooling one 23 x 40 patch frame (368 x 640 input) into the full memory.
// Counters: entries, bytes, bytes per node and per metre, hits.
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "wildos_core/memory/retrospective_query.h"
#include "wildos_core/triangulation/goal_triangulator.h"

using namespace wildos;

namespace {

constexpr double kLength = 1000.0, kNodeSpacing = 2.0, kFramesPerMetre = 1.4;
constexpr int kObjects = 40, kViewsPerObject = 30, kH = 8, kW = 10;

std::vector<float> randomUnit(std::mt19937& rng, int dim) {
  std::normal_distribution<float> n(0.f, 1.f);
  std::vector<float> v(static_cast<size_t>(dim));
  double s = 0.0;
  for (float& x : v) s += static_cast<double>(x = n(rng)) * x;
  for (float& x : v) x = static_cast<float>(x / std::sqrt(s));
  return v;
}

Eigen::Isometry3d camera(const Eigen::Vector3d& position, double yaw) {
  Eigen::Matrix3d level;  // optical (z forward, x right, y down) of a camera looking along +x
  level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * level;
  T.translation() = position;
  return T;
}

struct Mission {
  VisualMemory memory;
  std::vector<std::vector<float>> objects;
  std::vector<float> scene;
  Eigen::Matrix3d K;
};

// One memory per D, built once.
Mission& mission(int dim) {
  static std::map<int, Mission> missions;
  auto it = missions.find(dim);
  if (it != missions.end()) return it->second;
  Mission& m = missions[dim];
  std::mt19937 rng(7);
  m.K << 80, 0, 79.5, 0, 80, 63.5, 0, 0, 1;  // 160 x 128
  for (int o = 0; o < kObjects; ++o) m.objects.push_back(randomUnit(rng, dim));
  std::vector<float> scene = randomUnit(rng, dim);
  std::normal_distribution<float> noise(0.f, 0.3f / std::sqrt(static_cast<float>(dim)));  // patch noise of norm 0.3
  const int frames = static_cast<int>(kLength * kFramesPerMetre);
  std::vector<float> data(static_cast<size_t>(kH * kW * dim));
  for (int f = 0; f < frames; ++f) {
    const double x = f / kFramesPerMetre;
    const std::vector<float> drift = randomUnit(rng, dim);  // the scene changes slowly along the route
    for (int d = 0; d < dim; ++d) scene[static_cast<size_t>(d)] = 0.98f * scene[d] + 0.2f * drift[d];
    for (int c = 0; c < 3; ++c) {
      for (int p = 0; p < kH * kW; ++p)
        for (int d = 0; d < dim; ++d) data[static_cast<size_t>(p * dim + d)] = scene[d] + noise(rng);
      // Object o is seen on frames [o * frames / kObjects, + kViewsPerObject) by camera 0.
      const int o = f * kObjects / frames;
      if (c == 0 && f - o * frames / kObjects < kViewsPerObject)
        for (int y = 3; y < 5; ++y)
          for (int xx = 5; xx < 7; ++xx)
            for (int d = 0; d < dim; ++d)
              data[static_cast<size_t>((y * kW + xx) * dim + d)] = m.objects[o][d] + noise(rng);
      MemoryFrame frame;
      frame.height = kH;
      frame.width = kW;
      frame.dim = dim;
      frame.data = data.data();
      frame.K = m.K;
      frame.image_width = 160;
      frame.image_height = 128;
      // Left, front, right; the left camera turned to object o while it is seen (the
      // object's patches sit 16 px right of the principal point: atan(16 / 80) to its left).
      double yaw = M_PI / 2 * (1 - c);
      if (c == 0) {
        const double ox = (o + 0.5) * kLength / kObjects;
        yaw = std::atan2(20.0, ox - x) + std::atan(16.0 / 80.0);
      }
      frame.T_world_optical = camera({x, 0.0, 1.5}, yaw);
      frame.ground_z = 0.0;
      m.memory.addFrame(static_cast<uint32_t>(x / kNodeSpacing), f / kFramesPerMetre, frame);
    }
  }
  m.scene = scene;
  return m;
}

RetrospectiveQueryParams queryParams() {
  RetrospectiveQueryParams p;
  p.tau_sim = 0.5f;
  p.rays = rayIntersectionParams(GoalTriangulatorParams());
  return p;
}

void counters(benchmark::State& state, const Mission& m, size_t hits) {
  state.counters["entries"] = static_cast<double>(m.memory.size());
  state.counters["bytes"] = static_cast<double>(m.memory.bytes());
  state.counters["bytes_per_node"] = static_cast<double>(m.memory.bytes()) / (kLength / kNodeSpacing);
  state.counters["bytes_per_metre"] = static_cast<double>(m.memory.bytes()) / kLength;
  state.counters["hits"] = static_cast<double>(hits);
}

void BM_Query(benchmark::State& state) {
  Mission& m = mission(static_cast<int>(state.range(0)));
  const RetrospectiveQueryParams p = queryParams();
  size_t hits = 0, o = 0;
  for (auto _ : state) {
    const RetrospectiveResult r = retrospectiveQuery(m.memory, m.objects[o++ % kObjects], p);
    hits = r.hits;
    benchmark::DoNotOptimize(r.candidates.data());
  }
  counters(state, m, hits);
  // Every object's answer within 1 m of where it stands (a benchmark that answers wrongly measures nothing).
  size_t right = 0;
  for (int k = 0; k < kObjects; ++k) {
    const RetrospectiveResult r = retrospectiveQuery(m.memory, m.objects[k], p);
    const Eigen::Vector3d truth((k + 0.5) * kLength / kObjects, 20.0, 1.5);
    right += !r.candidates.empty() && (r.candidates[0].point - truth).norm() < 1.0;
  }
  state.counters["objects_found"] = static_cast<double>(right);
}

void BM_QueryBroad(benchmark::State& state) {
  Mission& m = mission(static_cast<int>(state.range(0)));
  RetrospectiveQueryParams p = queryParams();
  p.tau_sim = 0.0f;  // most entries are hits
  size_t hits = 0;
  for (auto _ : state) {
    const RetrospectiveResult r = retrospectiveQuery(m.memory, m.scene, p);
    hits = r.hits;
    benchmark::DoNotOptimize(r.candidates.data());
  }
  counters(state, m, hits);
}

void BM_AddFrame(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  Mission& m = mission(dim);
  VisualMemory memory = m.memory;  // full: every frame also meets the budget
  std::mt19937 rng(3);
  std::vector<float> data;
  for (int p = 0; p < 23 * 40; ++p) {
    const std::vector<float> f = randomUnit(rng, dim);
    data.insert(data.end(), f.begin(), f.end());
  }
  MemoryFrame frame;
  frame.height = 23;
  frame.width = 40;
  frame.dim = dim;
  frame.data = data.data();
  frame.K << 320, 0, 319.5, 0, 320, 183.5, 0, 0, 1;
  frame.image_width = 640;
  frame.image_height = 368;
  frame.T_world_optical = camera({500.0, 0.0, 1.5}, 0.0);
  double stamp = 2000.0;
  for (auto _ : state) memory.addFrame(250, stamp += 1.0, frame);
  counters(state, m, 0);
}

}  // namespace

BENCHMARK(BM_Query)->Arg(384)->Arg(1152)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QueryBroad)->Arg(384)->Arg(1152)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AddFrame)->Arg(384)->Arg(1152)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
