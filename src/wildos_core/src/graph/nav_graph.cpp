#include "wildos_core/graph/nav_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "wildos_core/grid/grid_line.h"

namespace wildos {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A cell index from a double, clamped before the cast (as in visual_cost_layer.cpp):
// first of a range in [0, cells], last in [-1, cells - 1]; out of the grid: empty.
int firstCell(double v, int cells) { return static_cast<int>(std::clamp(v, 0.0, double(cells))); }
int lastCell(double v, int cells) { return static_cast<int>(std::clamp(v, -1.0, double(cells - 1))); }

}  // namespace

struct NavGraph::Local {
  std::vector<NodeId> near;    // nodes whose r^e or frontier points may reach the map
  std::vector<NodeId> in_map;  // nodes inside the map
};

NavGraph::NavGraph(const NavGraphParams& params)
    : params_(params), index_(std::max(1.0, params.r_f_max)), rng_(params.seed) {}

const NavNode* NavGraph::node(NodeId id) const {
  return id < nodes_.size() && alive_[id] ? &nodes_[id] : nullptr;
}

std::vector<NodeId> NavGraph::nodeIds() const {
  std::vector<NodeId> ids;
  ids.reserve(num_nodes_);
  forEachNode([&](const NavNode& n) { ids.push_back(n.id); });
  return ids;
}

NavGraphUpdateStats NavGraph::update(const LocalMap& map) {
  NavGraphUpdateStats stats;
  const auto t_start = Clock::now();
  computeSdfs(map);
  stats.sdf_ms = msSince(t_start);

  Local local;
  auto t = Clock::now();
  gatherLocal(map, local);
  updateNodes(map, local, stats);
  stats.update_nodes_ms = msSince(t);

  t = Clock::now();
  sampleNewNodes(map, local, stats);
  stats.sample_ms = msSince(t);

  t = Clock::now();
  updateFrontierNodes(map, local, stats);
  stats.frontier_ms = msSince(t);

  t = Clock::now();
  buildEdges(map, local, stats);
  stats.edges_ms = msSince(t);

  stats.local_nodes = local.near.size();
  stats.total_ms = msSince(t_start);
  return stats;
}

void NavGraph::computeSdfs(const LocalMap& map) {
  const size_t n = map.states().size();
  region_scratch_.resize(n);
  for (size_t i = 0; i < n; ++i) region_scratch_[i] = map.state(i) == CellState::kObstacle;
  sdf_obs_.compute(region_scratch_, map.width(), map.height(), map.resolution(), false);
  for (size_t i = 0; i < n; ++i) region_scratch_[i] = map.state(i) == CellState::kUnknown;
  // Beyond the map nothing is known: the border counts as unknown.
  sdf_unk_.compute(region_scratch_, map.width(), map.height(), map.resolution(), true);
}

void NavGraph::gatherLocal(const LocalMap& map, Local& local) const {
  const double margin = std::max(max_explored_radius_, max_frontier_reach_) + map.resolution();
  const Eigen::Vector2d lo = map.boundsMin() - Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d hi = map.boundsMax() + Eigen::Vector2d::Constant(margin);
  index_.queryBox(lo, hi, local.near);
  std::sort(local.near.begin(), local.near.end());  // ids: a deterministic order
  for (NodeId id : local.near) {
    if (map.contains(nodes_[id].position)) local.in_map.push_back(id);
  }
}

