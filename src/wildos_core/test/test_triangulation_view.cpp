#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/triangulation_view.h"

using namespace wildos;
using namespace wildos::testing;

namespace {

const ScenarioCamera kCam;
const Eigen::Isometry3d kPose = levelCamera({10.0, -3.0, 1.2}, 0.7);

MaskPixels square(int u0, int v0, int n) {
  MaskPixels m;
  for (int v = v0; v < v0 + n; ++v)
    for (int u = u0; u < u0 + n; ++u) m.emplace_back(float(u), float(v));
  return m;
}

Eigen::Vector2d project(const Eigen::Vector3d& world) {
  const Eigen::Vector3d pc = kPose.inverse() * world;
  const Eigen::Vector3d uv = kCam.K() * (pc / pc.z());
  return uv.head<2>();
}

}  // namespace

TEST(TriangulationView, CentroidRayPassesThroughTheMaskCentroid) {
  const MaskPixels mask = square(100, 200, 11);  // centroid (105, 205)
  const CentroidRay ray = centroidRay(kCam.K(), kPose, mask);
  EXPECT_EQ(ray.origin, kPose.translation());
  EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-12);
  const Eigen::Vector2d uv = project(ray.origin + 37.0 * ray.direction);
  EXPECT_NEAR(uv.x(), 105.0, 1e-9);
  EXPECT_NEAR(uv.y(), 205.0, 1e-9);
}

// REP 103 optical frame: the principal point looks along the camera's yaw, level.
TEST(TriangulationView, PrincipalPointLooksForward) {
  const CentroidRay ray = centroidRay(kCam.K(), kPose, {Eigen::Vector2f(float(kCam.cx), float(kCam.cy))});
  EXPECT_NEAR(ray.direction.x(), std::cos(0.7), 1e-9);
  EXPECT_NEAR(ray.direction.y(), std::sin(0.7), 1e-9);
  EXPECT_NEAR(ray.direction.z(), 0.0, 1e-9);
  // A pixel below the centre (v larger) looks down.
  EXPECT_LT(centroidRay(kCam.K(), kPose, {Eigen::Vector2f(479.5f, 400.0f)}).direction.z(), 0.0);
}

TEST(TriangulationView, ParticlesProjectIntoTheMaskWithinTheDepthRange) {
  const MaskPixels mask = square(300, 100, 4);
  std::mt19937 rng(1);
  std::vector<Eigen::Vector3d> particles;
  projectParticles(kCam.K(), kPose, mask, 5000, 1.0, 100.0, rng, particles);
  ASSERT_EQ(particles.size(), 5000u);
  double mean_depth = 0.0;
  for (const Eigen::Vector3d& p : particles) {
    const double z = (kPose.inverse() * p).z();
    EXPECT_GE(z, 1.0);
    EXPECT_LE(z, 100.0);
    mean_depth += z / particles.size();
    const Eigen::Vector2d uv = project(p);
    EXPECT_NEAR(uv.x(), std::round(uv.x()), 1e-6);  // a pixel centre of the mask
    EXPECT_GE(uv.x(), 300 - 1e-6);
    EXPECT_LE(uv.x(), 303 + 1e-6);
    EXPECT_GE(uv.y(), 100 - 1e-6);
    EXPECT_LE(uv.y(), 103 + 1e-6);
  }
  EXPECT_NEAR(mean_depth, 50.5, 1.5);  // U[1, 100]
  // Same generator state, same particles.
  std::mt19937 again(1);
  std::vector<Eigen::Vector3d> twice;
  projectParticles(kCam.K(), kPose, mask, 5000, 1.0, 100.0, again, twice);
  EXPECT_EQ(particles, twice);
}

TEST(TriangulationView, DistanceToARayIsToTheCameraBehindIt) {
  const CentroidRay ray{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 0, 0)};
  EXPECT_NEAR(distanceToRay({11, 2, 7}, ray), 4.0, 1e-12);
  EXPECT_NEAR(distanceToRay({-2, 2, 7}, ray), 5.0, 1e-12);  // behind: to the centre
  EXPECT_NEAR(rayWeight({11, 2, 3}, ray, 1e-3), 1000.0, 1e-9);
}

TEST(TriangulationView, BadViewsAreRefusedWithAReason) {
  const MaskPixels mask = square(0, 0, 2);
  Eigen::Matrix3d K = kCam.K();
  EXPECT_NO_THROW(validateView(K, kPose, mask));
  EXPECT_THROW(validateView(Eigen::Matrix3d::Zero(), kPose, mask), std::invalid_argument);
  K(0, 0) = std::nan("");
  EXPECT_THROW(validateView(K, kPose, mask), std::invalid_argument);
  K = kCam.K();
  K(2, 2) = 2.0;
  EXPECT_THROW(validateView(K, kPose, mask), std::invalid_argument);
  Eigen::Isometry3d T = kPose;
  T.translation().z() = INFINITY;
  EXPECT_THROW(validateView(kCam.K(), T, mask), std::invalid_argument);
  T = kPose;
  T.linear().col(0) *= -1.0;  // a reflection
  EXPECT_THROW(validateView(kCam.K(), T, mask), std::invalid_argument);
  try {
    validateView(Eigen::Matrix3d::Zero(), kPose, mask);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fx > 0"), std::string::npos) << e.what();
  }
}
