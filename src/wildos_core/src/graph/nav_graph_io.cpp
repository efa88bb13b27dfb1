#include "wildos_core/graph/nav_graph_io.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace wildos {
namespace {
constexpr const char* kMagic = "wildos_navgraph";
constexpr int kVersion = 1;
}  // namespace

// Format:
//   wildos_navgraph 1
//   next_id <N>
//   node <id> <x> <y> <r_f> <r_e> <k> <fx_1> <fy_1> ... <fx_k> <fy_k>
//   edge <a> <b> <cost>            (each undirected edge once, a < b)
void saveNavGraph(const NavGraph& graph, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write navigation graph to " + tmp);
    out << std::setprecision(9) << kMagic << ' ' << kVersion << "\nnext_id " << graph.nextId()
        << '\n';
    graph.forEachNode([&](const NavNode& v) {
      out << "node " << v.id << ' ' << v.position.x() << ' ' << v.position.y() << ' '
          << v.free_radius << ' ' << v.explored_radius << ' ' << v.frontier_points.size();
      for (const auto& pf : v.frontier_points) out << ' ' << pf.x() << ' ' << pf.y();
      out << '\n';
    });
    graph.forEachNode([&](const NavNode& v) {
      for (const NavEdge& e : v.edges)
        if (v.id < e.to) out << "edge " << v.id << ' ' << e.to << ' ' << e.cost << '\n';
    });
    if (!out) throw std::runtime_error("failed writing navigation graph to " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot move " + tmp + " to " + path);
  }
}

void loadNavGraph(NavGraph& graph, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open navigation graph file " + path);
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    std::ostringstream msg;
    msg << path << ":" << line_no << ": " << why;
    throw std::runtime_error(msg.str());
  };
  std::string line, word;
  std::getline(in, line);
  ++line_no;
  {
    std::istringstream header(line);
    int version = 0;
    if (!(header >> word >> version) || word != kMagic) fail("not a wildos navigation graph");
    if (version != kVersion) fail("unsupported version " + std::to_string(version));
  }
  long long next_id = -1;
  std::vector<NavNode> nodes;
  std::vector<size_t> slot;  // id -> index in nodes + 1
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream fields(line);
    if (!(fields >> word)) continue;
    if (word == "next_id") {
      if (!(fields >> next_id) || next_id < 0) fail("bad next_id");
      slot.assign(static_cast<size_t>(next_id), 0);
    } else if (word == "node") {
      if (next_id < 0) fail("node before next_id");
      NavNode v;
      size_t k = 0;
      double x, y;
      if (!(fields >> v.id >> x >> y >> v.free_radius >> v.explored_radius >> k))
        fail("bad node line");
      if (v.id >= slot.size() || slot[v.id]) fail("node id out of range or repeated");
      v.position = {x, y};
      v.frontier_points.resize(k);
      for (auto& pf : v.frontier_points)
        if (!(fields >> pf.x() >> pf.y())) fail("node has fewer frontier points than declared");
      nodes.push_back(std::move(v));
      slot[nodes.back().id] = nodes.size();
    } else if (word == "edge") {
      NodeId a, b;
      float cost;
      if (!(fields >> a >> b >> cost)) fail("bad edge line");
      if (a >= slot.size() || b >= slot.size() || !slot[a] || !slot[b] || a == b)
        fail("edge between unknown nodes");
      nodes[slot[a] - 1].edges.push_back({b, cost});
      nodes[slot[b] - 1].edges.push_back({a, cost});
    } else {
      fail("unknown record '" + word + "'");
    }
  }
  if (next_id < 0) fail("missing next_id");
  try {
    graph.restore(nodes, static_cast<NodeId>(next_id));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace wildos
