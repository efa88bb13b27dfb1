// The LiDAR consensus (one stray fix does not make a goal) and the views that
// support a triangulated goal.
#include <gtest/gtest.h>

#include "wildos_triangulation/lidar_fix_consensus.h"

using namespace wildos_triangulation;

TEST(LidarFixConsensus, NeedsMinFixesThatAgree) {
  LidarFixConsensus c;  // window 5, 3 fixes within 2 m
  c.add(Eigen::Vector3d(10, 0, 1));
  EXPECT_FALSE(c.consensus().has_value());  // a single fix, maybe a false mask
  c.add(Eigen::Vector3d(10.5, 0, 1));
  EXPECT_FALSE(c.consensus().has_value());
  c.add(Eigen::Vector3d(30, 5, 1));  // stray
  EXPECT_FALSE(c.consensus().has_value());
  c.add(Eigen::Vector3d(10, 0.6, 1));
  const auto p = c.consensus();
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->support, 3u);
  EXPECT_TRUE(p->point.isApprox(Eigen::Vector3d(10.5 / 3 + 20.0 / 3, 0.2, 1.0), 1e-9));
  EXPECT_GE(p->covariance(2, 2), 0.3 * 0.3 - 1e-12);  // the floor
  c.add(Eigen::Vector3d(NAN, 0, 0));                   // ignored
  EXPECT_EQ(c.size(), 4u);
  c.clear();
  EXPECT_FALSE(c.consensus().has_value());
}

TEST(LidarFixConsensus, ForgetsFixesOutsideTheWindow) {
  LidarConsensusParams params;
  params.window = 3;
  params.min_fixes = 2;
  LidarFixConsensus c(params);
  c.add(Eigen::Vector3d(0, 0, 0));
  c.add(Eigen::Vector3d(0.5, 0, 0));
  ASSERT_TRUE(c.consensus().has_value());
  c.add(Eigen::Vector3d(50, 0, 0));
  c.add(Eigen::Vector3d(50.5, 0, 0));  // the first two are older than the window ... one left
  const auto p = c.consensus();
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->point.x(), 50.25, 1e-9);  // the latest group wins the tie
}

namespace {

// A camera at (x, 0, 1) looking along +y (optical z = world y, x = world x, y = -world z).
Eigen::Isometry3d camera(double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = Eigen::Vector3d(x, 0, 1);
  return T;
}

// The pixels of a 5 x 5 block around the projection of p.
wildos::MaskPixels maskOf(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = K * (T.inverse() * p);
  const Eigen::Vector2d c = q.head<2>() / q.z();
  wildos::MaskPixels mask;
  for (int du = -2; du <= 2; ++du)
    for (int dv = -2; dv <= 2; ++dv)
      mask.emplace_back(static_cast<float>(std::round(c.x()) + du), static_cast<float>(std::round(c.y()) + dv));
  return mask;
}

}  // namespace

TEST(SupportingViews, AreTheRobustInliersOrEveryViewForThePaperEstimator) {
  Eigen::Matrix3d K;
  K << 200, 0, 160, 0, 200, 120, 0, 0, 1;
  const Eigen::Vector3d object(5, 60, 1.5);
  wildos::GoalTriangulatorParams robust;
  wildos::GoalTriangulator t(robust);
  wildos::GoalTriangulatorParams paper_params;
  paper_params.estimator = wildos::TriangulationEstimator::kRayWeightedMean;
  wildos::GoalTriangulator paper(paper_params);
  ASSERT_TRUE(t.addView(K, camera(0), maskOf(K, camera(0), object), 0.0));
  ASSERT_TRUE(paper.addView(K, camera(0), maskOf(K, camera(0), object), 0.0));
  EXPECT_EQ(supportingViews(t), 0u);  // one ray: the robust estimator has fallen back
  EXPECT_EQ(supportingViews(paper), 1u);
  // A false positive far off the object's bearing, then views along a 20 m baseline.
  ASSERT_TRUE(t.addView(K, camera(2), maskOf(K, camera(2), Eigen::Vector3d(-20, 30, 1)), 1.0));
  for (int i = 2; i <= 5; ++i) ASSERT_TRUE(t.addView(K, camera(4.0 * i), maskOf(K, camera(4.0 * i), object), i));
  EXPECT_EQ(t.numViews(), 6u);
  EXPECT_EQ(supportingViews(t), 5u);  // the false view is not an inlier
  EXPECT_LT((*t.estimate() - object).norm(), 6.0);
}
