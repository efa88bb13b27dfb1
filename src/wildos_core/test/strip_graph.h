// A synthetic planning graph of the soak's kind (docs/soak-2km.md): a strip of
// `length` metres driven along +x, ~4.5 nodes per metre across 28 m, explored
// discs of 3-8 m, edges to every node within 6 m, and frontier nodes along both
// sides (never explored, so their number grows with the length, ~18 % of the
// nodes) and at the head of the strip. 80 % of the frontiers carry random heading
// scores. Shared by the planner benchmark and the planner's equivalence tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "wildos_core/planning/planning_graph.h"

namespace wildos {

struct StripNode {
  NodeId id;
  Eigen::Vector2d position;
  float explored_radius;
  bool frontier;
  std::vector<Eigen::Vector2f> frontier_points;
};
struct StripEdge {
  NodeId a, b;
  float cost;
};
// The graph as a message carries it: nodes, then each undirected edge once.
struct StripLayout {
  std::vector<StripNode> nodes;
  std::vector<StripEdge> edges;
};

inline StripLayout stripLayout(double length, unsigned seed, double nodes_per_metre = 4.5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> across(-14.0, 14.0), radius(3.0, 8.0), unit(0.0, 1.0);
  StripLayout out;
  const size_t n = static_cast<size_t>(std::max(2.0, length * nodes_per_metre));
  for (size_t k = 0; k < n; ++k) {
    StripNode v;
    v.id = static_cast<NodeId>(k + 1);
    v.position = {length * (k + unit(rng)) / n, across(rng)};
    v.explored_radius = static_cast<float>(radius(rng));
    const bool side = std::abs(v.position.y()) > 11.5;
    const bool head = v.position.x() > length - 8.0;
    v.frontier = side || head;
    if (v.frontier) {
      // Points on the edge of the disc, facing out of the strip (or ahead).
      const double centre = head && !side ? 0.0 : (v.position.y() > 0 ? M_PI / 2 : -M_PI / 2);
      const int points = 3 + static_cast<int>(unit(rng) * 6);
      for (int p = 0; p < points; ++p) {
        const double a = centre + (unit(rng) - 0.5) * 1.6;
        v.frontier_points.push_back(
            (v.position + v.explored_radius * Eigen::Vector2d(std::cos(a), std::sin(a))).cast<float>());
      }
    }
    out.nodes.push_back(std::move(v));
  }
  std::sort(out.nodes.begin(), out.nodes.end(),
            [](const StripNode& a, const StripNode& b) { return a.position.x() < b.position.x(); });
  for (size_t i = 0; i < out.nodes.size(); ++i)
    for (size_t j = i + 1; j < out.nodes.size(); ++j) {
      const double dx = out.nodes[j].position.x() - out.nodes[i].position.x();
      if (dx > 6.0) break;
      const double d = (out.nodes[j].position - out.nodes[i].position).norm();
      if (d <= 6.0) out.edges.push_back({out.nodes[i].id, out.nodes[j].id, static_cast<float>(d)});
    }
  return out;
}

// The copy the planner nodelet makes of every graph message (toPlanningGraph): with
// bulk, as it does now (addEdges); without, as it did (addEdge edge by edge).
inline PlanningGraph stripGraph(const StripLayout& layout, int n_bins = PlanningGraph::kDefaultNumBins,
                                bool bulk = true) {
  PlanningGraph g(n_bins);
  g.reserve(layout.nodes.size());
  for (const StripNode& v : layout.nodes)
    g.addNode(v.id, v.position, v.explored_radius, v.frontier, v.frontier_points);
  if (bulk) {
    std::vector<PlanningGraph::IdEdge> edges;
    edges.reserve(layout.edges.size());
    for (const StripEdge& e : layout.edges) edges.push_back({e.a, e.b, e.cost});
    g.addEdges(edges);
  } else {
    for (const StripEdge& e : layout.edges)
      if (g.indexOf(e.a) && g.indexOf(e.b)) g.addEdge(e.a, e.b, e.cost);
  }
  return g;
}

inline void scoreStrip(PlanningGraph& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (NodeIndex i : g.frontierIndices()) {
    if (unit(rng) >= 0.8f) continue;
    std::vector<float> s(static_cast<size_t>(g.numBins()));
    for (float& x : s) x = unit(rng);
    g.setScores(g.node(i).id, s, 5.0f);
  }
}

}  // namespace wildos
