#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/reference_goal_triangulator.h"

using namespace wildos;
using namespace wildos::testing;

// Algorithm 7 by hand on two views of two particles each.
TEST(ReferenceGoalTriangulator, WeightsAreTheSumOverViewsOfInverseRayDistances) {
  GoalTriangulatorParams p;
  p.N_p = 2;
  p.estimator = TriangulationEstimator::kRayWeightedMean;
  ReferenceGoalTriangulator t(p);
  const ScenarioCamera cam;
  const Eigen::Isometry3d a = levelCamera({0, 0, 1}, M_PI / 2), b = levelCamera({10, 0, 1}, M_PI / 2);
  ASSERT_TRUE(t.addView(cam.K(), a, {{100.f, 100.f}, {120.f, 140.f}}, 0.0));
  ASSERT_TRUE(t.addView(cam.K(), b, {{300.f, 200.f}}, 1.0));
  ASSERT_EQ(t.particles().size(), 4u);
  const std::vector<CentroidRay> rays = {centroidRay(cam.K(), a, {{100.f, 100.f}, {120.f, 140.f}}),
                                         centroidRay(cam.K(), b, {{300.f, 200.f}})};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (size_t k = 0; k < 4; ++k) {
    const Eigen::Vector3d& q = t.particles()[k];
    double w = 0.0;
    for (const CentroidRay& r : rays) {
      const Eigen::Vector3d v = q - r.origin;
      const double along = v.dot(r.direction);
      const double d = along > 0 ? (v - along * r.direction).norm() : v.norm();
      w += 1.0 / (d + 1e-3);
    }
    EXPECT_NEAR(t.weights()[k], w, 1e-9 * w);  // this form cancels near a ray
    sum += w * q;
    total += w;
  }
  EXPECT_LT((*t.estimate() - sum / total).norm(), 1e-9);
}

TEST(ReferenceGoalTriangulator, ViewRulesMatchThePaper) {
  GoalTriangulatorParams p;
  p.N_p = 3;
  p.max_views = 2;
  ReferenceGoalTriangulator t(p);
  const ScenarioCamera cam;
  const MaskPixels mask = {{10.f, 10.f}};
  EXPECT_FALSE(t.addView(cam.K(), levelCamera({0, 0, 1}, 0), {}, 0.0));
  EXPECT_TRUE(t.addView(cam.K(), levelCamera({0, 0, 1}, 0), mask, 0.0));
  EXPECT_FALSE(t.addView(cam.K(), levelCamera({1, 0, 1}, 0), mask, 1.0));  // moved exactly 1 m
  EXPECT_TRUE(t.addView(cam.K(), levelCamera({2, 0, 1}, 0), mask, 2.0));
  EXPECT_TRUE(t.addView(cam.K(), levelCamera({4, 0, 1}, 0), mask, 3.0));
  EXPECT_EQ(t.numViews(), 2u);
  EXPECT_EQ(t.particles().size(), 6u);
}
