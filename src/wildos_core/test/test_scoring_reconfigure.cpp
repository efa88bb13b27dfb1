// The scoring's live tuning: new ScoringParams and FrontierScoreMemoryParams from the old
// plus tau_trav, tau_front, d_score_max, s_def; refused with the reason when out of domain.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "wildos_core/scoring/scoring_reconfigure.h"

namespace wildos {
namespace {

std::string refusal(const ScoringParams& s, const FrontierScoreMemoryParams& m, const ScoringTuning& t) {
  try {
    tunedScoringParams(s, m, t);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScoringReconfigure, ReplacesTheTunedFieldsAndKeepsTheRest) {
  ScoringParams s;
  s.downscale = 0.25;
  s.footprint_radius = 3.0;
  FrontierScoreMemoryParams m;
  m.inherit_radius = 5.0;
  ScoringTuning t = scoringTuning(s, m);
  EXPECT_FLOAT_EQ(static_cast<float>(t.tau_trav), 0.9f);
  t.tau_trav = 0.8;
  t.tau_front = 0.5;
  t.d_score_max = 12.0;
  t.s_def = 0.2;
  const TunedScoringParams out = tunedScoringParams(s, m, t);
  EXPECT_FLOAT_EQ(out.scoring.tau_trav, 0.8f);
  EXPECT_FLOAT_EQ(out.scoring.tau_front, 0.5f);
  EXPECT_EQ(out.scoring.d_score_max, 12.0);
  EXPECT_FLOAT_EQ(out.memory.s_def, 0.2f);
  EXPECT_EQ(out.scoring.downscale, 0.25);
  EXPECT_EQ(out.scoring.footprint_radius, 3.0);
  EXPECT_EQ(out.memory.inherit_radius, 5.0);
  EXPECT_EQ(changes(scoringTuning(s, m), t).str(),
            "tau_trav 0.9 -> 0.8, tau_front 0.6 -> 0.5, d_score_max 9 -> 12, s_def 0.3 -> 0.2");
}

TEST(ScoringReconfigure, AValueReadAsAFloatIsNoChange) {
  ScoringParams s;  // tau_trav 0.9f
  FrontierScoreMemoryParams m;
  ScoringTuning t = scoringTuning(s, m);
  t.tau_trav = 0.9;  // the double a user typed
  EXPECT_TRUE(changes(scoringTuning(s, m), t).empty());
}

TEST(ScoringReconfigure, RefusesOutOfDomainValuesWithTheReason) {
  const ScoringParams s;
  const FrontierScoreMemoryParams m;
  ScoringTuning t = scoringTuning(s, m);
  t.tau_trav = 1.0;
  EXPECT_NE(refusal(s, m, t).find("tau_trav must be in [0, 1)"), std::string::npos) << refusal(s, m, t);
  t = scoringTuning(s, m);
  t.tau_front = -0.1;
  EXPECT_NE(refusal(s, m, t).find("tau_front"), std::string::npos);
  t = scoringTuning(s, m);
  t.d_score_max = 0.0;
  EXPECT_NE(refusal(s, m, t).find("d_score_max must be > 0"), std::string::npos);
  t = scoringTuning(s, m);
  t.s_def = 1.5;
  EXPECT_NE(refusal(s, m, t).find("s_def must be in [0, 1]"), std::string::npos);
}

TEST(ScoringReconfigure, ANewSDefReachesTheNodesStillAtTheDefault) {
  FrontierScoreMemoryParams m;
  m.s_def_sigma_deg = 0.0;  // flat default
  FrontierScoreMemory memory(m);
  const FrontierNode seen{1, Eigen::Vector3d(2, 0, 0), Eigen::Vector2d::Zero()};
  const FrontierNode unseen{2, Eigen::Vector3d(0, 5, 0), Eigen::Vector2d::Zero()};
  NodeScore scored;
  scored.valid = true;
  scored.scores.assign(m.n_bins, 0.8f);
  memory.update({seen, unseen}, {scored, NodeScore()}, Eigen::Vector3d::Zero());
  ScoringTuning t = scoringTuning(ScoringParams(), m);
  t.s_def = 0.15;
  memory.setParams(tunedScoringParams(ScoringParams(), m, t).memory);
  EXPECT_FLOAT_EQ(memory.find(2)->scores[0], 0.15f);  // the default, tuned
  EXPECT_FLOAT_EQ(memory.find(1)->scores[0], 0.8f);   // a camera's score is kept
  EXPECT_FLOAT_EQ(memory.params().s_def, 0.15f);
}

}  // namespace
}  // namespace wildos
