#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scoring_scenes.h"
#include "wildos_core/scoring/pinhole_camera.h"

using namespace wildos;

namespace {

Eigen::Matrix3d intrinsics(double f = 500, double cx = 479.5, double cy = 269.5) {
  Eigen::Matrix3d K;
  K << f, 0, cx, 0, f, cy, 0, 0, 1;
  return K;
}

// The optical frame of a camera at the origin looking along world +x (REP 103: z
// forward = world x, x right = world -y, y down = world -z).
Eigen::Isometry3d lookingAlongX(const Eigen::Vector3d& position = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = position;
  return T;
}

}  // namespace

TEST(PinholeCamera, ProjectsAPointAheadToThePixelTheIntrinsicsGive) {
  const PinholeCamera cam(intrinsics(), lookingAlongX({1, 2, 0.5}), 540, 960);
  // 10 m ahead, 1 m to the left, 0.5 m down: u = cx - f/10, v = cy + f * 0.05.
  const auto uv = cam.project({11, 3, 0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 479.5 - 50.0, 1e-9);
  EXPECT_NEAR(uv->y(), 269.5 + 25.0, 1e-9);
  const auto px = cam.projectToPixel({11, 3, 0});
  ASSERT_TRUE(px);
  EXPECT_EQ(px->col, 430);  // 429.5 rounds up: pixel c covers [c - 0.5, c + 0.5)
  EXPECT_EQ(px->row, 295);
}

TEST(PinholeCamera, RejectsPointsBehindOrBesideTheImage) {
  const PinholeCamera cam(intrinsics(), lookingAlongX(), 540, 960);
  EXPECT_FALSE(cam.project({-5, 0, 0}));          // behind
  EXPECT_FALSE(cam.project({0, 1, 0}));           // in the image plane (z = 0)
  EXPECT_FALSE(cam.projectToPixel({-5, 0, 0}));
  EXPECT_FALSE(cam.projectToPixel({1, 5, 0}));    // far to the left: u < -0.5
  EXPECT_FALSE(cam.projectToPixel({1, 0, -5}));   // far below
  // The last column ends at u = W - 0.5.
  const double f = 500;
  EXPECT_TRUE(cam.projectToPixel({f, -(959.4 - 479.5), 0}));
  EXPECT_FALSE(cam.projectToPixel({f, -(959.5 - 479.5), 0}));
}

TEST(PinholeCamera, PixelHeadingIsTheWorldYawOfItsRay) {
  const double yaw = 0.7;
  const PinholeCamera cam = scenes::forwardCamera(540, 960, {0, 0, 1}, yaw, 0.3);
  const Eigen::Vector2d centre = cam.pixelHeading(479.5, 269.5);
  EXPECT_NEAR(centre.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(centre.y(), centre.x()), yaw, 1e-9);
  // Pixels to the left of the centre look further left (larger yaw), whatever the row.
  const Eigen::Vector2d left = cam.pixelHeading(0, 500);
  EXPECT_GT(std::atan2(left.y(), left.x()), yaw + 0.5);
  // The heading of a pixel points at the ground point it sees.
  const Eigen::Vector3d g = scenes::groundPoint(cam, 100, 400);
  const Eigen::Vector2d to_g = (g - cam.position()).head<2>().normalized();
  EXPECT_NEAR(cam.pixelHeading(100, 400).dot(to_g), 1.0, 1e-9);
}

TEST(PinholeCamera, AVerticalRayHasNoHeading) {
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();  // optical z = world -z
  down.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  const PinholeCamera cam(intrinsics(), down, 540, 960);
  EXPECT_EQ(cam.pixelHeading(479.5, 269.5), Eigen::Vector2d::Zero());
}

TEST(PinholeCamera, RejectsBadIntrinsicsPosesAndSizes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PinholeCamera(intrinsics(), lookingAlongX(), 0, 960), std::invalid_argument);
  EXPECT_THROW(PinholeCamera(intrinsics(-1), lookingAlongX(), 540, 960), std::invalid_argument);
  EXPECT_THROW(PinholeCamera(intrinsics(500, nan), lookingAlongX(), 540, 960),
               std::invalid_argument);
  Eigen::Matrix3d K = intrinsics();
  K(2, 0) = 0.1;
  EXPECT_THROW(PinholeCamera(K, lookingAlongX(), 540, 960), std::invalid_argument);
  EXPECT_THROW(PinholeCamera(intrinsics(), lookingAlongX({nan, 0, 0}), 540, 960),
               std::invalid_argument);
  Eigen::Isometry3d scaled = lookingAlongX();
  scaled.linear() *= 2.0;
  EXPECT_THROW(PinholeCamera(intrinsics(), scaled, 540, 960), std::invalid_argument);
  Eigen::Isometry3d mirrored = lookingAlongX();
  mirrored.linear().col(0) *= -1.0;
  EXPECT_THROW(PinholeCamera(intrinsics(), mirrored, 540, 960), std::invalid_argument);
}