// Algorithm 2.
void NavGraph::updateNodes(const LocalMap& map, Local& local, NavGraphUpdateStats& stats) {
  std::vector<NodeId> kept;
  kept.reserve(local.in_map.size());
  for (NodeId id : local.in_map) {
    NavNode& v = nodes_[id];
    int ix, iy;
    map.worldToCell(v.position, ix, iy);
    const CellState s = map.state(ix, iy);
    if (s == CellState::kObstacle) {  // r^f = 0: the node lies inside an obstacle
      removeNode(id, stats);
      continue;
    }
    kept.push_back(id);
    // An unknown cell says nothing new about the node (occluded, or no return).
    if (s == CellState::kUnknown) continue;
    const float d_obs = sdf_obs_.at(ix, iy);
    const float d_unk = sdf_unk_.at(ix, iy);
    v.free_radius = std::min({d_obs, d_unk, static_cast<float>(params_.r_f_max)});
    v.explored_radius = std::max(v.explored_radius, d_unk);
    max_explored_radius_ = std::max(max_explored_radius_, double(v.explored_radius));
  }
  local.in_map.swap(kept);
  local.near.erase(std::remove_if(local.near.begin(), local.near.end(),
                                  [this](NodeId id) { return !alive_[id]; }),
                   local.near.end());
}

// Algorithm 3 (and the settled-radius refinement, see NavGraphParams). A sample is also checked against the nodes accepted before it in
// the same update, so that no two nodes lie within each other's free radius.
void NavGraph::sampleNewNodes(const LocalMap& map, Local& local, NavGraphUpdateStats& stats) {
  std::vector<int> free_cells;
  free_cells.reserve(map.states().size());
  for (int i = 0, n = static_cast<int>(map.states().size()); i < n; ++i) {
    if (map.state(i) == CellState::kFree) free_cells.push_back(i);
  }
  if (free_cells.empty()) return;
  std::uniform_int_distribution<size_t> pick(0, free_cells.size() - 1);
  std::vector<NodeId> nearby;
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(params_.r_f_max);
  for (int k = 0; k < params_.n_samples; ++k) {
    const int i = free_cells[pick(rng_)];
    const float clearance = std::min(sdf_obs_.at(i), sdf_unk_.at(i));
    if (clearance <= params_.r_trav) continue;
    if (params_.require_settled_free_radius &&
        sdf_unk_.at(i) < std::min(sdf_obs_.at(i), static_cast<float>(params_.r_f_max)))
      continue;
    const Eigen::Vector2d p = map.cellCenter(i % map.width(), i / map.width());
    nearby.clear();
    index_.queryBox(p - reach, p + reach, nearby);
    const bool redundant = std::any_of(nearby.begin(), nearby.end(), [&](NodeId j) {
      return (nodes_[j].position - p).norm() <= nodes_[j].free_radius;
    });
    if (redundant) continue;
    const NodeId id =
        addNode(p, std::min(clearance, static_cast<float>(params_.r_f_max)), sdf_unk_.at(i));
    local.near.push_back(id);
    local.in_map.push_back(id);
    ++stats.nodes_added;
  }
}

void NavGraph::markExplored(const LocalMap& map, const std::vector<NodeId>& nodes,
                            double tolerance) {
  // Union of the discs |c - p| < r^e - tolerance over the map's cell centres c,
  // as per-row difference arrays: one add per disc row, then a prefix sum.
  const int w = map.width(), h = map.height();
  coverage_.assign(static_cast<size_t>(w + 1) * h, 0);
  for (NodeId id : nodes) {
    const NavNode& v = nodes_[id];
    const double r = (v.explored_radius - tolerance) / map.resolution();
    const Eigen::Vector2d g = map.worldToGrid(v.position);
    if (!(r > 0.0) || !g.allFinite()) continue;
    // Clamped in double before the int cast: a cast beyond int is undefined, and the
    // optimiser turned one into an index outside the row (a map at 1e300 m).
    const int y0 = firstCell(std::floor(g.y() - r - 0.5), h);
    const int y1 = lastCell(std::ceil(g.y() + r - 0.5), h);
    for (int iy = y0; iy <= y1; ++iy) {
      const double dy = iy + 0.5 - g.y();
      if (dy * dy >= r * r) continue;
      const double half = std::sqrt(r * r - dy * dy);
      const int x0 = firstCell(std::floor(g.x() - half - 0.5) + 1.0, w);
      const int x1 = lastCell(std::ceil(g.x() + half - 0.5) - 1.0, w);
      if (x0 > x1) continue;
      int32_t* row = &coverage_[static_cast<size_t>(iy) * (w + 1)];
      ++row[x0];
      --row[x1 + 1];
    }
  }
  explored_.assign(static_cast<size_t>(w) * h, 0);
  for (int iy = 0; iy < h; ++iy) {
    const int32_t* row = &coverage_[static_cast<size_t>(iy) * (w + 1)];
    int32_t sum = 0;
    for (int ix = 0; ix < w; ++ix) {
      sum += row[ix];
      explored_[static_cast<size_t>(iy) * w + ix] = sum > 0;
    }
  }
}

