// cloudToFixedFrame: the LiDAR cloud into fixed-frame points, refusing clouds whose
// data does not hold the points they declare (PCL would read past the data).
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "wildos_octomap/ros/cloud_input.h"

using wildos_octomap::cloudToFixedFrame;

namespace {

// x, y, z, label (FLOAT32 each), one row.
sensor_msgs::PointCloud2 cloud(const std::vector<Eigen::Vector4f>& points) {
  sensor_msgs::PointCloud2 c;
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                         "z", 1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::FLOAT32);
  m.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z"), l(c, "label");
  for (const auto& p : points) {
    *x = p[0], *y = p[1], *z = p[2], *l = p[3];
    ++x, ++y, ++z, ++l;
  }
  return c;
}

const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

}  // namespace

TEST(CloudInput, MovesTheFinitePointsIntoTheFixedFrameAndMarksUntraversableLabels) {
  Eigen::Isometry3d sensor = kIdentity;
  sensor.translation() = Eigen::Vector3d(10, 0, 1);
  const auto out = cloudToFixedFrame(cloud({{1, 2, 3, 0}, {NAN, 0, 0, 0}, {0, 0, -1, 4}}), sensor, {4});
  ASSERT_EQ(out.points.size(), 2u);
  EXPECT_EQ(out.non_finite, 1u);
  EXPECT_TRUE(out.points[0].isApprox(Eigen::Vector3f(11, 2, 4)));
  ASSERT_EQ(out.untraversable.size(), 1u);
  EXPECT_TRUE(out.untraversable[0].isApprox(Eigen::Vector3f(10, 0, 0)));
}

TEST(CloudInput, ReadsLabelsOfPaddedRowsAtTheirPoints) {
  sensor_msgs::PointCloud2 c = cloud({{1, 0, 0, 0}, {2, 0, 0, 4}, {3, 0, 0, 0}, {4, 0, 0, 4}});
  // Two rows of two points, each row padded by 8 bytes.
  std::vector<uint8_t> padded;
  for (int r = 0; r < 2; ++r) {
    padded.insert(padded.end(), c.data.begin() + r * 32, c.data.begin() + r * 32 + 32);
    padded.insert(padded.end(), 8, 0xFF);
  }
  c.width = 2, c.height = 2, c.row_step = 40, c.data = padded;
  const auto out = cloudToFixedFrame(c, kIdentity, {4});
  ASSERT_EQ(out.points.size(), 4u);
  ASSERT_EQ(out.untraversable.size(), 2u);
  EXPECT_FLOAT_EQ(out.untraversable[0].x(), 2.0f);
  EXPECT_FLOAT_EQ(out.untraversable[1].x(), 4.0f);
}

TEST(CloudInput, RefusesTruncatedDataShortStepsAndFieldsBeyondThePoint) {
  sensor_msgs::PointCloud2 c = cloud({{1, 2, 3, 0}, {4, 5, 6, 0}, {7, 8, 9, 0}});
  c.data.resize(20);  // the points end 28 bytes later
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity), std::runtime_error);
  c = cloud({{1, 2, 3, 0}});
  c.height = 1000;  // rows the data does not hold
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity), std::runtime_error);
  c = cloud({{1, 2, 3, 0}, {4, 5, 6, 0}});
  c.row_step = 16;  // shorter than its two points
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity), std::runtime_error);
  c = cloud({{1, 2, 3, 0}});
  c.fields[2].offset = 100;  // z beyond the point
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity), std::runtime_error);
  c = cloud({{1, 2, 3, 0}});
  c.fields[3].offset = 14;  // label beyond the point: read only when labels are wanted
  EXPECT_NO_THROW(cloudToFixedFrame(c, kIdentity));
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity, {4}), std::runtime_error);
  c = cloud({{1, 2, 3, 0}});
  c.fields.pop_back(), c.fields.pop_back();  // no z (nor label)
  EXPECT_THROW(cloudToFixedFrame(c, kIdentity), std::runtime_error);
  EXPECT_TRUE(cloudToFixedFrame(cloud({}), kIdentity).points.empty());  // an empty scan is fine
}
