// CameraRig: pinhole intrinsics, projection round trips, and the optical-frame
// axes of the three mounted cameras in the world.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wildos_sim/sensors/camera_rig.h"

namespace wildos_sim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

double deg(double d) { return d * M_PI / 180.0; }

TEST(PinholeCamera, IntrinsicsFromFieldOfView) {
  const PinholeCamera c = PinholeCamera::fromFov(960, 540, deg(70));
  EXPECT_NEAR(c.fx, 480.0 / std::tan(deg(35)), 1e-9);
  EXPECT_DOUBLE_EQ(c.fx, c.fy);
  EXPECT_DOUBLE_EQ(c.cx, 479.5);
  EXPECT_DOUBLE_EQ(c.cy, 269.5);
  EXPECT_NEAR(c.horizontalFov(), deg(70), 1e-12);
  EXPECT_NEAR(c.verticalFov(), 2 * std::atan(270.0 / c.fy), 1e-12);
  const auto k = c.K();
  EXPECT_DOUBLE_EQ(k[0], c.fx);
  EXPECT_DOUBLE_EQ(k[2], c.cx);
  EXPECT_DOUBLE_EQ(k[4], c.fy);
  EXPECT_DOUBLE_EQ(k[5], c.cy);
  EXPECT_DOUBLE_EQ(k[8], 1.0);
  EXPECT_DOUBLE_EQ(k[1] + k[3] + k[6] + k[7], 0.0);
  // The image edge (pixel -0.5) lies at half the field of view.
  EXPECT_NEAR(std::atan((-0.5 - c.cx) / c.fx), -deg(35), 1e-12);
}

TEST(PinholeCamera, ResizeKeepsFieldOfView) {
  const PinholeCamera c = PinholeCamera::fromFov(960, 540, deg(70));
  const PinholeCamera h = c.resized(480, 270);
  EXPECT_NEAR(h.horizontalFov(), c.horizontalFov(), 1e-12);
  EXPECT_NEAR(h.verticalFov(), c.verticalFov(), 1e-12);
  EXPECT_DOUBLE_EQ(h.cx, 239.5);
  EXPECT_DOUBLE_EQ(h.cy, 134.5);
  EXPECT_EQ(h.width, 480);
  EXPECT_EQ(h.height, 270);
}

