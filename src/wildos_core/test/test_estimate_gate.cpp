#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "wildos_core/triangulation/estimate_gate.h"

using namespace wildos;

namespace {

constexpr double kDeg = M_PI / 180.0;

EstimateEvidence triangulated(const Eigen::Vector3d& p, size_t views, double parallax_deg, double sigma = 1.0) {
  EstimateEvidence e;
  e.position = p;
  e.support = views;
  e.parallax = parallax_deg * kDeg;
  e.sigma = sigma;
  e.range = 30.0;
  return e;
}

CentroidRay rayTo(const Eigen::Vector3d& origin, const Eigen::Vector3d& target) {
  return {origin, (target - origin).normalized()};
}

}  // namespace

TEST(EstimateGate, RefusesEstimatesUnderTheGroundInTheAirOrWithoutDepth) {
  EstimateGate gate;
  const double ground = 0.0;
  EXPECT_FALSE(gate.implausible(triangulated({30, 0, 0.7}, 4, 8.0), ground));
  // The two published in the missions: 1.2 m under the ground, 24.6 m in the air.
  const auto under = gate.implausible(triangulated({30, 0, -1.2}, 3, 8.0), ground);
  ASSERT_TRUE(under);
  EXPECT_NE(under->find("under the ground"), std::string::npos) << *under;
  EXPECT_TRUE(gate.implausible(triangulated({30, 0, 24.6}, 3, 8.0), ground));
  // Driving straight at it: 1 degree of parallax.
  const auto straight = gate.implausible(triangulated({30, 0, 0.7}, 6, 1.0), ground);
  ASSERT_TRUE(straight);
  EXPECT_NE(straight->find("no depth"), std::string::npos) << *straight;
  // A spread of 20 m at 30 m.
  EXPECT_TRUE(gate.implausible(triangulated({30, 0, 0.7}, 6, 8.0, 20.0), ground));
  // Relative to the ground under the robot, not to z = 0.
  EXPECT_FALSE(gate.implausible(triangulated({30, 0, 10.7}, 4, 8.0), 10.0));
  // A LiDAR fix needs no parallax, but a height.
  EstimateEvidence lidar = triangulated({5, 0, 0.5}, 3, 0.0);
  lidar.lidar = true;
  EXPECT_FALSE(gate.implausible(lidar, ground));
  lidar.position.z() = -2.0;
  EXPECT_TRUE(gate.implausible(lidar, ground));
  EXPECT_TRUE(gate.implausible(triangulated({NAN, 0, 0}, 4, 8.0), ground));
}

// A look-alike seen from 4 views 4 degrees apart, meeting 150 m off: every other test of
// the gate passes it, but no particle of Algorithm 6 lies beyond d_max (100 m).
TEST(EstimateGate, RefusesEstimatesBeyondTheParticlesDepth) {
  EstimateGate gate;
  EstimateEvidence far = triangulated({150, 0, 0.7}, 4, 4.0, 20.0);
  far.range = 150.0;
  const auto why = gate.implausible(far, 0.0);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("beyond d_max"), std::string::npos) << *why;
  far.range = 95.0;
  EXPECT_FALSE(gate.implausible(far, 0.0));
  // A LiDAR fix is near by construction; the range test is for triangulated depth.
  far.range = 150.0;
  far.lidar = true;
  EXPECT_FALSE(gate.implausible(far, 0.0));
}

TEST(EstimateGate, SwitchesGoalOnlyOnEvidenceBeyondTheMargin) {
  EstimateGate gate;
  std::string why;
  const EstimateEvidence current = triangulated({60, 10, 0.7}, 8, 12.0);
  EXPECT_TRUE(gate.replaces(current, std::nullopt, why));
  // The same goal, moved 3 m: an update.
  EXPECT_TRUE(gate.replaces(triangulated({62, 12, 0.7}, 3, 4.0), current, why));
  EXPECT_NE(why.find("same goal"), std::string::npos) << why;
  // A mask on something else behind the robot, from few views: refused.
  EXPECT_FALSE(gate.replaces(triangulated({-50, 0, 0.7}, 3, 5.0), current, why));
  EXPECT_NE(why.find("does not beat"), std::string::npos) << why;
  // Far more evidence elsewhere: taken.
  EXPECT_TRUE(gate.replaces(triangulated({-50, 0, 0.7}, 20, 15.0), current, why));
  // LiDAR fixes outweigh a triangulation of as many views.
  EstimateEvidence lidar = triangulated({20, -20, 0.5}, 6, 0.0);
  lidar.lidar = true;
  EXPECT_GT(gate.evidence(lidar), gate.evidence(triangulated({20, -20, 0.5}, 6, 12.0)));
}

TEST(EstimateGate, AFirstEstimateFarFromG0NeedsMoreEvidence) {
  EstimateGate gate;
  std::string why;
  const Eigen::Vector2d g0(-5.0, 108.0);
  // The look-alike of fence_corridor: 57 m from g0, 4 views at 50 m: g0 holds.
  EstimateEvidence lookalike = triangulated({23.6, 58.6, 0.7}, 4, 14.7, 2.2);
  lookalike.range = 50.0;
  EXPECT_FALSE(gate.replaces(lookalike, std::nullopt, why, g0));
  EXPECT_NE(why.find("g0 holds"), std::string::npos) << why;
  EXPECT_TRUE(gate.replaces(lookalike, std::nullopt, why));  // without g0: taken
  // Near g0 any plausible estimate is taken; far from it, enough evidence is.
  EXPECT_TRUE(gate.replaces(triangulated({0.0, 95.0, 0.7}, 3, 8.0), std::nullopt, why, g0));
  EXPECT_TRUE(gate.replaces(triangulated({23.6, 58.6, 0.7}, 12, 14.7), std::nullopt, why, g0));
}

TEST(EstimateGate, ParallaxOfTheInlierViews) {
  const Eigen::Vector3d object(20, 0, 0.5);
  // Two cameras 20 m from it, seen 90 degrees apart; a third ray misses it (an outlier).
  const std::vector<CentroidRay> rays = {rayTo({0, 0, 0.5}, object), rayTo({20, -20, 0.5}, object),
                                         rayTo({10, -20, 0.5}, {40, 40, 0.5})};
  EXPECT_NEAR(inlierParallax(rays, object, 0.05), 90.0 * kDeg, 1e-9);
  // Straight at it: no parallax.
  EXPECT_NEAR(inlierParallax({rayTo({0, 0, 0.5}, object), rayTo({5, 0, 0.5}, object)}, object, 0.05), 0.0, 1e-6);
  EXPECT_EQ(inlierParallax({}, object, 0.05), 0.0);
}

TEST(EstimateGate, RefusesParametersOutsideTheirDomain) {
  EstimateGateParams p;
  p.switch_margin = 0.5;
  EXPECT_THROW(EstimateGate{p}, std::invalid_argument);
  p = {};
  p.min_height = 6.0;
  EXPECT_THROW(EstimateGate{p}, std::invalid_argument);
  p = {};
  p.max_range = 0.0;
  EXPECT_THROW(EstimateGate{p}, std::invalid_argument);
}
