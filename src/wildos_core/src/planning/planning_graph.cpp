#include "wildos_core/planning/planning_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wildos {
namespace {

// Bucket size of the nearest-node index: about the node spacing of a navigation
// graph (r^f_max), so a query near the graph touches a handful of buckets.
constexpr double kIndexCellSize = 4.0;

}  // namespace

PlanningGraph::PlanningGraph(int n_bins) : n_bins_(n_bins), spatial_index_(kIndexCellSize) {
  if (n_bins < 1) throw std::invalid_argument("PlanningGraph: n_bins must be >= 1");
}

PlanningGraph PlanningGraph::fromNavGraph(const NavGraph& graph, int n_bins) {
  PlanningGraph out(n_bins);
  out.reserve(graph.numNodes());
  graph.forEachNode([&](const NavNode& v) {
    out.addNode(v.id, v.position, v.explored_radius, v.isFrontier(), v.frontier_points);
  });
  // NavGraph already stores each edge in both end nodes: copy every node's own
  // list, which writes the adjacency in order instead of scattering the far ends.
  size_t directed = 0;
  graph.forEachNode([&](const NavNode& v) {
    std::vector<PlanningEdge>& adjacency = out.adjacency_[out.requireIndex(v.id)];
    adjacency.reserve(v.edges.size());
    for (const NavEdge& e : v.edges) {
      if (!std::isfinite(e.cost) || e.cost < 0.0f)
        throw std::invalid_argument("PlanningGraph: edge from " + std::to_string(v.id) +
                                    " has an invalid cost");
      adjacency.push_back({out.requireIndex(e.to), e.cost});
    }
    directed += v.edges.size();
  });
  out.num_edges_ = directed / 2;
  return out;
}

void PlanningGraph::reserve(size_t num_nodes) {
  nodes_.reserve(num_nodes);
  adjacency_.reserve(num_nodes);
  score_slot_.reserve(num_nodes);
}

bool PlanningGraph::insertId(NodeId id, NodeIndex index) {
  if (indexOf(id)) return false;
  const size_t dense_limit = std::max<size_t>(size_t(1) << 16, 4 * (nodes_.size() + 1));
  if (id < dense_limit) {
    if (id >= index_by_id_.size())
      index_by_id_.resize(std::max<size_t>(size_t(id) + 1, 2 * index_by_id_.size()), kNoIndex);
    index_by_id_[id] = index;
  } else {
    sparse_index_.emplace(id, index);
  }
  return true;
}

NodeIndex PlanningGraph::addNode(NodeId id, const Eigen::Vector2d& position, float explored_radius,
                                 bool is_frontier, std::vector<Eigen::Vector2f> frontier_points) {
  if (!position.allFinite())
    throw std::invalid_argument("PlanningGraph: node " + std::to_string(id) +
                                " has a non-finite position");
  if (!std::isfinite(explored_radius) || explored_radius < 0.0f)
    throw std::invalid_argument("PlanningGraph: node " + std::to_string(id) +
                                " has an invalid explored radius");
  const NodeIndex index = static_cast<NodeIndex>(nodes_.size());
  if (!insertId(id, index))
    throw std::invalid_argument("PlanningGraph: duplicate node id " + std::to_string(id));
  PlanningNode node;
  node.id = id;
  node.position = position;
  node.explored_radius = explored_radius;
  node.is_frontier = is_frontier;
  node.frontier_points = std::move(frontier_points);
  // The same box CoarseGrid::build spanned by walking every node.
  extent_lo_ = extent_lo_.cwiseMin(position - Eigen::Vector2d::Constant(explored_radius));
  extent_hi_ = extent_hi_.cwiseMax(position + Eigen::Vector2d::Constant(explored_radius));
  max_explored_radius_ = std::max(max_explored_radius_, double(explored_radius));
  for (const Eigen::Vector2f& p : node.frontier_points) {
    if (!p.allFinite()) continue;
    extent_lo_ = extent_lo_.cwiseMin(p.cast<double>());
    extent_hi_ = extent_hi_.cwiseMax(p.cast<double>());
    max_frontier_reach_ = std::max(max_frontier_reach_, (p.cast<double>() - position).norm());
  }
  nodes_.push_back(std::move(node));
  adjacency_.emplace_back();
  score_slot_.push_back(-1);
  if (is_frontier) frontier_indices_.push_back(index);
  spatial_index_.insert(index, position);
  return index;
}