// Algorithm 4.
void NavGraph::updateFrontierNodes(const LocalMap& map, const Local& local,
                                   NavGraphUpdateStats& stats) {
  const double res = map.resolution();
  // A cell whose centre lies within half a cell of r^e is on the explored boundary.
  const double tolerance = 0.5 * res;

  // Step 1: drop frontier points that became known (or fell inside an explored
  // radius, Fig. 2h); remember the cells kept, so that none is assigned twice.
  markExplored(map, local.near, tolerance);
  owned_.assign(map.states().size(), 0);
  for (NodeId id : local.near) {
    NavNode& v = nodes_[id];
    if (!v.isFrontier()) continue;
    auto keep = [&](const Eigen::Vector2f& pf) {
      int ix, iy;
      if (!map.worldToCell(pf.cast<double>(), ix, iy)) return !params_.drop_frontiers_outside_map;
      const int i = map.index(ix, iy);
      if (map.state(i) != CellState::kUnknown || explored_[i]) return false;
      owned_[i] = 1;
      return true;
    };
    const size_t before = v.frontier_points.size();
    v.frontier_points.erase(
        std::remove_if(v.frontier_points.begin(), v.frontier_points.end(),
                       [&](const Eigen::Vector2f& pf) { return !keep(pf); }),
        v.frontier_points.end());
    stats.frontier_points_removed += static_cast<int>(before - v.frontier_points.size());
  }
  // Step 2 (isFrontier = frontier points non-empty) holds by construction.

  // Step 3: unknown cells next to a free cell, outside every explored radius, go
  // to the nearest node that sees them. The free cell must keep the robot's half
  // width off obstacles, as an edge does: an unknown pocket in a ragged hedge's
  // shadow, reached only through a gap narrower than the robot, is no frontier (the
  // robot stood before such pockets until their nodes were blacklisted, with the
  // way round the hedge among them).
  const int w = map.width(), h = map.height();
  const float clearance = static_cast<float>(params_.edge_clearance);
  const auto reachable = [&](int x, int y) {
    return map.state(x, y) == CellState::kFree && sdf_obs_.at(map.index(x, y)) > clearance;
  };
  std::vector<std::pair<double, NodeId>> by_distance;
  by_distance.reserve(local.in_map.size());
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      if (map.state(ix, iy) != CellState::kUnknown) continue;
      const bool boundary = (ix > 0 && reachable(ix - 1, iy)) || (ix + 1 < w && reachable(ix + 1, iy)) ||
                            (iy > 0 && reachable(ix, iy - 1)) || (iy + 1 < h && reachable(ix, iy + 1));
      if (!boundary) continue;
      const int target = map.index(ix, iy);
      if (owned_[target] || explored_[target]) continue;
      const Eigen::Vector2d p = map.cellCenter(ix, iy);
      by_distance.clear();
      for (NodeId id : local.in_map) {
        by_distance.emplace_back((nodes_[id].position - p).squaredNorm(), id);
      }
      // The nearest few nodes almost always see the cell: sort the rest only if not.
      const size_t head = std::min<size_t>(8, by_distance.size());
      std::partial_sort(by_distance.begin(), by_distance.begin() + head, by_distance.end());
      for (size_t k = 0; k < by_distance.size(); ++k) {
        if (k == head) std::sort(by_distance.begin() + head, by_distance.end());
        const auto [d2, id] = by_distance[k];
        // Collision-free: the line crosses known, obstacle-free cells until it
        // reaches the unknown cell itself.
        const bool visible = walkLine(map, nodes_[id].position, p, [&](int i) {
          return i == target || map.state(i) == CellState::kFree;
        });
        if (!visible) continue;
        nodes_[id].frontier_points.push_back(p.cast<float>());
        max_frontier_reach_ = std::max(max_frontier_reach_, std::sqrt(d2));
        owned_[target] = 1;
        ++stats.frontier_points_added;
        break;
      }
    }
  }
}

