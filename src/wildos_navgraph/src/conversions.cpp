#include "wildos_navgraph/conversions.h"

#include <cmath>

#include <Eigen/Geometry>
#include <geometry_msgs/Point32.h>

namespace wildos_navgraph {
namespace {

Eigen::Quaterniond toEigen(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

}  // namespace

wildos::Pose2D gridOriginInFixedFrame(const geometry_msgs::Transform& t,
                                      const geometry_msgs::Pose& origin) {
  const Eigen::Quaterniond q_t = toEigen(t.rotation);
  const Eigen::Quaterniond q_o = toEigen(origin.orientation);
  const Eigen::Vector3d p = q_t * Eigen::Vector3d(origin.position.x, origin.position.y,
                                                  origin.position.z) +
                            Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  // A gravity-aligned map: its yaw is the heading of its rotated x axis.
  const Eigen::Vector3d x_axis = (q_t * q_o) * Eigen::Vector3d::UnitX();
  wildos::Pose2D pose;
  pose.x = p.x();
  pose.y = p.y();
  pose.yaw = std::atan2(x_axis.y(), x_axis.x());
  return pose;
}

wildos::LocalMap toLocalMap(const nav_msgs::OccupancyGrid& grid, const wildos::Pose2D& origin,
                            float obstacle_threshold) {
  return wildos::LocalMap::fromOccupancy(static_cast<int>(grid.info.width),
                                         static_cast<int>(grid.info.height),
                                         grid.info.resolution, origin, grid.data,
                                         obstacle_threshold);
}

void toMsg(const wildos::NavGraph& graph, const Eigen::Vector2d& robot,
           wildos_msgs::NavGraph& msg) {
  msg.nodes.clear();
  msg.edges.clear();
  msg.nodes.reserve(graph.numNodes());
  msg.edges.reserve(graph.numEdges());
  graph.forEachNode([&](const wildos::NavNode& v) {
    wildos_msgs::NavGraphNode n;
    n.id = v.id;
    n.position.x = v.position.x();
    n.position.y = v.position.y();
    n.free_radius = v.free_radius;
    n.explored_radius = v.explored_radius;
    n.is_frontier = v.isFrontier();
    n.frontier_points.resize(v.frontier_points.size());
    for (size_t k = 0; k < v.frontier_points.size(); ++k) {
      n.frontier_points[k].x = v.frontier_points[k].x();
      n.frontier_points[k].y = v.frontier_points[k].y();
    }
    msg.nodes.push_back(std::move(n));
    for (const wildos::NavEdge& e : v.edges) {
      if (e.to < v.id) continue;
      wildos_msgs::NavGraphEdge edge;
      edge.source = v.id;
      edge.target = e.to;
      edge.cost = e.cost;
      msg.edges.push_back(edge);
    }
  });
  const auto nearest = graph.nearestNode(robot);
  msg.has_nearest_node = nearest.has_value();
  msg.nearest_node_id = nearest.value_or(0);
  msg.robot_position.x = robot.x();
  msg.robot_position.y = robot.y();
  msg.robot_position.z = 0.0;
}

}  // namespace wildos_navgraph
