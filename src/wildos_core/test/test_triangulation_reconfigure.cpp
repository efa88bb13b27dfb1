// The triangulation's live tuning: the estimator and when a goal is published and
// confirmed, validated by the core's parameter checks; the stored views survive it.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/goal_triangulator.h"
#include "wildos_core/triangulation/triangulation_reconfigure.h"

namespace wildos {
namespace {

std::string refusal(const TriangulationTuning& t) {
  try {
    tunedTriangulationParams(GoalTriangulatorParams(), EstimateConfirmationParams(), t);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TriangulationReconfigure, TuningOfTheParamsRoundTrips) {
  const TriangulationTuning t = triangulationTuning(GoalTriangulatorParams(), EstimateConfirmationParams(), 3, true);
  EXPECT_EQ(t.estimator, "robust");
  EXPECT_EQ(t.confirm_misses, 4);
  const TunedTriangulationParams out =
      tunedTriangulationParams(GoalTriangulatorParams(), EstimateConfirmationParams(), t);
  EXPECT_TRUE(changes(t, triangulationTuning(out.triangulator, out.confirmation, 3, true)).empty());
}

TEST(TriangulationReconfigure, ReplacesTheTunedFieldsAndKeepsTheRest) {
  GoalTriangulatorParams p;
  p.N_p = 200;
  EstimateConfirmationParams c;
  c.footprint_radius = 0.7;
  TriangulationTuning t = triangulationTuning(p, c, 3, true);
  t.estimator = "paper";
  t.confirm_misses = 6;
  t.confirm_range = 12.0;
  const TunedTriangulationParams out = tunedTriangulationParams(p, c, t);
  EXPECT_EQ(out.triangulator.estimator, TriangulationEstimator::kRayWeightedMean);
  EXPECT_EQ(out.triangulator.N_p, 200u);
  EXPECT_EQ(out.confirmation.confirm_misses, 6u);
  EXPECT_EQ(out.confirmation.confirm_range, 12.0);
  EXPECT_EQ(out.confirmation.footprint_radius, 0.7);
  EXPECT_EQ(changes(triangulationTuning(p, c, 3, true), t).str(),
            "estimator 'robust' -> 'paper', confirm_misses 4 -> 6, confirm_range 8 -> 12");
}

TEST(TriangulationReconfigure, RefusesWithTheReason) {
  TriangulationTuning t;
  t.estimator = "median";
  EXPECT_NE(refusal(t).find("median"), std::string::npos) << refusal(t);
  t = TriangulationTuning();
  t.min_inlier_views = 0;
  EXPECT_NE(refusal(t).find("min_inlier_views"), std::string::npos);
  t = TriangulationTuning();
  t.confirm_min_range = 9.0;  // beyond confirm_range 8
  EXPECT_NE(refusal(t).find("confirm_min_range < confirm_range"), std::string::npos) << refusal(t);
  t = TriangulationTuning();
  t.confirm_misses = -1;
  EXPECT_NE(refusal(t).find("confirm_misses"), std::string::npos);
  t = TriangulationTuning();
  t.outlier_angle = 0.0;
  EXPECT_NE(refusal(t).find("outlier_angle"), std::string::npos) << refusal(t);
}

TEST(TriangulationReconfigure, ConfirmationOffIgnoresItsRanges) {
  TriangulationTuning t;
  t.confirm_misses = 0;
  t.confirm_min_range = 9.0;  // would be refused with the confirmation on
  EXPECT_EQ(refusal(t), "");
}

TEST(TriangulationReconfigure, AnEstimatorChangedLiveReestimatesFromTheKeptViews) {
  std::mt19937 rng(3);
  const testing::Scenario sc = testing::makeScenario(testing::ScenarioParams(), rng);
  GoalTriangulator robust;
  GoalTriangulatorParams paper_params;
  paper_params.estimator = TriangulationEstimator::kRayWeightedMean;
  GoalTriangulator paper(paper_params);
  for (const auto& v : sc.views) {
    robust.addView(v.K, v.T_world_optical, v.mask, v.stamp);
    paper.addView(v.K, v.T_world_optical, v.mask, v.stamp);
  }
  ASSERT_EQ(robust.activeEstimator(), TriangulationEstimator::kRobustRayIntersection);
  TriangulationTuning t = triangulationTuning(robust.params(), EstimateConfirmationParams(), 3, true);
  t.estimator = "paper";
  robust.setParams(tunedTriangulationParams(robust.params(), EstimateConfirmationParams(), t).triangulator);
  EXPECT_EQ(robust.numViews(), sc.views.size());
  EXPECT_EQ(robust.activeEstimator(), TriangulationEstimator::kRayWeightedMean);
  EXPECT_LT((*robust.estimate() - *paper.estimate()).norm(), 1e-9);  // as if launched with it
}

}  // namespace
}  // namespace wildos
