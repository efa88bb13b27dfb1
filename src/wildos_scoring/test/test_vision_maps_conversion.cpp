#include "wildos_scoring/vision_maps_conversion.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

using namespace wildos_scoring;

namespace {

sensor_msgs::Image floatImage(uint32_t w, uint32_t h, float value) {
  sensor_msgs::Image img;
  img.width = w;
  img.height = h;
  img.encoding = "32FC1";
  img.step = w * sizeof(float);
  img.data.resize(img.step * h);
  std::vector<float> values(w * h, value);
  std::memcpy(img.data.data(), values.data(), img.data.size());
  return img;
}

wildos_msgs::CameraVisionMaps camera(uint32_t w = 64, uint32_t h = 48) {
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header.frame_id = "camera_front_optical";
  c.camera_info.width = w;
  c.camera_info.height = h;
  c.camera_info.K = {50, 0, 31.5, 0, 50, 23.5, 0, 0, 1};
  // Optical frame looking along world +x from 0.7 m: columns x_opt = -y, y_opt = -z, z_opt = x.
  c.camera_pose.position.z = 0.7;
  c.camera_pose.orientation.x = -0.5;
  c.camera_pose.orientation.y = 0.5;
  c.camera_pose.orientation.z = -0.5;
  c.camera_pose.orientation.w = 0.5;
  c.traversability = floatImage(w, h, 1.0f);
  c.frontiers = floatImage(w, h, 0.25f);
  return c;
}

}  // namespace

TEST(VisionMapsConversion, WrapsTheMapsWithoutCopyingAndProjects) {
  wildos_msgs::VisionMaps msg;
  msg.cameras.push_back(camera());
  std::vector<std::string> errors;
  const std::vector<CameraMaps> maps = toCameraMaps(msg, errors);
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(maps[0].frontiers.ptr<float>(0), reinterpret_cast<const float*>(msg.cameras[0].frontiers.data.data()));
  EXPECT_FLOAT_EQ(maps[0].frontiers.at<float>(10, 10), 0.25f);
  // A point 5 m ahead at the camera's height lands on the principal point.
  const auto pixel = maps[0].camera.project(Eigen::Vector3d(5.0, 0.0, 0.7));
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 31.5, 1e-6);
  EXPECT_NEAR(pixel->y(), 23.5, 1e-6);
  EXPECT_EQ(toCameraFrames(maps).size(), 1u);
}

TEST(VisionMapsConversion, RefusesBadCamerasOneByOneWithAReason) {
  wildos_msgs::VisionMaps msg;
  msg.cameras.push_back(camera());
  msg.cameras.push_back(camera());
  msg.cameras.back().frontiers.encoding = "mono8";
  msg.cameras.push_back(camera());
  msg.cameras.back().traversability = floatImage(32, 24, 1.0f);  // not the camera's size
  msg.cameras.push_back(camera());
  msg.cameras.back().traversability.data.resize(10);  // truncated
  msg.cameras.push_back(camera());
  msg.cameras.back().camera_info.K[0] = NAN;
  msg.cameras.push_back(camera());
  msg.cameras.back().camera_pose.orientation.w = 3.0;  // not a rotation
  std::vector<std::string> errors;
  const std::vector<CameraMaps> maps = toCameraMaps(msg, errors);
  EXPECT_EQ(maps.size(), 1u);
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_NE(errors[0].find("encoding 'mono8'"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("32x24"), std::string::npos) << errors[1];
  EXPECT_NE(errors[0].find("camera_front_optical"), std::string::npos);
}

TEST(VisionMapsConversion, FrontierNodesCarryTheirFrontierHeading) {
  wildos_msgs::NavGraph graph;
  wildos_msgs::NavGraphNode a, b, c;
  a.id = 1;
  a.position.x = 2.0;
  a.is_frontier = true;
  geometry_msgs::Point32 p;
  p.x = 2.0;
  p.y = 3.0;
  a.frontier_points = {p, p};
  b.id = 2;  // not a frontier
  c.id = 3;
  c.is_frontier = true;
  c.position.x = NAN;
  c.frontier_points = {p};
  graph.nodes = {a, b, c};
  const auto nodes = frontierNodes(graph, 0.4);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0].id, 1u);
  EXPECT_DOUBLE_EQ(nodes[0].position.z(), 0.4);
  EXPECT_TRUE(nodes[0].frontier_heading.isApprox(Eigen::Vector2d(0.0, 3.0)));
}