TEST(PinholeCamera, ProjectionRoundTrip) {
  const PinholeCamera c = PinholeCamera::fromFov(960, 540, deg(70));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 959), v(0, 539), z(0.3, 80);
  for (int k = 0; k < 1000; ++k) {
    const Vector2d px(u(rng), v(rng));
    const double depth = z(rng);
    const Vector3d p = c.backProject(px, depth);
    EXPECT_NEAR(p.z(), depth, 1e-12);
    Vector2d back;
    ASSERT_TRUE(c.project(p, back));
    EXPECT_NEAR((back - px).norm(), 0.0, 1e-9);
    const Vector3d r = c.ray(px);
    EXPECT_NEAR(r.norm(), 1.0, 1e-12);
    EXPECT_NEAR((r * (p.norm()) - p).norm(), 0.0, 1e-9);
    EXPECT_TRUE(c.inImage(back));
  }
  Vector2d px;
  EXPECT_FALSE(c.project(Vector3d(0, 0, -1), px));
  EXPECT_FALSE(c.project(Vector3d(1, 0, 0), px));
  EXPECT_TRUE(c.project(Vector3d(0, 0, 5), px));
  EXPECT_NEAR((px - Vector2d(c.cx, c.cy)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(c.inImage(Vector2d(-0.6, 10)));
  EXPECT_FALSE(c.inImage(Vector2d(10, 539.5)));
}

TEST(CameraRig, DefaultMountsAndOpticalAxes) {
  const CameraRig rig;
  ASSERT_EQ(rig.size(), 3u);
  EXPECT_EQ(rig.mount(0).name, "left");
  EXPECT_EQ(rig.mount(1).name, "front");
  EXPECT_EQ(rig.mount(2).name, "right");
  EXPECT_EQ(rig.camera(1).width, 960);
  EXPECT_EQ(rig.camera(1).height, 540);

  // Front camera of a robot at the origin facing +x: optical z = +x (forward),
  // x = -y (right), y = -z (down); 0.3 m ahead and 0.7 m up.
  const Eigen::Isometry3d front = rig.opticalInWorld(1, wildos::Pose2D{});
  EXPECT_NEAR((front.linear().col(2) - Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((front.linear().col(0) - Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((front.linear().col(1) - Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((front.translation() - Vector3d(0.3, 0, 0.7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(front.linear().determinant(), 1.0, 1e-12);

  // Left and right look 60 deg to either side.
  const Eigen::Isometry3d left = rig.opticalInWorld(0, wildos::Pose2D{});
  const Eigen::Isometry3d right = rig.opticalInWorld(2, wildos::Pose2D{});
  EXPECT_NEAR((left.linear().col(2) - Vector3d(0.5, std::sqrt(0.75), 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((right.linear().col(2) - Vector3d(0.5, -std::sqrt(0.75), 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(left.translation().z(), 0.7, 1e-12);
  EXPECT_NEAR(left.translation().head<2>().norm(), 0.3, 1e-12);

  // The body (camera_link) frame is x forward, z up: REP 103.
  const Eigen::Isometry3d body = rig.bodyInBase(1);
  EXPECT_NEAR((body.linear().col(0) - Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((body.linear().col(2) - Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(CameraRig, WorldPointsProjectWhereExpected) {
  const CameraRig rig;
  wildos::Pose2D robot;
  robot.x = 10;
  robot.y = -4;
  robot.yaw = deg(90);  // facing +y
  const Eigen::Isometry3d front = rig.opticalInWorld(1, robot);
  const PinholeCamera& cam = rig.camera(1);
  EXPECT_NEAR((front.translation() - Vector3d(10, -3.7, 0.7)).norm(), 0.0, 1e-12);
  Vector2d px;
  // Straight ahead at camera height: the principal point.
  ASSERT_TRUE(cam.project(front.inverse() * Vector3d(10, 20, 0.7), px));
  EXPECT_NEAR((px - Vector2d(cam.cx, cam.cy)).norm(), 0.0, 1e-9);
  // To the robot's right (+x when facing +y) is to the image's right; below is lower.
  ASSERT_TRUE(cam.project(front.inverse() * Vector3d(12, 20, 0.0), px));
  EXPECT_GT(px.x(), cam.cx);
  EXPECT_GT(px.y(), cam.cy);
  // Behind the robot is not in front of the front camera.
  EXPECT_FALSE(cam.project(front.inverse() * Vector3d(10, -20, 0.7), px));
  // The left camera sees a point 60 deg to the left at its centre.
  const Eigen::Isometry3d left = rig.opticalInWorld(0, robot);
  const Vector3d ahead_left =
      left.translation() + 10 * Vector3d(std::cos(deg(150)), std::sin(deg(150)), 0);
  ASSERT_TRUE(rig.camera(0).project(left.inverse() * ahead_left, px));
  EXPECT_NEAR((px - Vector2d(cam.cx, cam.cy)).norm(), 0.0, 1e-9);
}

TEST(CameraRig, PitchTiltsDownAndConfigApplies) {
  CameraRigConfig config;
  config.pitch = deg(10);
  config.width = 480;
  config.height = 270;
  config.mount_height = 1.0;
  config.side_yaw = deg(45);
  const CameraRig rig(config);
  const Eigen::Isometry3d front = rig.opticalInWorld(1, wildos::Pose2D{});
  EXPECT_NEAR(front.linear().col(2).z(), -std::sin(deg(10)), 1e-12);
  EXPECT_NEAR(front.translation().z(), 1.0, 1e-12);
  EXPECT_EQ(rig.camera(0).width, 480);
  const Eigen::Isometry3d left = rig.opticalInWorld(0, wildos::Pose2D{});
  EXPECT_NEAR(std::atan2(left.linear().col(2).y(), left.linear().col(2).x()), deg(45), 1e-12);
  // The optical x axis stays level under pitch: no roll.
  EXPECT_NEAR(front.linear().col(0).z(), 0.0, 1e-12);
  const CameraRig small = CameraRig().resized(480, 270);
  EXPECT_EQ(small.camera(2).height, 270);
  EXPECT_NEAR(small.camera(2).horizontalFov(), deg(70), 1e-12);
}

}  // namespace
}  // namespace wildos_sim
