// memory_plot [--step-time] OUT.png LABEL=memory.csv [...]: map memory against distance
// driven (log scale), from mission_recorder.py's CSVs: the navigation graph's bytes (solid)
// and the OcTree's (dashed) of each mission. --step-time: the compute per step instead,
// averaged over 10 m driven: graph update (+ graph planning, when the graph plans) against
// OcTree scan insertion + frontier extraction + planning.
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

struct Series {
  std::string label;
  std::vector<double> driven, graph, octree;
};

double column(const std::vector<double>& v, std::map<std::string, size_t>& col, const char* name) {
  return col.count(name) ? v[col[name]] : 0.0;
}

// Mean of the values within `window` metres driven before each row.
std::vector<double> runningMean(const std::vector<double>& driven, const std::vector<double>& v, double window) {
  std::vector<double> out(v.size());
  double sum = 0.0;
  for (size_t k = 0, first = 0; k < v.size(); ++k) {
    sum += v[k];
    while (driven[k] - driven[first] > window) sum -= v[first++];
    out[k] = sum / static_cast<double>(k - first + 1);
  }
  return out;
}

bool readCsv(const std::string& path, bool step_time, Series& s) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return false;
  std::map<std::string, size_t> col;
  {
    std::stringstream ss(line);
    std::string name;
    for (size_t i = 0; std::getline(ss, name, ','); ++i) col[name] = i;
  }
  if (!col.count("driven_m") || !col.count("graph_bytes") || !col.count("octree_bytes")) return false;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() < col.size()) continue;
    s.driven.push_back(v[col["driven_m"]]);
    const bool dense = v[col["octree_bytes"]] > 0;  // an OcTree mission: the planner is the OcTree's
    if (!step_time) {
      s.graph.push_back(v[col["graph_bytes"]]);
      s.octree.push_back(v[col["octree_bytes"]]);
    } else {
      s.graph.push_back(column(v, col, "navgraph_update_ms") + (dense ? 0.0 : column(v, col, "planner_ms")));
      s.octree.push_back(dense ? column(v, col, "octomap_insert_ms") + column(v, col, "octomap_frontier_ms") +
                                     column(v, col, "octomap_plan_ms")
                               : 0.0);
    }
  }
  if (step_time) {
    s.graph = runningMean(s.driven, s.graph, 10.0);
    s.octree = runningMean(s.driven, s.octree, 10.0);
  }
  return !s.driven.empty();
}

void dashed(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, int& phase) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double t = 0.0; t < len; t += 1.0, ++phase)
    if ((phase / 6) % 2 == 0) {
      const cv::Point p(a.x + static_cast<int>((b.x - a.x) * t / len), a.y + static_cast<int>((b.y - a.y) * t / len));
      cv::circle(img, p, 1, c, -1);
    }
}

}  // namespace

