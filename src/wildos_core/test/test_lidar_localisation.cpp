#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/lidar_localisation.h"

using namespace wildos;
using namespace wildos::testing;

namespace {

const ScenarioCamera kCam;
const Eigen::Isometry3d kPose = levelCamera({5.0, 5.0, 1.0}, 0.0);  // looking along +x

// Hidden from the camera (and a LiDAR beside it) by the box face at x = 25.
bool behindTheBox(const Eigen::Vector3f& p) {
  if (p.x() <= 25.0f) return false;
  const float s = 20.0f / (p.x() - 5.0f);  // where the line of sight crosses x = 25
  return std::abs(s * (p.y() - 5.0f)) < 1.0f && std::abs(s * (p.z() - 1.0f)) < 1.0f;
}

// A 2 m x 2 m box face 20 m ahead, a wall 40 m ahead behind it, and ground.
std::vector<Eigen::Vector3f> scan(std::mt19937& rng, int object_points, bool background = true) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), wide(-15.0f, 15.0f), ahead(2.0f, 45.0f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < object_points; ++i) pts.emplace_back(25.0f, 5.0f + u(rng), 1.0f + u(rng));
  for (int i = 0; background && i < 3000; ++i) {
    const Eigen::Vector3f wall(45.0f, 5.0f + wide(rng), 1.0f + 0.2f * wide(rng));
    const Eigen::Vector3f ground(5.0f + ahead(rng), 5.0f + wide(rng), 0.0f);
    if (!behindTheBox(wall)) pts.push_back(wall);
    if (!behindTheBox(ground)) pts.push_back(ground);
  }
  for (int i = 0; i < 500; ++i) pts.emplace_back(5.0f - ahead(rng), 5.0f + u(rng), 1.0f);  // behind the camera
  pts.emplace_back(NAN, NAN, NAN);
  return pts;
}

// The mask of the box face (a little larger, as a segmentation would be).
MaskPixels boxMask() {
  MaskPixels m;
  const double half = kCam.fx * 1.15 / 20.0;
  for (int v = int(kCam.cy - half); v <= int(kCam.cy + half); ++v)
    for (int u = int(kCam.cx - half); u <= int(kCam.cx + half); ++u) m.emplace_back(float(u), float(v));
  return m;
}

}  // namespace

TEST(LidarLocalisation, MedianDepthOfThePointsInTheMask) {
  std::mt19937 rng(1);
  const auto fix = localiseWithLidar(scan(rng, 400), kCam.K(), kPose, boxMask(), 150);
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->median_depth, 20.0, 1e-3);
  EXPECT_GE(fix->num_points, 400u);
  EXPECT_LT((fix->point - Eigen::Vector3d(25.0, 5.0, 1.0)).norm(), 0.2);
}

TEST(LidarLocalisation, TooFewPointsGiveNoFix) {
  std::mt19937 rng(2);
  const auto pts = scan(rng, 140, false);
  EXPECT_FALSE(localiseWithLidar(pts, kCam.K(), kPose, boxMask(), 150));
  EXPECT_TRUE(localiseWithLidar(pts, kCam.K(), kPose, boxMask(), 140));
  EXPECT_FALSE(localiseWithLidar(pts, kCam.K(), kPose, {}, 1));
}

TEST(LidarLocalisation, TheFixLiesOnTheCentroidRay) {
  std::mt19937 rng(3);
  MaskPixels mask = boxMask();
  for (Eigen::Vector2f& px : mask) px.x() += 3.0f;  // off-centre, still on the box
  const auto fix = localiseWithLidar(scan(rng, 400), kCam.K(), kPose, mask, 150);
  ASSERT_TRUE(fix);
  const CentroidRay ray = centroidRay(kCam.K(), kPose, mask);
  EXPECT_LT(distanceToRay(fix->point, ray), 1e-9);
  EXPECT_NEAR((kPose.inverse() * fix->point).z(), fix->median_depth, 1e-9);
}