// Algorithm 5, over the nodes inside the map (the only ones it can check).
void NavGraph::buildEdges(const LocalMap& map, const Local& local, NavGraphUpdateStats& stats) {
  if (params_.revalidate_edges) {
    for (NodeId a : local.in_map) {
      NavNode& va = nodes_[a];
      for (size_t k = 0; k < va.edges.size();) {
        const NodeId b = va.edges[k].to;
        const bool blocked =
            b > a && map.contains(nodes_[b].position) &&
            !walkLine(map, va.position, nodes_[b].position,
                      [&](int i) { return map.state(i) != CellState::kObstacle; });
        if (!blocked) {
          ++k;
          continue;
        }
        va.edges.erase(va.edges.begin() + k);
        auto& back = nodes_[b].edges;
        back.erase(std::remove_if(back.begin(), back.end(),
                                  [a](const NavEdge& e) { return e.to == a; }),
                   back.end());
        --num_edges_;
        ++stats.edges_removed;
      }
    }
  }
  const double r_edge_sq = params_.r_edge * params_.r_edge;
  const float clearance = static_cast<float>(params_.edge_clearance);
  for (size_t ia = 0; ia < local.in_map.size(); ++ia) {
    const NodeId a = local.in_map[ia];
    for (size_t ib = ia + 1; ib < local.in_map.size(); ++ib) {
      const NodeId b = local.in_map[ib];
      const Eigen::Vector2d& pa = nodes_[a].position;
      const Eigen::Vector2d& pb = nodes_[b].position;
      if ((pa - pb).squaredNorm() > r_edge_sq || connected(a, b)) continue;
      double inverse_traversability = 0.0;
      int cells = 0;
      const bool free = walkLine(map, pa, pb, [&](int i) {
        if (map.state(i) != CellState::kFree || sdf_obs_.at(i) <= clearance) return false;
        inverse_traversability += 1.0 / std::max(0.05f, map.traversability(i % map.width(),
                                                                           i / map.width()));
        ++cells;
        return true;
      });
      if (!free) continue;
      addEdge(a, b, static_cast<float>((pa - pb).norm() * inverse_traversability / cells));
      ++stats.edges_added;
    }
  }
}

NodeId NavGraph::addNode(const Eigen::Vector2d& p, float r_f, float r_e) {
  const NodeId id = nextId();
  NavNode v;
  v.id = id;
  v.position = p;
  v.free_radius = r_f;
  v.explored_radius = r_e;
  nodes_.push_back(std::move(v));
  alive_.push_back(1);
  index_.insert(id, p);
  ++num_nodes_;
  max_explored_radius_ = std::max(max_explored_radius_, double(r_e));
  return id;
}

void NavGraph::removeNode(NodeId id, NavGraphUpdateStats& stats) {
  NavNode& v = nodes_[id];
  for (const NavEdge& e : v.edges) {
    auto& back = nodes_[e.to].edges;
    back.erase(std::remove_if(back.begin(), back.end(),
                              [id](const NavEdge& x) { return x.to == id; }),
               back.end());
    --num_edges_;
    ++stats.edges_removed;
  }
  index_.erase(id, v.position);
  stats.frontier_points_removed += static_cast<int>(v.frontier_points.size());
  const Eigen::Vector2d p = v.position;
  v = NavNode();
  v.id = id;
  v.position = p;
  alive_[id] = 0;
  --num_nodes_;
  ++stats.nodes_removed;
}