int main(int argc, char** argv) {
  const bool step_time = argc > 1 && std::string(argv[1]) == "--step-time";
  const int first = step_time ? 2 : 1;
  if (argc < first + 2) {
    std::cerr << "usage: memory_plot [--step-time] OUT.png LABEL=memory.csv [...]\n";
    return 2;
  }
  const std::string out = argv[first];
  std::vector<Series> all;
  double max_x = 1.0, min_y = 1e9, max_y = step_time ? 1e-3 : 1.0;
  for (int i = first + 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const size_t eq = arg.find('=');
    Series s;
    s.label = eq == std::string::npos ? arg : arg.substr(0, eq);
    if (!readCsv(eq == std::string::npos ? arg : arg.substr(eq + 1), step_time, s)) {
      std::cerr << "memory_plot: no rows in " << arg << "\n";
      continue;
    }
    for (size_t k = 0; k < s.driven.size(); ++k) {
      max_x = std::max(max_x, s.driven[k]);
      for (double b : {s.graph[k], s.octree[k]})
        if (b > 0) {
          min_y = std::min(min_y, b);
          max_y = std::max(max_y, b);
        }
    }
    all.push_back(s);
  }
  if (all.empty()) return 1;
  const int W = 1200, H = 700, L = 110, R = 400, T = 50, B = 70;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  // Memory from 1 kB: an empty tree's few hundred bytes at the start would only stretch the
  // axis; step time from 0.1 ms.
  const double y0 = step_time ? std::max(-1.0, std::floor(std::log10(min_y)))
                              : std::max(3.0, std::floor(std::log10(std::max(1.0, min_y))));
  const double y1 = std::ceil(std::log10(max_y));
  const double step_x = std::pow(10.0, std::floor(std::log10(max_x))) / (max_x / std::pow(10.0, std::floor(std::log10(max_x))) < 3 ? 2 : 1);
  const double x1 = std::ceil(max_x / step_x) * step_x;
  auto px = [&](double x, double value) {
    value = std::max(value, std::pow(10.0, y0));
    return cv::Point(L + static_cast<int>((W - L - R) * x / x1),
                     H - B - static_cast<int>((H - T - B) * (std::log10(value) - y0) / std::max(1.0, y1 - y0)));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  const char* bytes[] = {"1 B", "10 B", "100 B", "1 kB", "10 kB", "100 kB", "1 MB", "10 MB", "100 MB", "1 GB", "10 GB"};
  const char* ms[] = {"0.1 ms", "1 ms", "10 ms", "100 ms", "1 s", "10 s", "100 s"};
  for (double e = y0; e <= y1; e += 1.0) {
    cv::line(img, px(0, std::pow(10, e)), px(x1, std::pow(10, e)), grey, 1);
    const int u = static_cast<int>(e) + (step_time ? 1 : 0);
    const int n = step_time ? 7 : 11;
    cv::putText(img, u >= 0 && u < n ? (step_time ? ms : bytes)[u] : "?", px(0, std::pow(10, e)) + cv::Point(-95, 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  }
  for (double x = 0; x <= x1 + 1e-9; x += step_x) {
    cv::line(img, px(x, std::pow(10, y0)), px(x, std::pow(10, y1)), grey, 1);
    cv::putText(img, std::to_string(static_cast<int>(x)), px(x, std::pow(10, y0)) + cv::Point(-12, 22),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  }
  cv::putText(img, "distance driven [m]", cv::Point(L + (W - L - R) / 2 - 80, H - 20), cv::FONT_HERSHEY_SIMPLEX,
              0.6, black, 1, cv::LINE_AA);
  cv::putText(img, step_time ? "compute per step, mean over 10 m: navigation graph (solid) vs OcTree (dashed), log scale"
                            : "map memory: navigation graph (solid) vs OcTree (dashed), log scale",
              cv::Point(L, 30),
              cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  const cv::Scalar colours[] = {{200, 80, 20}, {30, 30, 220}, {40, 160, 40}, {160, 40, 160}, {0, 140, 200}, {90, 90, 90}};
  int legend_y = T + 10;
  for (size_t i = 0; i < all.size(); ++i) {
    const Series& s = all[i];
    const cv::Scalar c = colours[i % 6];
    int phase = 0;
    bool any_octree = false;
    for (size_t k = 1; k < s.driven.size(); ++k) {
      if (s.graph[k - 1] > 0 && s.graph[k] > 0)
        cv::line(img, px(s.driven[k - 1], s.graph[k - 1]), px(s.driven[k], s.graph[k]), c, 2, cv::LINE_AA);
      if (s.octree[k - 1] > 0 && s.octree[k] > 0) {
        dashed(img, px(s.driven[k - 1], s.octree[k - 1]), px(s.driven[k], s.octree[k]), c, phase);
        any_octree = true;
      }
    }
    cv::line(img, cv::Point(W - R + 15, legend_y), cv::Point(W - R + 45, legend_y), c, 2, cv::LINE_AA);
    cv::putText(img, s.label + " graph", cv::Point(W - R + 52, legend_y + 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                black, 1, cv::LINE_AA);
    legend_y += 22;
    if (any_octree) {
      int ph = 0;
      dashed(img, cv::Point(W - R + 15, legend_y), cv::Point(W - R + 45, legend_y), c, ph);
      cv::putText(img, s.label + " OcTree", cv::Point(W - R + 52, legend_y + 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  black, 1, cv::LINE_AA);
      legend_y += 22;
    }
  }
  cv::rectangle(img, px(0, std::pow(10, y1)), px(x1, std::pow(10, y0)), black, 1);
  if (!cv::imwrite(out, img)) {
    std::cerr << "memory_plot: cannot write " << out << "\n";
    return 1;
  }
  return 0;
}