NodeIndex PlanningGraph::requireIndex(NodeId id) const {
  const std::optional<NodeIndex> index = indexOf(id);
  if (!index) throw std::invalid_argument("PlanningGraph: unknown node id " + std::to_string(id));
  return *index;
}

void PlanningGraph::addEdge(NodeId a, NodeId b, float cost) {
  const NodeIndex ia = requireIndex(a), ib = requireIndex(b);
  if (ia == ib) throw std::invalid_argument("PlanningGraph: self loop at " + std::to_string(a));
  // Dijkstra is only correct for non-negative costs.
  if (!std::isfinite(cost) || cost < 0.0f)
    throw std::invalid_argument("PlanningGraph: edge " + std::to_string(a) + "-" +
                                std::to_string(b) + " has an invalid cost");
  adjacency_[ia].push_back({ib, cost});
  adjacency_[ib].push_back({ia, cost});
  ++num_edges_;
}

size_t PlanningGraph::addEdges(const std::vector<IdEdge>& edges) {
  // Plain indices rather than optionals and fields written one by one: a value built
  // on the stack and read back whole stalled the store forwarding, 40 ns per edge.
  const auto lookup = [this](NodeId id) {
    if (id < index_by_id_.size()) return index_by_id_[id];
    const std::optional<NodeIndex> i = sparseIndexOf(id);
    return i ? *i : kNoIndex;
  };
  edge_ends_.resize(edges.size());
  std::vector<uint32_t> cursor(nodes_.size(), 0);  // first the degree, then the next slot
  size_t skipped = 0;
  for (size_t k = 0; k < edges.size(); ++k) {
    const IdEdge& e = edges[k];
    NodeIndex ia = lookup(e.a), ib = lookup(e.b);
    if (ia == kNoIndex || ib == kNoIndex) {
      ++skipped;
      ia = ib = kNoIndex;
    } else {
      if (ia == ib) throw std::invalid_argument("PlanningGraph: self loop at " + std::to_string(e.a));
      if (!std::isfinite(e.cost) || e.cost < 0.0f)
        throw std::invalid_argument("PlanningGraph: edge " + std::to_string(e.a) + "-" +
                                    std::to_string(e.b) + " has an invalid cost");
      ++cursor[ia];
      ++cursor[ib];
    }
    edge_ends_[k].first = ia;
    edge_ends_[k].second = ib;
  }
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const uint32_t degree = cursor[i];
    cursor[i] = static_cast<uint32_t>(adjacency_[i].size());
    if (degree > 0) adjacency_[i].resize(adjacency_[i].size() + degree);
  }
  // The same order as addEdge one by one: each edge appends to both of its ends.
  for (size_t k = 0; k < edges.size(); ++k) {
    const NodeIndex ia = edge_ends_[k].first, ib = edge_ends_[k].second;
    if (ia == kNoIndex) continue;
    const float cost = edges[k].cost;
    PlanningEdge& to_b = adjacency_[ia][cursor[ia]++];
    to_b.to = ib;
    to_b.cost = cost;
    PlanningEdge& to_a = adjacency_[ib][cursor[ib]++];
    to_a.to = ia;
    to_a.cost = cost;
    ++num_edges_;
  }
  return skipped;
}