void NavGraph::addEdge(NodeId a, NodeId b, float cost) {
  nodes_[a].edges.push_back({b, cost});
  nodes_[b].edges.push_back({a, cost});
  ++num_edges_;
}

bool NavGraph::connected(NodeId a, NodeId b) const {
  const auto& ea = nodes_[a].edges;
  const auto& eb = nodes_[b].edges;
  const auto& shorter = ea.size() <= eb.size() ? ea : eb;
  const NodeId other = ea.size() <= eb.size() ? b : a;
  return std::any_of(shorter.begin(), shorter.end(),
                     [other](const NavEdge& e) { return e.to == other; });
}

std::optional<NodeId> NavGraph::nearestNode(const Eigen::Vector2d& p) const {
  if (num_nodes_ == 0) return std::nullopt;
  std::vector<NodeId> ids;
  // Grow a square around p until the best node found lies within the square's
  // inscribed circle: then no node outside it can be nearer.
  for (double half = index_.cellSize();; half *= 2.0) {
    ids.clear();
    index_.queryBox(p - Eigen::Vector2d::Constant(half), p + Eigen::Vector2d::Constant(half), ids);
    double best = std::numeric_limits<double>::infinity();
    std::optional<NodeId> best_id;
    for (NodeId id : ids) {
      const double d = (nodes_[id].position - p).norm();
      if (d < best || (d == best && best_id && id < *best_id)) {
        best = d;
        best_id = id;
      }
    }
    if (best_id && (best <= half || ids.size() == num_nodes_)) return best_id;
  }
}

size_t NavGraph::memoryBytes() const {
  size_t bytes = sizeof(*this) + nodes_.capacity() * sizeof(NavNode) + alive_.capacity();
  for (const NavNode& v : nodes_) {
    bytes += v.frontier_points.capacity() * sizeof(Eigen::Vector2f) +
             v.edges.capacity() * sizeof(NavEdge);
  }
  return bytes + index_.memoryBytes();
}

size_t NavGraph::workingBytes() const {
  return sdf_obs_.memoryBytes() + sdf_unk_.memoryBytes() + region_scratch_.capacity() +
         explored_.capacity() + owned_.capacity() + coverage_.capacity() * sizeof(int32_t);
}

void NavGraph::restore(const std::vector<NavNode>& nodes, NodeId next_id) {
  std::vector<NavNode> slots(next_id);
  for (NodeId i = 0; i < next_id; ++i) slots[i].id = i;
  std::vector<uint8_t> alive(next_id, 0);
  size_t half_edges = 0;
  for (const NavNode& v : nodes) {
    if (v.id >= next_id || alive[v.id]) {
      std::ostringstream msg;
      msg << "node id " << v.id << " is duplicated or not below next_id " << next_id;
      throw std::invalid_argument(msg.str());
    }
    slots[v.id] = v;
    alive[v.id] = 1;
    half_edges += v.edges.size();
  }
  for (const NavNode& v : nodes) {
    for (const NavEdge& e : v.edges) {
      const bool mirrored =
          e.to < next_id && alive[e.to] &&
          std::any_of(slots[e.to].edges.begin(), slots[e.to].edges.end(),
                      [&](const NavEdge& back) { return back.to == v.id; });
      if (!mirrored) {
        std::ostringstream msg;
        msg << "edge " << v.id << " -> " << e.to << " has no node or no reverse edge";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  nodes_ = std::move(slots);
  alive_ = std::move(alive);
  num_nodes_ = nodes.size();
  num_edges_ = half_edges / 2;
  index_.clear();
  max_explored_radius_ = 0.0;
  max_frontier_reach_ = 0.0;
  for (const NavNode& v : nodes_) {
    if (!alive_[v.id]) continue;
    index_.insert(v.id, v.position);
    max_explored_radius_ = std::max(max_explored_radius_, double(v.explored_radius));
    for (const Eigen::Vector2f& pf : v.frontier_points) {
      max_frontier_reach_ = std::max(max_frontier_reach_, (pf.cast<double>() - v.position).norm());
    }
  }
}

}  // namespace wildos
