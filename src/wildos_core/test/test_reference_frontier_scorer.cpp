#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scoring_scenes.h"
#include "wildos_core/planning/planning_graph.h"
#include "wildos_core/scoring/reference_frontier_scorer.h"

using namespace wildos;

namespace {

float maxScore(const NodeScore& s) { return *std::max_element(s.scores.begin(), s.scores.end()); }

}  // namespace

// Eqs. 9-13 by hand: one frontier pixel on uniform ground, a straight path to it.
TEST(ReferenceFrontierScorer, GivesTheHandComputedScore) {
  ScoringParams p;
  p.frontier_opening = 0;  // a single frontier pixel must survive
  const ReferenceFrontierScorer scorer(p);
  scenes::Scripted f = scenes::scriptedFrame(0.0, 0, 0);
  const int row = 200, col = 100, frontier_col = 160;
  f.maps.F.at<float>(row, frontier_col) = 0.8f;
  const FrontierNode v = f.nodeAt(1, row, col);
  const auto result = scorer.score({f.view()}, {v}, f.camera.position());
  ASSERT_TRUE(result[0].valid);
  const double cost = 60.0 / (1.0 + 1e-3);        // 60 straight steps into T = 1
  const double R = 1.0 - std::tanh(cost / (270 + 480));
  const Eigen::Vector2d h = f.camera.pixelHeading(frontier_col, row);
  for (int k = 0; k < 16; ++k) {
    const double G = (3.0 + h.dot(binHeading(k, 16))) / 4.0;
    EXPECT_NEAR(result[0].scores[k], G * R * 0.8, 1e-5) << "bin " << k;
  }
}

TEST(ReferenceFrontierScorer, AnUntraversableBarrierOnThePathLowersTheScore) {
  const ReferenceFrontierScorer scorer;
  scenes::Scripted f = scenes::scriptedFrame();
  // Two nodes mirrored about the image centre; a wall (T = 0) blocks the left one's
  // way up to the frontier band, so it must go round the wall's end.
  const FrontierNode a = f.nodeAt(1, 200, 120), b = f.nodeAt(2, 200, 359);
  const auto open = scorer.score({f.view()}, {a, b}, f.camera.position());
  f.maps.T(cv::Range(160, 166), cv::Range(0, 240)).setTo(0.0f);
  const auto walled = scorer.score({f.view()}, {a, b}, f.camera.position());
  EXPECT_NEAR(maxScore(open[0]), maxScore(open[1]), 1e-3);  // mirror images
  EXPECT_LT(maxScore(walled[0]), maxScore(walled[1]) - 0.03);
  EXPECT_LT(maxScore(walled[0]), maxScore(open[0]) - 0.03);
  for (int k = 0; k < 16; ++k) {
    EXPECT_LE(walled[0].scores[k], open[0].scores[k]) << "bin " << k;  // never helps
    EXPECT_NEAR(walled[1].scores[k], open[1].scores[k], 1e-6) << "bin " << k;
  }
}

TEST(ReferenceFrontierScorer, AFrontierTowardsTheGoalScoresHigherInTheGoalsBin) {
  const ReferenceFrontierScorer scorer;
  // Frontier only at the left of a camera looking along +x: it opens to the
  // north-east. Its bin is the planner's bin of that heading.
  const scenes::Scripted f = scenes::scriptedFrame(0.0, 0, 60);
  const auto r = scorer.score({f.view()}, {f.nodeAt(1, 200, 240)}, f.camera.position());
  ASSERT_TRUE(r[0].valid);
  const int goal = PlanningGraph::headingBin(f.camera.pixelHeading(30, f.horizon + 15), 16);
  const int opposite = (goal + 8) % 16;
  EXPECT_EQ(goal, 2);
  EXPECT_GT(r[0].scores[goal], r[0].scores[opposite] + 0.1);
  EXPECT_GE(r[0].scores[opposite], 0.5f * r[0].scores[goal]);  // G_conf >= 1/2
  EXPECT_EQ(std::max_element(r[0].scores.begin(), r[0].scores.end()) - r[0].scores.begin(), goal);
}