void PlanningGraph::setScores(NodeId id, const std::vector<float>& scores, float distance) {
  const NodeIndex index = requireIndex(id);
  if (static_cast<int>(scores.size()) != n_bins_)
    throw std::invalid_argument("PlanningGraph: node " + std::to_string(id) + " got " +
                                std::to_string(scores.size()) + " scores for " +
                                std::to_string(n_bins_) + " bins");
  // A NaN compares false with everything: it would win or lose every max in Algorithm 7
  // at random. Refused here so that no caller can plan with one.
  if (!std::all_of(scores.begin(), scores.end(), [](float s) { return std::isfinite(s); }))
    throw std::invalid_argument("PlanningGraph: node " + std::to_string(id) + " got a score that is not finite");
  if (std::isnan(distance) || distance < 0.0f)
    throw std::invalid_argument("PlanningGraph: node " + std::to_string(id) + " got a NaN or negative D");
  int32_t slot = score_slot_[index];
  if (slot < 0) {
    if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.pop_back();
    } else {
      slot = static_cast<int32_t>(score_distance_.size());
      score_distance_.push_back(0.0f);
      score_values_.resize(score_values_.size() + n_bins_);
    }
    score_slot_[index] = slot;
  }
  std::copy(scores.begin(), scores.end(), score_values_.begin() + size_t(slot) * n_bins_);
  score_distance_[slot] = distance;
}

void PlanningGraph::clearScores(NodeId id) {
  const NodeIndex index = requireIndex(id);
  if (score_slot_[index] < 0) return;
  free_slots_.push_back(score_slot_[index]);
  score_slot_[index] = -1;
}

std::optional<NodeIndex> PlanningGraph::sparseIndexOf(NodeId id) const {
  if (sparse_index_.empty()) return std::nullopt;
  const auto it = sparse_index_.find(id);
  if (it == sparse_index_.end()) return std::nullopt;
  return it->second;
}

const float* PlanningGraph::scores(NodeIndex index) const {
  const int32_t slot = score_slot_[index];
  return slot < 0 ? nullptr : score_values_.data() + size_t(slot) * n_bins_;
}

float PlanningGraph::scoreDistance(NodeIndex index) const {
  const int32_t slot = score_slot_[index];
  return slot < 0 ? std::numeric_limits<float>::infinity() : score_distance_[slot];
}

int PlanningGraph::headingBin(const Eigen::Vector2d& direction, int n_bins) {
  const double bin_width = 2.0 * M_PI / n_bins;
  const long k = std::lround(std::atan2(direction.y(), direction.x()) / bin_width);
  // atan2 spans (-pi, pi]: negative headings wrap to the upper bins.
  return static_cast<int>(((k % n_bins) + n_bins) % n_bins);
}

std::optional<NodeIndex> PlanningGraph::nearestNode(const Eigen::Vector2d& p) const {
  if (nodes_.empty() || !p.allFinite()) return std::nullopt;
  std::vector<uint32_t> candidates;
  // Grow a square around p until the best node lies within its inscribed circle:
  // no node outside the square can then be nearer.
  for (double half = kIndexCellSize;; half *= 2.0) {
    candidates.clear();
    spatial_index_.queryBox(p - Eigen::Vector2d::Constant(half),
                            p + Eigen::Vector2d::Constant(half), candidates);
    double best = std::numeric_limits<double>::infinity();
    std::optional<NodeIndex> best_index;
    for (uint32_t i : candidates) {
      const double d = (nodes_[i].position - p).squaredNorm();
      if (d < best || (d == best && i < *best_index)) {
        best = d;
        best_index = i;
      }
    }
    if (best_index && (best <= half * half || candidates.size() == nodes_.size()))
      return best_index;
  }
}

void PlanningGraph::nodesWithin(const Eigen::Vector2d& p, double radius,
                                std::vector<NodeIndex>& out) const {
  if (!p.allFinite() || !std::isfinite(radius) || radius < 0.0) return;
  std::vector<uint32_t> candidates;
  spatial_index_.queryBox(p - Eigen::Vector2d::Constant(radius),
                          p + Eigen::Vector2d::Constant(radius), candidates);
  const double r2 = radius * radius;
  for (uint32_t i : candidates)
    if ((nodes_[i].position - p).squaredNorm() <= r2) out.push_back(i);
}

void PlanningGraph::nodesInBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                               std::vector<NodeIndex>& out) const {
  if (!lo.allFinite() || !hi.allFinite()) return;
  std::vector<uint32_t> candidates;
  spatial_index_.queryBox(lo, hi, candidates);
  for (uint32_t i : candidates) {
    const Eigen::Vector2d& p = nodes_[i].position;
    if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y()) out.push_back(i);
  }
}

}  // namespace wildos
