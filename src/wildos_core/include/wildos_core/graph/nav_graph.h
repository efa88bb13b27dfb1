// NavGraph: the sparse navigation graph G^nav_t = (V_t, E_t) of the paper
// (Sec. IV-B), updated from each local map by Algorithms 1-5. Nodes keep a free
// radius r^f and an explored radius r^e; frontier nodes own the unknown cells at
// the free/unknown boundary that they can see. An update touches only the nodes
// near the local map (a spatial index), so its cost does not grow with the graph.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/graph/spatial_index.h"
#include "wildos_core/grid/local_map.h"
#include "wildos_core/grid/signed_distance_field.h"

namespace wildos {

using NodeId = uint32_t;

struct NavGraphParams {
  double r_f_max = 4.0;             // r^f_max [m]: cap on a node's free radius
  int n_samples = 1000;             // N_samples: node samples per update
  double r_trav = 0.5;              // r_trav [m]: clearance a new node needs
  double r_edge = 8.0;              // r_edge [m]: longest edge
  double edge_clearance = 0.3;      // [m] obstacle clearance along an edge (half the robot width)
  float obstacle_threshold = 0.5f;  // a known cell with traversability below it is an obstacle
  uint32_t seed = 0;                // sampling seed: same seed and maps, same graph
  // Algorithm 4 keeps a frontier point only while it is unknown; read literally it
  // also drops points that leave the rolling map, which forgets every frontier
  // behind the robot (and with it any way back to a skipped fork). Off by default.
  bool drop_frontiers_outside_map = false;
  // Algorithm 3 accepts a sample whose free radius is cut short by unknown space.
  // Along the sensing horizon that space is seen a moment later, but the node
  // stays, so the literal rule leaves a dense band of nodes along every route.
  // When set, a sample is accepted only once its free radius is settled: bounded
  // by an obstacle or by r^f_max rather than by what is still unseen.
  bool require_settled_free_radius = true;
  // Remove an edge when the current map shows an obstacle across it.
  bool revalidate_edges = true;
};

struct NavEdge {
  NodeId to;
  float cost;  // length weighted by the inverse traversability along it [m]
};

struct NavNode {
  NodeId id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  float free_radius = 0.0f;      // r^f [m]
  float explored_radius = 0.0f;  // r^e [m]
  std::vector<Eigen::Vector2f> frontier_points;  // unknown cells this node sees
  std::vector<NavEdge> edges;
  bool isFrontier() const { return !frontier_points.empty(); }
};

struct NavGraphUpdateStats {
  double sdf_ms = 0, update_nodes_ms = 0, sample_ms = 0, frontier_ms = 0, edges_ms = 0,
         total_ms = 0;
  int nodes_added = 0, nodes_removed = 0;
  int edges_added = 0, edges_removed = 0;
  int frontier_points_added = 0, frontier_points_removed = 0;
  size_t local_nodes = 0;  // nodes the update looked at
};

class NavGraph {
 public:
  explicit NavGraph(const NavGraphParams& params = NavGraphParams());

  // Algorithm 1: SDFs, UpdateNodes, SampleNewNodes, UpdateFrontierNodes, BuildEdges.
  NavGraphUpdateStats update(const LocalMap& map);

  const NavGraphParams& params() const { return params_; }
  size_t numNodes() const { return num_nodes_; }
  size_t numEdges() const { return num_edges_; }
  const NavNode* node(NodeId id) const;
  std::vector<NodeId> nodeIds() const;
  template <class F>
  void forEachNode(F&& f) const {
    for (size_t i = 0; i < nodes_.size(); ++i)
      if (alive_[i]) f(nodes_[i]);
  }
  std::optional<NodeId> nearestNode(const Eigen::Vector2d& p) const;
  // Bytes held by the graph: nodes, frontier points, adjacency and index.
  size_t memoryBytes() const;
  // Bytes of the working buffers an update keeps sized to the local map (the two
  // SDFs with their scratch, coverage, explored, owned): bounded by the map, not
  // by the distance driven. memoryBytes() + workingBytes() is all the graph holds.
  size_t workingBytes() const;

  // The next id a new node gets; ids are never reused, so they stay persistent.
  NodeId nextId() const { return static_cast<NodeId>(nodes_.size()); }
  // Replaces the graph by saved nodes (ids kept). Throws std::invalid_argument
  // on duplicate ids or edges to missing nodes.
  void restore(const std::vector<NavNode>& nodes, NodeId next_id);

  // The fields of the last update (for inspection and tests).
  const SignedDistanceField& sdfObstacle() const { return sdf_obs_; }
  const SignedDistanceField& sdfUnknown() const { return sdf_unk_; }

 private:
  struct Local;  // the nodes near the current map, gathered once per update

  void computeSdfs(const LocalMap& map);
  void gatherLocal(const LocalMap& map, Local& local) const;
  void updateNodes(const LocalMap& map, Local& local, NavGraphUpdateStats& stats);
  void sampleNewNodes(const LocalMap& map, Local& local, NavGraphUpdateStats& stats);
  void updateFrontierNodes(const LocalMap& map, const Local& local, NavGraphUpdateStats& stats);
  void buildEdges(const LocalMap& map, const Local& local, NavGraphUpdateStats& stats);

  NodeId addNode(const Eigen::Vector2d& p, float r_f, float r_e);
  void removeNode(NodeId id, NavGraphUpdateStats& stats);
  void addEdge(NodeId a, NodeId b, float cost);
  bool connected(NodeId a, NodeId b) const;
  // explored_[cell] = 1 where a cell centre lies within r^e - tolerance of a node.
  void markExplored(const LocalMap& map, const std::vector<NodeId>& nodes, double tolerance);

  NavGraphParams params_;
  std::vector<NavNode> nodes_;  // slot = id; removed nodes leave an empty slot
  std::vector<uint8_t> alive_;
  size_t num_nodes_ = 0;
  size_t num_edges_ = 0;
  SpatialIndex index_;
  std::mt19937 rng_;
  // Largest r^e and node-to-frontier-point distance ever seen: how far outside
  // the map a node can still matter to an update.
  double max_explored_radius_ = 0.0;
  double max_frontier_reach_ = 0.0;

  SignedDistanceField sdf_obs_, sdf_unk_;
  // Per-update scratch over the map's cells, kept to avoid reallocation.
  std::vector<uint8_t> region_scratch_, explored_, owned_;
  std::vector<int32_t> coverage_;
};

}  // namespace wildos