TEST(ReferenceFrontierScorer, BinsFollowTheWorldHeadingOfTheFrontier) {
  const ReferenceFrontierScorer scorer;
  for (int yaw_bin : {0, 4, 7, 12}) {
    const double yaw = yaw_bin * 2.0 * M_PI / 16;
    const scenes::Scripted f = scenes::scriptedFrame(yaw, 200, 280);  // straight ahead
    const auto r = scorer.score({f.view()}, {f.nodeAt(1, 220, 240)}, f.camera.position());
    ASSERT_TRUE(r[0].valid);
    const int best = int(std::max_element(r[0].scores.begin(), r[0].scores.end()) - r[0].scores.begin());
    EXPECT_EQ(best, yaw_bin);
    EXPECT_EQ(best, PlanningGraph::headingBin({std::cos(yaw), std::sin(yaw)}, 16));
  }
}

TEST(ReferenceFrontierScorer, InvalidProjectionsAreNotScored) {
  const ReferenceFrontierScorer scorer;
  const scenes::Scripted f = scenes::scriptedFrame();
  FrontierNode behind;
  behind.position = {-3, 0, 0};
  FrontierNode beside;  // in front, but far outside the 90 deg field of view
  beside.position = {1, 5, 0};
  FrontierNode far_ahead;  // inside the image, 12 m > d_score_max from the robot
  far_ahead.position = {12, 0, 0};
  const FrontierNode near = f.nodeAt(4, 200, 240);
  const auto r = scorer.score({f.view()}, {behind, beside, far_ahead, near}, f.camera.position());
  EXPECT_FALSE(r[0].valid);
  EXPECT_FALSE(r[1].valid);
  EXPECT_FALSE(r[2].valid);
  EXPECT_TRUE(r[0].scores.empty());
  EXPECT_TRUE(r[3].valid);
  EXPECT_EQ(r[3].scores.size(), 16u);
  // d_score_max is measured from the robot, not the camera.
  const auto moved = scorer.score({f.view()}, {near}, Eigen::Vector3d(20, 0, 0));
  EXPECT_FALSE(moved[0].valid);
}

TEST(ReferenceFrontierScorer, TakesThePerBinMaxOverTheCamerasThatSeeTheNode) {
  const ReferenceFrontierScorer scorer;
  const scenes::Scripted left = scenes::scriptedFrame(0.0, 0, 100);
  const scenes::Scripted right = scenes::scriptedFrame(0.0, 380, 480);
  const FrontierNode v = left.nodeAt(1, 200, 240);
  const auto a = scorer.score({left.view()}, {v}, left.camera.position());
  const auto b = scorer.score({right.view()}, {v}, left.camera.position());
  const auto both = scorer.score({left.view(), right.view()}, {v}, left.camera.position());
  for (int k = 0; k < 16; ++k)
    EXPECT_FLOAT_EQ(both[0].scores[k], std::max(a[0].scores[k], b[0].scores[k]));
  // Seen by one camera only: still valid.
  scenes::Scripted away = scenes::scriptedFrame(M_PI);
  const auto one = scorer.score({away.view(), left.view()}, {v}, left.camera.position());
  EXPECT_TRUE(one[0].valid);
  EXPECT_EQ(one[0].scores, a[0].scores);
}

