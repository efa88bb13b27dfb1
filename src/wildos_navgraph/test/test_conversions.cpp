#include <cmath>

#include <gtest/gtest.h>
#include <tf2/LinearMath/Quaternion.h>

#include "wildos_core/synthetic/synthetic_scene.h"
#include "wildos_navgraph/conversions.h"
#include "wildos_navgraph/graph_markers.h"

using namespace wildos_navgraph;

namespace {
geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0, 0, yaw);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}
}  // namespace

TEST(Conversions, ComposesTheTransformWithTheGridOrigin) {
  geometry_msgs::Transform odom_from_base;
  odom_from_base.translation.x = 10.0;
  odom_from_base.translation.y = -2.0;
  odom_from_base.rotation = yawQuaternion(M_PI / 2);
  geometry_msgs::Pose origin;
  origin.position.x = -5.0;  // robot-centric grid: origin behind and right of the robot
  origin.position.y = -5.0;
  origin.orientation.w = 1.0;
  const wildos::Pose2D pose = gridOriginInFixedFrame(odom_from_base, origin);
  EXPECT_NEAR(pose.x, 15.0, 1e-9);
  EXPECT_NEAR(pose.y, -7.0, 1e-9);
  EXPECT_NEAR(pose.yaw, M_PI / 2, 1e-9);
}

TEST(Conversions, RefusesMisSizedGrids) {
  nav_msgs::OccupancyGrid grid;
  grid.info.width = 4;
  grid.info.height = 4;
  grid.info.resolution = 0.1f;
  grid.data.assign(15, 0);
  EXPECT_THROW(toLocalMap(grid, wildos::Pose2D{}, 0.5f), std::invalid_argument);
  grid.data.assign(16, 0);
  EXPECT_NO_THROW(toLocalMap(grid, wildos::Pose2D{}, 0.5f));
}

TEST(Conversions, GraphMessageListsEveryNodeAndEachEdgeOnce) {
  wildos::SyntheticScene scene;
  scene.circles = {{{3.0, 0.0}, 1.0}};
  wildos::NavGraph graph;
  graph.update(scene.sense({0, 0}, wildos::LocalMapSensor{}));
  wildos_msgs::NavGraph msg;
  toMsg(graph, {0.1, 0.0}, msg);
  EXPECT_EQ(msg.nodes.size(), graph.numNodes());
  EXPECT_EQ(msg.edges.size(), graph.numEdges());
  for (const auto& e : msg.edges) EXPECT_LT(e.source, e.target);
  ASSERT_TRUE(msg.has_nearest_node);
  EXPECT_EQ(msg.nearest_node_id, *graph.nearestNode({0.1, 0.0}));
  size_t frontier = 0;
  for (const auto& n : msg.nodes) frontier += n.is_frontier == !n.frontier_points.empty();
  EXPECT_EQ(frontier, msg.nodes.size());
}

TEST(Conversions, MarkersUseThePaperColours) {
  wildos::NavGraph graph;
  graph.update(wildos::SyntheticScene().sense({0, 0}, wildos::LocalMapSensor{}));
  std_msgs::Header header;
  header.frame_id = "map";
  const auto markers = graphMarkers(graph, {0, 0}, header, GraphMarkerOptions{});
  for (const auto& m : markers.markers) {
    if (m.ns == "edges") {
      EXPECT_GT(m.color.r, 0.8f);
    }
    if (m.ns == "free_nodes") {
      EXPECT_GT(m.color.g, 0.6f);
    }
    if (m.ns == "frontier_nodes") {
      EXPECT_GT(m.color.b, 0.8f);
    }
    EXPECT_EQ(m.header.frame_id, "map");
  }
}
