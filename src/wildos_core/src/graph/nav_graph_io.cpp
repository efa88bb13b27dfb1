#include "wildos_core/graph/nav_graph_io.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "wildos_core/util/atomic_file.h"

namespace wildos {
namespace {
constexpr const char* kMagic = "wildos_navgraph";
// 2 added the end line. Version 1 files (no end line) still load, but a version 1
// file cut at a line boundary cannot be told from a smaller graph.
constexpr int kVersion = 2;

// Node ids are never reused, so next_id exceeds the live nodes by every node ever
// removed (only nodes that end up inside an obstacle are), and restore() holds a
// slot per id. A next_id the file's size cannot account for is corruption: at most
// one id per byte (a node line has over 30), and at least kMinIdBound (a few MB of
// slots) so that a small graph that lost most of its nodes still loads.
constexpr unsigned long long kIdsPerByte = 1;
constexpr unsigned long long kMinIdBound = 1ull << 16;
constexpr size_t kMinCharsPerPoint = 4;  // " x y": a frontier point takes 4 characters or more

// Enough digits that every value reads back as the very same double or float.
void putDouble(std::ostream& out, double v) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
}
void putFloat(std::ostream& out, float v) {
  out << std::setprecision(std::numeric_limits<float>::max_digits10) << v;
}
}  // namespace

// Format (version 2):
//   wildos_navgraph 2
//   next_id <N>
//   node <id> <x> <y> <r_f> <r_e> <k> <fx_1> <fy_1> ... <fx_k> <fy_k>
//   edge <a> <b> <cost>            (each undirected edge once, a < b)
//   end <nodes> <edges>            (the counts of the lines above: a cut file is seen)
void writeNavGraph(const NavGraph& graph, std::ostream& out) {
  out << kMagic << ' ' << kVersion << "\nnext_id " << graph.nextId() << '\n';
  graph.forEachNode([&](const NavNode& v) {
    out << "node " << v.id << ' ';
    putDouble(out, v.position.x());
    out << ' ';
    putDouble(out, v.position.y());
    out << ' ';
    putFloat(out, v.free_radius);
    out << ' ';
    putFloat(out, v.explored_radius);
    out << ' ' << v.frontier_points.size();
    for (const auto& pf : v.frontier_points) {
      out << ' ';
      putFloat(out, pf.x());
      out << ' ';
      putFloat(out, pf.y());
    }
    out << '\n';
  });
  size_t edges = 0;
  graph.forEachNode([&](const NavNode& v) {
    for (const NavEdge& e : v.edges) {
      if (v.id >= e.to) continue;
      out << "edge " << v.id << ' ' << e.to << ' ';
      putFloat(out, e.cost);
      out << '\n';
      ++edges;
    }
  });
  out << "end " << graph.numNodes() << ' ' << edges << '\n';
}

std::string navGraphText(const NavGraph& graph) {
  std::ostringstream out;
  writeNavGraph(graph, out);
  return out.str();
}

void saveNavGraph(const NavGraph& graph, const std::string& path) {
  AtomicWriteOptions options;
  options.keep_backup = true;
  writeFileAtomically(path, [&](std::ostream& out) { writeNavGraph(graph, out); }, options);
}

void saveNavGraphText(const std::string& text, const std::string& path) {
  AtomicWriteOptions options;
  options.keep_backup = true;
  writeFileAtomically(path, [&](std::ostream& out) { out << text; }, options);
}

void loadNavGraph(NavGraph& graph, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open navigation graph file " + path + ": " +
                             std::strerror(errno));
  std::error_code size_error;
  const unsigned long long file_bytes = std::filesystem::file_size(path, size_error);
  if (size_error)
    throw std::runtime_error("cannot read the size of " + path + ": " + size_error.message());
  const unsigned long long id_bound =
      std::min<unsigned long long>(std::max(kMinIdBound, kIdsPerByte * file_bytes),
                                   std::numeric_limits<NodeId>::max());

  int line_no = 0;
  auto fail = [&](const std::string& why) {
    std::ostringstream msg;
    msg << path << ":" << line_no << ": " << why;
    throw std::runtime_error(msg.str());
  };
  std::string line, word;
  // The writer ends every line: a last line without its newline was cut.
  auto nextLine = [&]() {
    if (!std::getline(in, line)) return false;
    ++line_no;
    if (in.eof()) fail("the line is cut short (no end of line): truncated file");
    return true;
  };
  auto expectLineEnd = [&](std::istringstream& fields) {
    if (!(fields >> std::ws).eof()) fail("unexpected text after the record");
  };

  if (!nextLine()) {
    line_no = 1;
    fail("empty file, not a wildos navigation graph");
  }
  int version = 0;
  {
    std::istringstream header(line);
    if (!(header >> word >> version) || word != kMagic) fail("not a wildos navigation graph");
    if (version < 1 || version > kVersion) fail("unsupported version " + std::to_string(version));
    expectLineEnd(header);
  }
  long long next_id = -1;
  std::vector<NavNode> nodes;
  std::vector<size_t> slot;  // id -> index in nodes + 1
  std::unordered_set<unsigned long long> edge_keys;
  bool ended = false;
  while (nextLine()) {
    std::istringstream fields(line);
    if (!(fields >> word)) continue;
    if (ended) fail("'" + word + "' after the end line");
    if (word == "next_id") {
      if (next_id >= 0) fail("a second next_id");
      if (!(fields >> next_id) || next_id < 0) fail("bad next_id");
      if (static_cast<unsigned long long>(next_id) > id_bound)
        fail("next_id " + std::to_string(next_id) + " is more than a file of " +
             std::to_string(file_bytes) + " bytes can account for (at most " +
             std::to_string(id_bound) + "): corrupt file");
      slot.assign(static_cast<size_t>(next_id), 0);
    } else if (word == "node") {
      if (next_id < 0) fail("node before next_id");
      NavNode v;
      unsigned long long k = 0;
      double x, y;
      if (!(fields >> v.id >> x >> y >> v.free_radius >> v.explored_radius >> k))
        fail("bad node line");
      if (v.id >= slot.size() || slot[v.id]) fail("node id out of range or repeated");
      if (k > line.size() / kMinCharsPerPoint)
        fail("the node declares " + std::to_string(k) +
             " frontier points, more than its line can hold: corrupt file");
      v.position = {x, y};
      v.frontier_points.resize(static_cast<size_t>(k));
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
      const unsigned long long key = (static_cast<unsigned long long>(std::min(a, b)) << 32) |
                                     std::max(a, b);
      if (!edge_keys.insert(key).second) fail("repeated edge");
      nodes[slot[a] - 1].edges.push_back({b, cost});
      nodes[slot[b] - 1].edges.push_back({a, cost});
    } else if (word == "end" && version >= 2) {
      unsigned long long declared_nodes = 0, declared_edges = 0;
      if (!(fields >> declared_nodes >> declared_edges)) fail("bad end line");
      if (declared_nodes != nodes.size() || declared_edges != edge_keys.size())
        fail("the end line counts " + std::to_string(declared_nodes) + " nodes and " +
             std::to_string(declared_edges) + " edges, the file has " +
             std::to_string(nodes.size()) + " and " + std::to_string(edge_keys.size()) +
             ": records were lost or added");
      ended = true;
    } else {
      fail("unknown record '" + word + "'");
    }
    expectLineEnd(fields);
  }
  if (version >= 2 && !ended) fail("the file ends here without its end line: truncated file");
  if (next_id < 0) fail("missing next_id");
  try {
    graph.restore(nodes, static_cast<NodeId>(next_id));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace wildos