TEST(ReferenceFrontierScorer, FrontierConfidenceIsThresholdedGatedAndOpened) {
  const ReferenceFrontierScorer scorer;
  scenes::Scripted f = scenes::scriptedFrame(0.0, 0, 0);
  const FrontierNode v = f.nodeAt(1, 200, 240);
  auto score = [&] { return maxScore(scorer.score({f.view()}, {v}, f.camera.position())[0]); };
  const int top = f.horizon + 2;
  // A frontier line 10 px thick is thinner than the 20 px opening: removed.
  f.maps.F(cv::Range(top, top + 10), cv::Range(100, 400)).setTo(0.9f);
  EXPECT_EQ(score(), 0.0f);
  // A 25 x 25 blob survives...
  f.maps.F(cv::Range(top, top + 25), cv::Range(200, 225)).setTo(0.9f);
  EXPECT_GT(score(), 0.5f);
  // ...unless below tau_front = 0.6...
  f.maps.F(cv::Range(top, top + 25), cv::Range(200, 225)).setTo(0.6f);
  EXPECT_EQ(score(), 0.0f);
  // ...or on ground with T_vis < 0.9 (here still passable for tau_trav = 0.5).
  ScoringParams p;
  p.tau_trav = 0.5f;
  const ReferenceFrontierScorer lenient(p);
  f.maps.F(cv::Range(top, top + 25), cv::Range(200, 225)).setTo(0.9f);
  f.maps.T(cv::Range(top, top + 25), cv::Range(200, 225)).setTo(0.8f);
  EXPECT_EQ(maxScore(lenient.score({f.view()}, {v}, f.camera.position())[0]), 0.0f);
  p.tau_front_trav = 0.0f;  // the gate off
  EXPECT_GT(maxScore(ReferenceFrontierScorer(p).score({f.view()}, {v}, f.camera.position())[0]), 0.5f);
}

TEST(ReferenceFrontierScorer, NaNPixelsAreUntraversableAndNoFrontier) {
  const ReferenceFrontierScorer scorer;
  scenes::Scripted f = scenes::scriptedFrame();
  const FrontierNode v = f.nodeAt(1, 200, 240);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scenes::Scripted zero = f;
  zero.maps.T = f.maps.T.clone();
  zero.maps.T(cv::Range(160, 166), cv::Range(100, 380)).setTo(0.0f);
  f.maps.T = f.maps.T.clone();
  f.maps.T(cv::Range(160, 166), cv::Range(100, 380)).setTo(nan);
  EXPECT_EQ(scorer.score({f.view()}, {v}, f.camera.position())[0].scores,
            scorer.score({zero.view()}, {v}, f.camera.position())[0].scores);
  f.maps.F = f.maps.F.clone();
  f.maps.F.setTo(nan);
  EXPECT_EQ(maxScore(scorer.score({f.view()}, {v}, f.camera.position())[0]), 0.0f);
}

TEST(ReferenceFrontierScorer, RejectsBadInput) {
  const ReferenceFrontierScorer scorer;
  const scenes::Scripted f = scenes::scriptedFrame();
  const FrontierNode v = f.nodeAt(1, 200, 240);
  const Eigen::Vector3d robot = f.camera.position();
  const cv::Mat small(100, 100, CV_32FC1, cv::Scalar(1.0f)), empty, bytes(270, 480, CV_8UC1);
  EXPECT_THROW(scorer.score({{f.camera, &small, &f.maps.F}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({{f.camera, &f.maps.T, &empty}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({{f.camera, &bytes, &f.maps.F}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({{f.camera, nullptr, &f.maps.F}}, {v}, robot), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(scorer.score({f.view()}, {v}, Eigen::Vector3d(nan, 0, 0)), std::invalid_argument);
  FrontierNode bad = v;
  bad.position.z() = nan;
  EXPECT_THROW(scorer.score({f.view()}, {bad}, robot), std::invalid_argument);
  ScoringParams p;
  p.n_bins = 0;
  EXPECT_THROW(ReferenceFrontierScorer{p}, std::invalid_argument);
  p = {};
  p.tau_trav = 1.0f;
  EXPECT_THROW(ReferenceFrontierScorer{p}, std::invalid_argument);
  p = {};
  p.downscale = 0.3;
  EXPECT_THROW(ReferenceFrontierScorer{p}, std::invalid_argument);
  // No cameras and no nodes are fine.
  EXPECT_TRUE(scorer.score({}, {}, robot).empty());
  EXPECT_FALSE(scorer.score({}, {v}, robot)[0].valid);
}
