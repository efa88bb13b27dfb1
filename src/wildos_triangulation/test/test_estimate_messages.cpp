// Core -> message conversions: the goal, its covariance, the white particles, the cyan sphere.
#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "wildos_triangulation/estimate_messages.h"

using namespace wildos_triangulation;

namespace {

std_msgs::Header header() {
  std_msgs::Header h;
  h.frame_id = "map";
  h.stamp = ros::Time(12.5);
  return h;
}

}  // namespace

TEST(EstimateMessages, GoalAndSpreadCarryThePositionAndItsCovariance) {
  const Eigen::Vector3d p(60.0, -3.0, 1.2);
  Eigen::Matrix3d cov;
  cov << 4, 1, 0, 1, 9, 2, 0, 2, 0.25;
  const auto pose = goalPose(header(), p);
  EXPECT_EQ(pose.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(pose.pose.position.x, 60.0);
  EXPECT_DOUBLE_EQ(pose.pose.orientation.w, 1.0);
  EXPECT_DOUBLE_EQ(goalPoint(header(), p).point.z, 1.2);
  const auto spread = goalSpread(header(), p, cov);
  EXPECT_EQ(spread.header.stamp, ros::Time(12.5));
  EXPECT_DOUBLE_EQ(spread.pose.pose.position.y, -3.0);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[0], 4.0);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[1], 1.0);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[7], 9.0);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[8], 2.0);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[14], 0.25);
  EXPECT_DOUBLE_EQ(spread.pose.covariance[21], 0.0);  // orientation: not estimated
}

TEST(EstimateMessages, ParticlesAreWhiteAndThinnedToTheCap) {
  std::vector<Eigen::Vector3d> particles;
  for (int i = 0; i < 10; ++i) particles.emplace_back(i, 2 * i, 0.5);
  const auto all = particleCloud(header(), particles, 100);
  ASSERT_EQ(all->width * all->height, 10u);
  sensor_msgs::PointCloud2ConstIterator<float> y(*all, "y");
  sensor_msgs::PointCloud2ConstIterator<uint8_t> rgb(*all, "rgb");
  y += 3;
  EXPECT_FLOAT_EQ(*y, 6.0f);
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 255);
  EXPECT_EQ(rgb[2], 255);
  const auto thinned = particleCloud(header(), particles, 4);  // every 3rd: 0, 3, 6, 9
  ASSERT_EQ(thinned->width, 4u);
  sensor_msgs::PointCloud2ConstIterator<float> x(*thinned, "x");
  x += 3;
  EXPECT_FLOAT_EQ(*x, 9.0f);
  EXPECT_EQ(particleCloud(header(), particles, 0)->width, 0u);
  EXPECT_EQ(particleCloud(header(), {}, 10)->width, 0u);
}

TEST(EstimateMessages, MarkerIsACyanSphere) {
  const auto m = goalMarker(header(), Eigen::Vector3d(1, 2, 3), 1.5);
  EXPECT_EQ(m.type, visualization_msgs::Marker::SPHERE);
  EXPECT_EQ(m.action, visualization_msgs::Marker::ADD);
  EXPECT_DOUBLE_EQ(m.scale.z, 1.5);
  EXPECT_FLOAT_EQ(m.color.r, 0.0f);
  EXPECT_FLOAT_EQ(m.color.g, 1.0f);
  EXPECT_FLOAT_EQ(m.color.b, 1.0f);
  EXPECT_GT(m.color.a, 0.5f);
  EXPECT_DOUBLE_EQ(m.pose.position.y, 2.0);
}
