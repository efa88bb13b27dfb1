// Message -> core conversions: mask pixels from a mono8 image, camera poses, the
// masked views of a VisionMaps message, LiDAR clouds; and their bad input.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "wildos_triangulation/cloud_conversion.h"
#include "wildos_triangulation/view_conversion.h"

using namespace wildos_triangulation;

namespace {

sensor_msgs::Image mono8(uint32_t w, uint32_t h, uint32_t padding = 0) {
  sensor_msgs::Image img;
  img.width = w;
  img.height = h;
  img.encoding = "mono8";
  img.step = w + padding;
  img.data.assign(static_cast<size_t>(img.step) * h, 0);
  return img;
}

void set(sensor_msgs::Image& img, uint32_t u, uint32_t v, uint8_t value) { img.data[v * img.step + u] = value; }

// Optical frame looking along world +x from 0.7 m: x_opt = -y, y_opt = -z, z_opt = x.
geometry_msgs::Pose lookingEast() {
  geometry_msgs::Pose p;
  p.position.z = 0.7;
  p.orientation.x = -0.5;
  p.orientation.y = 0.5;
  p.orientation.z = -0.5;
  p.orientation.w = 0.5;
  return p;
}

wildos_msgs::CameraVisionMaps camera(uint32_t w = 64, uint32_t h = 48) {
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header.frame_id = "camera_front_optical";
  c.camera_info.width = w;
  c.camera_info.height = h;
  c.camera_info.K = {50, 0, 31.5, 0, 50, 23.5, 0, 0, 1};
  c.camera_pose = lookingEast();
  c.object_mask = mono8(w, h);
  set(c.object_mask, 31, 23, 255);
  set(c.object_mask, 32, 24, 255);
  return c;
}

}  // namespace

TEST(MaskPixels, AreTheColumnsAndRowsAtOrAboveTheThreshold) {
  sensor_msgs::Image img = mono8(5, 4, 3);  // padded rows
  set(img, 0, 0, 255);
  set(img, 4, 3, 200);
  set(img, 2, 1, 127);  // below the threshold
  std::string why;
  const auto pixels = maskPixels(img, 5, 4, 128, why);
  ASSERT_TRUE(pixels.has_value()) << why;
  ASSERT_EQ(pixels->size(), 2u);
  EXPECT_EQ((*pixels)[0], Eigen::Vector2f(0.0f, 0.0f));
  EXPECT_EQ((*pixels)[1], Eigen::Vector2f(4.0f, 3.0f));  // u = column, v = row
  img.encoding = "8UC1";
  EXPECT_TRUE(maskPixels(img, 5, 4, 128, why).has_value());
}

TEST(MaskPixels, RefusesAWrongEncodingSizeOrTruncatedData) {
  std::string why;
  sensor_msgs::Image img = mono8(5, 4);
  img.encoding = "rgb8";
  EXPECT_FALSE(maskPixels(img, 5, 4, 128, why).has_value());
  EXPECT_NE(why.find("encoding 'rgb8'"), std::string::npos) << why;
  img = mono8(5, 4);
  EXPECT_FALSE(maskPixels(img, 6, 4, 128, why).has_value());
  EXPECT_NE(why.find("5x4"), std::string::npos) << why;
  img.data.resize(7);
  EXPECT_FALSE(maskPixels(img, 5, 4, 128, why).has_value());
  img = mono8(5, 4);
  img.step = 2;  // shorter than a row
  EXPECT_FALSE(maskPixels(img, 5, 4, 128, why).has_value());
}

