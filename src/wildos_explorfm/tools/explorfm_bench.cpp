// explorfm_bench: one batch of three cameras through ExploRFM at 270 x 480 and 540 x 960,
// as the nodelet runs it (resize in and out included). Prints JSON with the threads and
// the BLAS library this process actually mapped.
//
//   explorfm_bench --model FILE [--threads N] [--runs R]
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "wildos_explorfm/explorfm.h"

namespace {

std::string blasLibraries() {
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

}  // namespace

int main(int argc, char** argv) {
  wildos_explorfm::ExploRFMParams p;
  int runs = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--model") p.model_path = argv[i + 1];
    else if (k == "--threads") p.num_threads = std::stoi(argv[i + 1]);
    else if (k == "--runs") runs = std::max(1, std::stoi(argv[i + 1]));
  }
  try {
    wildos_explorfm::ExploRFM model(p);
    std::cout << "{\"model\": \"" << p.model_path << "\", \"backbone\": \"" << model.info().backbone
              << "\", \"device\": \"" << model.deviceName() << "\", \"results\": [";
    const std::vector<std::pair<int, int>> sizes{{270, 480}, {540, 960}};
    for (size_t s = 0; s < sizes.size(); ++s) {
      const cv::Mat img(sizes[s].first, sizes[s].second, CV_8UC3, cv::Scalar(90, 140, 60));
      const std::vector<cv::Mat> batch{img, img, img};
      model.infer(batch);  // warm-up: first-run allocations and lazy initialisation
      std::vector<double> ms;
      for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        model.infer(batch);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      std::sort(ms.begin(), ms.end());
      std::cout << (s ? ", " : "") << "{\"height\": " << sizes[s].first << ", \"width\": " << sizes[s].second
                << ", \"batch\": 3, \"median_ms\": " << ms[ms.size() / 2] << ", \"min_ms\": " << ms.front() << "}";
    }
    std::cout << "], \"blas\": \"" << blasLibraries() << "\"}\n";
  } catch (const wildos_explorfm::ExploRFMError& e) {
    std::cerr << "explorfm_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
