#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_core/triangulation/robust_ray_intersection.h"

using namespace wildos;

namespace {

CentroidRay rayAt(const Eigen::Vector3d& origin, const Eigen::Vector3d& target) {
  return {origin, (target - origin).normalized()};
}

std::vector<CentroidRay> fan(const Eigen::Vector3d& target, int n, double spacing) {
  std::vector<CentroidRay> rays;
  for (int i = 0; i < n; ++i) rays.push_back(rayAt({spacing * i, 0.0, 1.0}, target));
  return rays;
}

}  // namespace

TEST(RobustRayIntersection, ExactRaysMeetAtTheirPoint) {
  const Eigen::Vector3d target(20.0, 60.0, 2.0);
  const RayIntersection r = robustRayIntersection(fan(target, 6, 3.0), RayIntersectionParams());
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.point - target).norm(), 1e-6);
  EXPECT_EQ(r.inliers, 6u);
  EXPECT_NEAR(bearingError(rayAt({0, 0, 0}, target), target), 0.0, 1e-12);
}

// A ray that points elsewhere (beyond the cut-off) has no influence at all.
TEST(RobustRayIntersection, AnOutlierRayHasNoInfluence) {
  const Eigen::Vector3d target(-10.0, 70.0, 1.0);
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.004);
  std::vector<CentroidRay> rays = fan(target, 7, 2.0);
  for (CentroidRay& r : rays) r.direction = (r.direction + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))).normalized();
  const RayIntersection clean = robustRayIntersection(rays, RayIntersectionParams());
  rays.insert(rays.begin() + 3, rayAt({7.0, 1.0, 1.0}, {30.0, 40.0, 0.0}));  // a false positive
  const RayIntersection dirty = robustRayIntersection(rays, RayIntersectionParams());
  ASSERT_TRUE(clean.ok && dirty.ok);
  EXPECT_LT((dirty.point - clean.point).norm(), 1e-6);
  EXPECT_EQ(dirty.inliers, 7u);
  EXPECT_LT((clean.point - target).norm(), 0.1 * 70.0);
}

TEST(RobustRayIntersection, NeedsTwoRaysThatMeetInFront) {
  RayIntersectionParams p;
  EXPECT_FALSE(robustRayIntersection({}, p).ok);
  EXPECT_FALSE(robustRayIntersection({rayAt({0, 0, 0}, {0, 10, 0})}, p).ok);
  // Parallel rays never meet; diverging rays meet only behind the cameras.
  EXPECT_FALSE(robustRayIntersection({{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}}}, p).ok);
  EXPECT_FALSE(robustRayIntersection({rayAt({0, 0, 0}, {-1, 10, 0}), rayAt({1, 0, 0}, {2, 10, 0})}, p).ok);
}

// Nearly parallel rays leave the depth free: it stays within d_max of the cameras.
TEST(RobustRayIntersection, DepthOfANearParallelBundleIsBounded) {
  std::vector<CentroidRay> rays = {{{0, 0, 0}, Eigen::Vector3d(0, 1, 0)},
                                   {{1, 0, 0}, Eigen::Vector3d(-1e-4, 1, 0).normalized()}};
  const RayIntersection r = robustRayIntersection(rays, RayIntersectionParams());
  ASSERT_TRUE(r.ok);
  EXPECT_LE(r.point.y(), 100.0 + 1e-6);
  EXPECT_TRUE(r.covariance.allFinite());
}

// More pairs than max_hypotheses: sampled with the seed, so the answer repeats.
TEST(RobustRayIntersection, SampledHypothesesAreReproducible) {
  const Eigen::Vector3d target(5.0, 80.0, 1.0);
  std::vector<CentroidRay> rays = fan(target, 60, 0.5);
  RayIntersectionParams p;
  p.max_hypotheses = 20;
  const RayIntersection a = robustRayIntersection(rays, p), b = robustRayIntersection(rays, p);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.point, b.point);
  EXPECT_LT((a.point - target).norm(), 1e-4);
}
