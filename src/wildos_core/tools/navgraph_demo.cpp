// Drives a robot along a route through a synthetic forest, builds the navigation
// graph from its local maps, and writes a picture and a JSON summary.
//   navgraph_demo [--out DIR] [--length METRES] [--seed N]
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "graph_drawing.h"
#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

int main(int argc, char** argv) {
  std::string out = ".";
  double length = 150.0;
  uint32_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--out") out = argv[i + 1];
    else if (key == "--length") length = std::stod(argv[i + 1]);
    else if (key == "--seed") seed = static_cast<uint32_t>(std::stoul(argv[i + 1]));
    else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  const auto route = meanderingRoute(length, 12.0, 80.0);
  SyntheticScene scene = SyntheticScene::forest(seed, {-20, -45}, {length + 20, 45}, 7.0, 0.5,
                                                route, 2.5);
  scene.walls.push_back({{30.0, 8.0}, {30.0, 25.0}, 0.3});  // a fence beside the trail
  scene.patches.push_back({{60.0, -16.0}, 5.0, 0.0f});      // a pond

  NavGraphParams params;
  params.seed = seed;
  NavGraph graph(params);
  const auto poses = resampleRoute(route, 0.2);  // 5 Hz maps at 1 m/s
  double total_ms = 0.0, max_ms = 0.0;
  RollingMap rolling;
  for (size_t k = 0; k < poses.size(); ++k) {
    const auto stats = graph.update(rolling.integrate(scene.sense(poses[k], LocalMapSensor{})));
    total_ms += stats.total_ms;
    max_ms = std::max(max_ms, stats.total_ms);
    if (k % 100 == 0) {
      std::fprintf(stderr, "\r  %5.0f m driven  %5zu nodes  %5zu edges", 0.2 * k,
                   graph.numNodes(), graph.numEdges());
    }
  }
  std::fprintf(stderr, "\n");
  size_t frontier_nodes = 0;
  graph.forEachNode([&](const NavNode& v) { frontier_nodes += v.isFrontier(); });

  const std::string png = out + "/navgraph.png";
  cv::imwrite(png, drawGraph(graph, scene, poses, 6.0));
  saveNavGraph(graph, out + "/navgraph.txt");
  std::ofstream json(out + "/navgraph_summary.json");
  json << "{\n  \"distance_m\": " << 0.2 * (poses.size() - 1) << ",\n  \"updates\": " << poses.size()
       << ",\n  \"nodes\": " << graph.numNodes() << ",\n  \"edges\": " << graph.numEdges()
       << ",\n  \"frontier_nodes\": " << frontier_nodes
       << ",\n  \"memory_bytes\": " << graph.memoryBytes()
       << ",\n  \"mean_update_ms\": " << total_ms / poses.size()
       << ",\n  \"max_update_ms\": " << max_ms << "\n}\n";
  std::cout << "wrote " << png << ", " << out << "/navgraph.txt and " << out
            << "/navgraph_summary.json\n";
  return 0;
}
