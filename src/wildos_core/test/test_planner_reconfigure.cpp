// The planner's live tuning: new ScoredGraphPlannerParams from the old plus the tuned
// fields, refused with the planner's own reason when a value is out of its domain.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wildos_core/planning/planner_reconfigure.h"

namespace wildos {
namespace {

ScoredGraphPlannerParams shipped() {  // as config/scored_graph.yaml, untuned fields set apart
  ScoredGraphPlannerParams p;
  p.alpha = 20.0;
  p.commitment.enabled = true;
  p.commitment.radius = 10.0;
  p.commitment.grace_plans = 8;
  p.score_horizon = 10.0;
  p.distance_weight = 2.0;
  p.n_bins = 16;
  return p;
}

std::string refusal(const ScoredGraphPlannerParams& p, const PlannerTuning& t) {
  try {
    tunedPlannerParams(p, t);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerReconfigure, TuningOfTheParamsRoundTrips) {
  const ScoredGraphPlannerParams p = shipped();
  const PlannerTuning t = plannerTuning(p, 20.0, 5.0);
  EXPECT_EQ(t.alpha, 20.0);
  EXPECT_TRUE(t.commitment);
  EXPECT_EQ(t.progress_timeout, 20.0);
  EXPECT_EQ(t.blacklist_radius, 5.0);
  const ScoredGraphPlannerParams q = tunedPlannerParams(p, t);
  EXPECT_TRUE(changes(t, plannerTuning(q, 20.0, 5.0)).empty());
}

TEST(PlannerReconfigure, ReplacesTheTunedFieldsAndKeepsTheRest) {
  const ScoredGraphPlannerParams p = shipped();
  PlannerTuning t = plannerTuning(p, 20.0, 5.0);
  t.alpha = 10.0;
  t.epsilon = 0.01;
  t.commitment = false;
  t.commitment_cost_ratio = 1.5;
  t.d_local = 3.0;
  const ScoredGraphPlannerParams q = tunedPlannerParams(p, t);
  EXPECT_EQ(q.alpha, 10.0);
  EXPECT_EQ(q.epsilon, 0.01);
  EXPECT_FALSE(q.commitment.enabled);
  EXPECT_EQ(q.commitment.cost_ratio, 1.5);
  EXPECT_EQ(q.d_local, 3.0);
  // What a user does not tune stays as launched.
  EXPECT_EQ(q.commitment.radius, 10.0);
  EXPECT_EQ(q.commitment.grace_plans, 8);
  EXPECT_EQ(q.score_horizon, 10.0);
  EXPECT_EQ(q.distance_weight, 2.0);
  // ... and the planner made from them plans with the new z(s) = 1 - alpha ln(s + eps).
  const ScoredGraphPlanner planner(q);
  EXPECT_NEAR(planner.z(0.5), 1.0 - 10.0 * std::log(0.51), 1e-12);
}

TEST(PlannerReconfigure, RefusesWhatThePlannerRefusesWithItsReason) {
  const ScoredGraphPlannerParams p = shipped();
  PlannerTuning t = plannerTuning(p, 20.0, 5.0);
  t.alpha = -1.0;
  EXPECT_NE(refusal(p, t).find("alpha must be > 0"), std::string::npos) << refusal(p, t);
  t.alpha = 0.0;
  EXPECT_NE(refusal(p, t).find("alpha"), std::string::npos);
  t = plannerTuning(p, 20.0, 5.0);
  t.epsilon = -0.001;
  EXPECT_NE(refusal(p, t).find("epsilon must be >= 0"), std::string::npos);
  t = plannerTuning(p, 20.0, 5.0);
  t.commitment_cost_ratio = 0.9;
  EXPECT_NE(refusal(p, t).find("cost_ratio"), std::string::npos) << refusal(p, t);
  t = plannerTuning(p, 20.0, 5.0);
  t.d_local = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(p, t).find("d_local"), std::string::npos);
}

TEST(PlannerReconfigure, ValidatesTheBlacklisting) {
  PlannerTuning t;
  EXPECT_NO_THROW(validateBlacklistTuning(t));
  t.progress_timeout = 0.0;
  EXPECT_THROW(validateBlacklistTuning(t), std::invalid_argument);
  t = PlannerTuning();
  t.blacklist_radius = -1.0;
  EXPECT_THROW(validateBlacklistTuning(t), std::invalid_argument);
  t.blacklist_radius = 0.0;  // the failed node alone
  EXPECT_NO_THROW(validateBlacklistTuning(t));
}

TEST(PlannerReconfigure, TellsThePluginsFieldsFromTheNodeletsAndLogsEachChange) {
  PlannerTuning a, b;
  b.progress_timeout = 30.0;
  EXPECT_FALSE(plannerFieldsDiffer(a, b));  // the blacklisting is the nodelet's
  b.d_local = 4.0;
  EXPECT_TRUE(plannerFieldsDiffer(a, b));
  EXPECT_EQ(changes(a, b).str(), "d_local 5 -> 4, progress_timeout 20 -> 30");
}

}  // namespace
}  // namespace wildos
