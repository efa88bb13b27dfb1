// PlanningGraph: the planner's compact copy of the scored navigation graph
// G^score_t = (V_t, E_t, S_t, D_t) of the paper (Sec. IV-E, IV-F): nodes, weighted
// adjacency and, per frontier node, the N_bins goal-heading scores s^(k) and the
// distance D at which they were set (the multi-heading score of Sec. IV-E).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/graph/spatial_index.h"

namespace wildos {

// Nodes are addressed by a dense index 0..numNodes()-1 inside the planner (cheap
// arrays for the searches) and by their persistent NodeId outside it.
using NodeIndex = uint32_t;

struct PlanningEdge {
  NodeIndex to;
  float cost;  // [m] as in the navigation graph
};

struct PlanningNode {
  NodeId id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  float explored_radius = 0.0f;  // r^e [m]
  bool is_frontier = false;      // v in F^geo_t
  std::vector<Eigen::Vector2f> frontier_points;
};

class PlanningGraph {
 public:
  static constexpr int kDefaultNumBins = 16;  // N_bins (parameter table)

  // Throws std::invalid_argument when n_bins < 1.
  explicit PlanningGraph(int n_bins = kDefaultNumBins);

  // Copies nodes and edges of a navigation graph; no node is scored yet.
  static PlanningGraph fromNavGraph(const NavGraph& graph, int n_bins = kDefaultNumBins);

  void reserve(size_t num_nodes);

  // Adds a node and returns its index. Throws std::invalid_argument on a duplicate
  // id, a non-finite position or a negative or non-finite explored radius.
  NodeIndex addNode(NodeId id, const Eigen::Vector2d& position, float explored_radius,
                    bool is_frontier, std::vector<Eigen::Vector2f> frontier_points = {});

  // Adds the undirected edge (a, b); add each edge once. Throws
  // std::invalid_argument on an unknown id, a self loop or a cost that is negative
  // or not finite.
  void addEdge(NodeId a, NodeId b, float cost);

  // One edge of a graph message, by node ids.
  struct IdEdge {
    NodeId a, b;
    float cost;
  };
  // The edges of a whole graph (each undirected edge once), in order, as addEdge one by
  // one would add them; edges that name an unknown node are skipped, and their count is
  // returned. Every edge is checked before any is added, so a throw (a self loop, a cost
  // that is negative or not finite) adds none; each node's list is then reserved at its
  // final size. Why: the planner copies every graph message, and per-edge look-ups and
  // reallocations were most of that copy's time (docs/soak-2km.md).
  size_t addEdges(const std::vector<IdEdge>& edges);

  // S_t(v) = [s^(0) .. s^(N_bins-1)] and D_t(v) of node `id` (D may be +inf, as
  // Algorithm 8 sets it for never-projected frontiers). Replaces earlier scores.
  // Throws std::invalid_argument on an unknown id, scores.size() != numBins(), a score
  // that is not finite (NaN, inf) or a D that is NaN or negative; the node's earlier
  // scores, if any, are then kept (a caller that drops the node plans it with s_def).
  void setScores(NodeId id, const std::vector<float>& scores, float distance);
  void clearScores(NodeId id);

  int numBins() const { return n_bins_; }
  size_t numNodes() const { return nodes_.size(); }
  size_t numEdges() const { return num_edges_; }
  size_t numFrontierNodes() const { return frontier_indices_.size(); }

  const PlanningNode& node(NodeIndex index) const { return nodes_[index]; }
  const std::vector<PlanningEdge>& edges(NodeIndex index) const { return adjacency_[index]; }
  const std::vector<NodeIndex>& frontierIndices() const { return frontier_indices_; }
  std::optional<NodeIndex> indexOf(NodeId id) const {
    // Inline: the dense table answers the navigation graph's ids.
    if (id < index_by_id_.size() && index_by_id_[id] != kNoIndex) return index_by_id_[id];
    return sparseIndexOf(id);
  }

  bool hasScores(NodeIndex index) const { return score_slot_[index] >= 0; }
  // The N_bins scores of a node, or nullptr when it is unscored.
  const float* scores(NodeIndex index) const;
  // D of a node; +inf when it is unscored.
  float scoreDistance(NodeIndex index) const;

  // Heading bin of a direction: round(atan2(dy, dx) / (2 pi / N)) mod N, so bin k
  // is centred on the heading k * 2 pi / N (bin 0 = +x).
  static int headingBin(const Eigen::Vector2d& direction, int n_bins);
  int headingBin(const Eigen::Vector2d& direction) const { return headingBin(direction, n_bins_); }

  // The node nearest to p (lowest index on ties); none for an empty graph or a
  // non-finite p. Cost: the index buckets around p, not the graph.
  std::optional<NodeIndex> nearestNode(const Eigen::Vector2d& p) const;
  // Appends the nodes within `radius` of p.
  void nodesWithin(const Eigen::Vector2d& p, double radius, std::vector<NodeIndex>& out) const;
  // Appends the nodes whose position lies in the box [lo, hi]. Cost: the index buckets
  // the box covers (or the buckets themselves when fewer), not the graph.
  void nodesInBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, std::vector<NodeIndex>& out) const;

  // Kept up to date by addNode, so that a plan need not walk every node for them:
  // the box of every node's explored disc and every finite frontier point (+inf/-inf
  // when empty), the largest explored radius, and the largest distance of a finite
  // frontier point from its node.
  const Eigen::Vector2d& extentLo() const { return extent_lo_; }
  const Eigen::Vector2d& extentHi() const { return extent_hi_; }
  double maxExploredRadius() const { return max_explored_radius_; }
  double maxFrontierReach() const { return max_frontier_reach_; }

 private:
  static constexpr NodeIndex kNoIndex = std::numeric_limits<NodeIndex>::max();
  std::optional<NodeIndex> sparseIndexOf(NodeId id) const;
  NodeIndex requireIndex(NodeId id) const;
  std::vector<std::pair<NodeIndex, NodeIndex>> edge_ends_;  // scratch of addEdges
  bool insertId(NodeId id, NodeIndex index);

  int n_bins_;
  std::vector<PlanningNode> nodes_;
  std::vector<std::vector<PlanningEdge>> adjacency_;
  std::vector<NodeIndex> frontier_indices_;
  // id -> index: a flat table for ids up to a few times the node count (the
  // navigation graph's ids are dense: never reused, handed out in order), a hash
  // map for the rest. Copying a graph looks up both ends of every edge.
  std::vector<NodeIndex> index_by_id_;
  std::unordered_map<NodeId, NodeIndex> sparse_index_;
  size_t num_edges_ = 0;
  SpatialIndex spatial_index_;
  Eigen::Vector2d extent_lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d extent_hi_ = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  double max_explored_radius_ = 0.0;
  double max_frontier_reach_ = 0.0;
  // Scores live in one flat array, n_bins_ per scored node, so that the many
  // unscored nodes cost 4 bytes each and lookups stay contiguous.
  std::vector<int32_t> score_slot_;  // per node: slot or -1 (unscored)
  std::vector<float> score_values_;  // n_bins_ per slot
  std::vector<float> score_distance_;
  std::vector<int32_t> free_slots_;  // slots released by clearScores, reused first
};

}  // namespace wildos
