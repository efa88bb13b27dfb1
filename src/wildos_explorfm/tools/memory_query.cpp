// Offline retrospective query: `memory_query GRAPH_FILE --query "golf cart"` reads the
// visual memory saved beside a navigation graph (GRAPH_FILE.vmem) and prints, as JSON, the
// candidates the memory gives for the query with their evidence (the same core the
// ExploRFM nodelet asks on a new query), and the nearest graph node to each.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/memory/retrospective_query.h"
#include "wildos_core/triangulation/goal_triangulator.h"
#include "wildos_explorfm/text_encoder.h"

namespace {

int usage() {
  std::cerr << "usage: memory_query GRAPH_FILE --query TEXT [--memory FILE (default GRAPH_FILE.vmem)]\n"
               "       [--encoder table|minilm] [--encoder-path FILE (default: the shipped model's table)]\n"
               "       [--tau-sim T (default 0.09)] [--min-views N] [--min-baseline M]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  std::string graph_file = argv[1], memory_file, query, encoder = "table", encoder_path = DEFAULT_TABLE;
  wildos::RetrospectiveQueryParams params;
  params.rays = wildos::rayIntersectionParams(wildos::GoalTriangulatorParams());
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--query") query = next();
      else if (a == "--memory") memory_file = next();
      else if (a == "--encoder") encoder = next();
      else if (a == "--encoder-path") encoder_path = next();
      else if (a == "--tau-sim") params.tau_sim = std::stof(next());
      else if (a == "--min-views") params.min_views = static_cast<size_t>(std::stoul(next()));
      else if (a == "--min-baseline") params.min_baseline = std::stod(next());
      else throw std::invalid_argument("unknown argument " + a);
    }
    if (query.empty()) throw std::invalid_argument("--query is required");
  } catch (const std::exception& e) {
    std::cerr << "memory_query: " << e.what() << "\n";
    return usage();
  }
  if (memory_file.empty()) memory_file = wildos::memoryPathFor(graph_file);
  try {
    wildos::NavGraph graph;
    wildos::loadNavGraph(graph, graph_file);
    wildos::VisualMemory memory;
    memory.load(memory_file);
    const auto text = wildos_explorfm::makeTextEncoder(encoder, encoder_path);
    const std::vector<float> q = text->encode(query);
    const wildos::RetrospectiveResult r = wildos::retrospectiveQuery(memory, q, params);
    nlohmann::json out;
    out["query"] = query;
    out["memory"] = {{"file", memory_file}, {"entries", memory.size()}, {"nodes", memory.nodes()},
                     {"bytes", memory.bytes()}, {"D", memory.dim()},
                     {"bytes_per_node", memory.nodes() ? memory.bytes() / memory.nodes() : 0}};
    out["graph_nodes"] = graph.numNodes();
    out["tau_sim"] = params.tau_sim;
    out["hits"] = r.hits;
    out["candidates"] = nlohmann::json::array();
    const auto entries = memory.entries();
    for (const wildos::MemoryCandidate& c : r.candidates) {
      nlohmann::json j;
      j["position"] = {c.point.x(), c.point.y(), c.point.z()};
      j["confident"] = c.confident;
      j["views"] = c.views;
      j["baseline_m"] = c.baseline;
      j["similarity"] = c.similarity;
      j["spread_m"] = c.sigma;
      j["range_m"] = c.range;
      j["evidence"] = c.evidence;
      nlohmann::json nodes = nlohmann::json::array();
      for (size_t e : c.entries) nodes.push_back(entries[e]->node);
      j["seen_from_nodes"] = nodes;
      double first = std::numeric_limits<double>::infinity(), last = -first;
      for (double s : c.stamps) first = std::min(first, s), last = std::max(last, s);
      j["seen_between_s"] = {first, last};
      out["candidates"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "memory_query: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