TEST(CameraPose, BecomesTheOpticalFrameInTheWorld) {
  std::string why;
  const auto T = toIsometry(lookingEast(), why);
  ASSERT_TRUE(T.has_value()) << why;
  // The optical z axis looks east, y down; the centre is 0.7 m up.
  EXPECT_TRUE((T->linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE((T->linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  EXPECT_TRUE(T->translation().isApprox(Eigen::Vector3d(0, 0, 0.7)));
  geometry_msgs::Pose p = lookingEast();
  p.orientation.w *= 1.0004;  // nearly unit: normalised
  const auto U = toIsometry(p, why);
  ASSERT_TRUE(U.has_value());
  EXPECT_NEAR((U->linear().transpose() * U->linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(CameraPose, RefusesNaNAndNonUnitQuaternions) {
  std::string why;
  geometry_msgs::Pose p = lookingEast();
  p.position.x = NAN;
  EXPECT_FALSE(toIsometry(p, why).has_value());
  EXPECT_NE(why.find("not finite"), std::string::npos);
  p = lookingEast();
  p.orientation.w = INFINITY;
  EXPECT_FALSE(toIsometry(p, why).has_value());
  p = lookingEast();
  p.orientation.w = 3.0;
  EXPECT_FALSE(toIsometry(p, why).has_value());
  EXPECT_NE(why.find("unit length"), std::string::npos);
  EXPECT_FALSE(toIsometry(geometry_msgs::Pose(), why).has_value());  // all-zero quaternion
}

namespace {

// Three cameras: one sees the object, one has no mask (no query), one an empty mask.
wildos_msgs::VisionMaps seenUnqueriedAndUnseen() {
  wildos_msgs::VisionMaps msg;
  msg.cameras.push_back(camera());
  msg.cameras.push_back(camera());
  msg.cameras.back().object_mask = sensor_msgs::Image();
  msg.cameras.push_back(camera());
  msg.cameras.back().object_mask = mono8(64, 48);
  return msg;
}

}  // namespace

TEST(MaskedViews, KeepCamerasThatSeeTheObjectAndSkipOthersQuietly) {
  const wildos_msgs::VisionMaps msg = seenUnqueriedAndUnseen();
  std::vector<std::string> errors;
  const auto views = maskedViews(msg, 128, errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].name, "camera_front_optical");
  EXPECT_EQ(views[0].pixels.size(), 2u);
  EXPECT_DOUBLE_EQ(views[0].K(0, 2), 31.5);
  EXPECT_DOUBLE_EQ(views[0].K(2, 2), 1.0);
  EXPECT_TRUE(views[0].T_world_optical.translation().isApprox(Eigen::Vector3d(0, 0, 0.7)));
}

// The estimate's confirmation needs the cameras that do not see the object too.
TEST(CameraViews, KeepCamerasWithAnEmptyMaskButNotThoseWithoutAMask) {
  const wildos_msgs::VisionMaps msg = seenUnqueriedAndUnseen();
  std::vector<std::string> errors;
  const auto views = cameraViews(msg, 128, errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].pixels.size(), 2u);
  EXPECT_TRUE(views[1].pixels.empty());
  EXPECT_EQ(views[1].width, 64u);
  EXPECT_EQ(views[1].height, 48u);
  EXPECT_TRUE(views[1].T_world_optical.translation().isApprox(Eigen::Vector3d(0, 0, 0.7)));
}

TEST(MaskedViews, RefuseBadCamerasOneByOneWithAReason) {
  wildos_msgs::VisionMaps msg;
  msg.cameras.push_back(camera());
  msg.cameras.push_back(camera());
  msg.cameras.back().object_mask.encoding = "32FC1";
  msg.cameras.push_back(camera());
  msg.cameras.back().camera_pose.position.y = NAN;
  msg.cameras.push_back(camera());
  msg.cameras.back().camera_info.K[0] = NAN;
  msg.cameras.push_back(camera());
  msg.cameras.back().camera_info.K[4] = -50.0;  // fy <= 0
  msg.cameras.push_back(camera(32, 24));
  msg.cameras.back().object_mask = camera().object_mask;  // not the camera's size
  std::vector<std::string> errors;
  const auto views = maskedViews(msg, 128, errors);
  EXPECT_EQ(views.size(), 1u);
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_NE(errors[0].find("encoding '32FC1'"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("camera_front_optical"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("not finite"), std::string::npos) << errors[1];
  EXPECT_NE(errors[4].find("64x48"), std::string::npos) << errors[4];
}

namespace {

sensor_msgs::PointCloud2 cloud(const std::vector<Eigen::Vector3f>& points) {
  sensor_msgs::PointCloud2 c;
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                         sensor_msgs::PointField::FLOAT32, "z", 1, sensor_msgs::PointField::FLOAT32,
                         "label", 1, sensor_msgs::PointField::FLOAT32);
  m.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (const auto& p : points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  return c;
}

}  // namespace

TEST(CloudPoints, AreTheFinitePointsInTheFixedFrame) {
  const sensor_msgs::PointCloud2 c = cloud({{1, 2, 3}, {NAN, 0, 0}, {0, 0, 1}});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(10, 0, 0.6);
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::string why;
  const auto points = cloudPoints(c, T, why);
  ASSERT_TRUE(points.has_value()) << why;
  ASSERT_EQ(points->size(), 2u);
  EXPECT_TRUE((*points)[0].isApprox(Eigen::Vector3f(8, 1, 3.6), 1e-5f));
  EXPECT_TRUE((*points)[1].isApprox(Eigen::Vector3f(10, 0, 1.6), 1e-5f));
}

TEST(CloudPoints, RefusesMissingFieldsWrongTypesAndTruncatedData) {
  std::string why;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  sensor_msgs::PointCloud2 c = cloud({{1, 2, 3}});
  c.fields.erase(c.fields.begin() + 2);  // no z
  EXPECT_FALSE(cloudPoints(c, I, why).has_value());
  EXPECT_NE(why.find("x, y and z"), std::string::npos) << why;
  c = cloud({{1, 2, 3}});
  c.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  EXPECT_FALSE(cloudPoints(c, I, why).has_value());
  c = cloud({{1, 2, 3}, {4, 5, 6}});
  c.data.resize(10);
  EXPECT_FALSE(cloudPoints(c, I, why).has_value());
  c = cloud({{1, 2, 3}});
  c.point_step = 4;  // z beyond the point
  EXPECT_FALSE(cloudPoints(c, I, why).has_value());
  EXPECT_TRUE(cloudPoints(sensor_msgs::PointCloud2(), I, why) == std::nullopt);
  c = cloud({});
  const auto none = cloudPoints(c, I, why);
  ASSERT_TRUE(none.has_value()) << why;  // an empty scan is fine
  EXPECT_TRUE(none->empty());
}
