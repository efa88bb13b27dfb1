#include <cmath>

#include <gtest/gtest.h>

#include "wildos_sim/mission/mission_metrics.h"

using namespace wildos_sim;

TEST(MissionMetrics, SplIsOneOnTheShortestPathAndFallsWithDetours) {
  EXPECT_DOUBLE_EQ(successWeightedPathLength(true, 100.0, 100.0), 1.0);
  EXPECT_DOUBLE_EQ(successWeightedPathLength(true, 100.0, 200.0), 0.5);
  EXPECT_DOUBLE_EQ(successWeightedPathLength(false, 100.0, 100.0), 0.0);
  // Driving less than the shortest path (success radius) does not exceed 1.
  EXPECT_DOUBLE_EQ(successWeightedPathLength(true, 100.0, 99.0), 1.0);
}

TEST(MissionMetrics, ConfidenceIntervalUsesStudentT) {
  const auto ci = meanWithConfidence95({10.0, 12.0, 14.0});
  EXPECT_DOUBLE_EQ(ci.mean, 12.0);
  EXPECT_NEAR(ci.half_width, 4.303 * 2.0 / std::sqrt(3.0), 1e-9);  // sd = 2, dof = 2
  EXPECT_EQ(meanWithConfidence95({5.0}).half_width, 0.0);
  EXPECT_EQ(meanWithConfidence95({}).n, 0u);
}
