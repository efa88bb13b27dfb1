// One batch of three cameras through ExploRFM as the nodelet runs it (resize in and out,
// inference, range checks), at 270 x 480 and 540 x 960 (H x W), with 1 thread (the
// baseline) and with the machine's cores. The BLAS library this process mapped and the
// model's backbone go into the benchmark context.
//
//   explorfm_benchmark [benchmark flags]   (model: $EXPLORFM_MODEL)
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "wildos_explorfm/explorfm.h"

namespace {

std::string mappedBlasLibraries() {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> libs;
  for (std::string line; std::getline(maps, line);) {
    const auto slash = line.rfind('/');
    if (slash == std::string::npos) continue;
    const std::string name = line.substr(slash + 1);
    if (name.find("blas") != std::string::npos || name.find("lapack") != std::string::npos) libs.insert(name);
  }
  std::string out;
  for (const auto& l : libs) out += (out.empty() ? "" : ", ") + l;
  return out;
}

std::string modelPath() {
  const char* p = std::getenv("EXPLORFM_MODEL");
  return p ? p : "";
}

wildos_explorfm::ExploRFM& model() {
  static wildos_explorfm::ExploRFM m([] {
    wildos_explorfm::ExploRFMParams p;
    p.model_path = modelPath();
    return p;
  }());
  return m;
}

void BM_ExploRFMBatchOfThree(benchmark::State& state) {
  const int height = static_cast<int>(state.range(0)), width = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  wildos_explorfm::ExploRFM& m = model();
  wildos_explorfm::ExploRFM::setNumThreads(threads);
  const cv::Mat img(height, width, CV_8UC3, cv::Scalar(90, 140, 60));
  const std::vector<cv::Mat> batch{img, img, img};
  m.infer(batch);  // warm-up: first-run allocations and lazy initialisation
  for (auto _ : state) benchmark::DoNotOptimize(m.infer(batch));
  state.counters["threads"] = threads;
  state.counters["cameras_per_s"] = benchmark::Counter(3.0 * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (modelPath().empty()) {
    std::cerr << "explorfm_benchmark: set EXPLORFM_MODEL to a TorchScript file of the ExploRFM contract\n";
    return 2;
  }
  try {
    benchmark::AddCustomContext("model", modelPath());
    benchmark::AddCustomContext("backbone", model().info().backbone);
  } catch (const wildos_explorfm::ExploRFMError& e) {
    std::cerr << "explorfm_benchmark: " << e.what() << "\n";
    return 1;
  }
  benchmark::AddCustomContext("blas", mappedBlasLibraries());
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const auto& [h, w] : std::vector<std::pair<int, int>>{{270, 480}, {540, 960}})
    for (int threads : std::set<int>{1, cores})
      benchmark::RegisterBenchmark("ExploRFM/batch_of_3", BM_ExploRFMBatchOfThree)
          ->Args({h, w, threads})
          ->ArgNames({"H", "W", "threads"})
          ->Unit(benchmark::kMillisecond)
          ->MinTime(2.0)
          ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
