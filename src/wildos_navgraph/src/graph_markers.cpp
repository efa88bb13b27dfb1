#include "wildos_navgraph/graph_markers.h"

#include <cmath>

namespace wildos_navgraph {
namespace {

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

geometry_msgs::Point point(double x, double y, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker marker(const std_msgs::Header& header, const std::string& ns,
                                  int type, double scale, const std_msgs::ColorRGBA& colour) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = scale;
  m.color = colour;
  return m;
}

}  // namespace

visualization_msgs::MarkerArray graphMarkers(const wildos::NavGraph& graph,
                                             const Eigen::Vector2d& robot,
                                             const std_msgs::Header& header,
                                             const GraphMarkerOptions& options) {
  using visualization_msgs::Marker;
  Marker edges = marker(header, "edges", Marker::LINE_LIST, 0.04, rgba(0.9f, 0.1f, 0.1f, 0.8f));
  Marker free_nodes =
      marker(header, "free_nodes", Marker::SPHERE_LIST, options.node_scale, rgba(0.1f, 0.7f, 0.1f));
  Marker frontier_nodes = marker(header, "frontier_nodes", Marker::SPHERE_LIST,
                                 options.node_scale, rgba(0.1f, 0.25f, 0.9f));
  Marker frontier_points =
      marker(header, "frontier_points", Marker::POINTS, 0.08, rgba(0.3f, 0.75f, 1.0f));
  Marker explored =
      marker(header, "explored_radius", Marker::LINE_LIST, 0.02, rgba(0.6f, 0.6f, 0.6f, 0.6f));
  constexpr int kSegments = 32;
  graph.forEachNode([&](const wildos::NavNode& v) {
    const geometry_msgs::Point p = point(v.position.x(), v.position.y(), 0.05);
    (v.isFrontier() ? frontier_nodes : free_nodes).points.push_back(p);
    for (const wildos::NavEdge& e : v.edges) {
      if (e.to < v.id) continue;
      const wildos::NavNode* u = graph.node(e.to);
      edges.points.push_back(p);
      edges.points.push_back(point(u->position.x(), u->position.y(), 0.05));
    }
    for (const auto& pf : v.frontier_points)
      frontier_points.points.push_back(point(pf.x(), pf.y(), 0.02));
    if ((v.position - robot).norm() > options.explored_circle_range) return;
    for (int k = 0; k < kSegments; ++k) {
      for (int j : {k, k + 1}) {
        const double a = 2.0 * M_PI * j / kSegments;
        explored.points.push_back(point(v.position.x() + v.explored_radius * std::cos(a),
                                        v.position.y() + v.explored_radius * std::sin(a), 0.01));
      }
    }
  });
  visualization_msgs::MarkerArray out;
  for (Marker* m : {&edges, &free_nodes, &frontier_nodes, &frontier_points, &explored}) {
    // rviz rejects an empty list marker: send a DELETE instead.
    if (m->points.empty()) m->action = Marker::DELETE;
    out.markers.push_back(*m);
  }
  return out;
}

}  // namespace wildos_navgraph
