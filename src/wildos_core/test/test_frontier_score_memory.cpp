#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scoring_scenes.h"
#include "wildos_core/scoring/frontier_score_memory.h"
#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/score_frame.h"

using namespace wildos;

namespace {

FrontierNode node(NodeId id, double x, double y, Eigen::Vector2d heading = Eigen::Vector2d::Zero()) {
  FrontierNode v;
  v.id = id;
  v.position = {x, y, 0.0};
  v.frontier_heading = heading;
  return v;
}

NodeScore fresh(float value) { return {true, std::vector<float>(16, value)}; }
const NodeScore kInvalid{};

FrontierScoreMemoryParams flat() {
  FrontierScoreMemoryParams p;
  p.s_def_sigma_deg = 0.0;
  return p;
}

}  // namespace

TEST(FrontierScoreMemory, ANewNodeNotSeenGetsSDefAndInfiniteD) {
  FrontierScoreMemory memory(flat());
  const FrontierNode v = node(7, 3, 0);
  EXPECT_TRUE(memory.wantsScore(v, Eigen::Vector3d::Zero()));
  memory.update({v}, {kInvalid}, Eigen::Vector3d::Zero());
  const auto* e = memory.find(7);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->scores, std::vector<float>(16, 0.3f));
  EXPECT_TRUE(std::isinf(e->D));
  EXPECT_EQ(e->source, FrontierScoreMemory::Source::kDefault);
  // D = inf: scored at the first valid projection, wherever the robot is.
  EXPECT_TRUE(memory.wantsScore(v, Eigen::Vector3d(100, 0, 0)));
  memory.update({v}, {fresh(0.6f)}, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(memory.find(7)->scores, std::vector<float>(16, 0.6f));
  EXPECT_FLOAT_EQ(memory.find(7)->D, 2.0f);
}

TEST(FrontierScoreMemory, ANewNodeTakesTheNearestScoredNodesScoresUntilACameraScoresIt) {
  FrontierScoreMemoryParams p = flat();
  p.inherit_radius = 5.0;
  FrontierScoreMemory memory(p);
  memory.update({node(1, 0, 0), node(2, 3, 0)}, {fresh(0.9f), fresh(0.5f)}, Eigen::Vector3d::Zero());
  // Node 1 leaves the frontier (explored); node 3 carries its frontier on, 2 m beyond it
  // and 1 m from node 2: it takes node 2's; node 4, 6 m from either, gets s_def.
  memory.update({node(2, 3, 0), node(3, 4, 0), node(4, 9.5, 0)}, {kInvalid, kInvalid, kInvalid},
                Eigen::Vector3d::Zero());
  ASSERT_NE(memory.find(3), nullptr);
  EXPECT_EQ(memory.find(3)->scores, std::vector<float>(16, 0.5f));
  EXPECT_EQ(memory.find(3)->source, FrontierScoreMemory::Source::kInherited);
  EXPECT_TRUE(std::isinf(memory.find(3)->D));
  EXPECT_EQ(memory.find(4)->scores, std::vector<float>(16, 0.3f));
  // A kept node that left the frontier still lends its scores.
  memory.update({node(5, -2, 0)}, {kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_EQ(memory.find(5)->scores, std::vector<float>(16, 0.9f));
  // The first camera view replaces the inherited scores outright.
  memory.update({node(3, 4, 0)}, {fresh(0.7f)}, Eigen::Vector3d(20, 0, 0));
  EXPECT_EQ(memory.find(3)->scores, std::vector<float>(16, 0.7f));
  EXPECT_EQ(memory.find(3)->source, FrontierScoreMemory::Source::kScored);
  // Off (the paper): s_def.
  FrontierScoreMemory paper(flat());
  paper.update({node(1, 0, 0)}, {fresh(0.9f)}, Eigen::Vector3d::Zero());
  paper.update({node(3, 1, 0)}, {kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_EQ(paper.find(3)->scores, std::vector<float>(16, 0.3f));
}

TEST(FrontierScoreMemory, TheAuthorsDefaultIsAGaussianAroundTheFrontierHeading) {
  FrontierScoreMemory memory;  // sigma 80 deg
  const FrontierNode v = node(1, 0, 0, {0.0, -2.0});  // opens to -y: bin 12
  memory.update({v}, {kInvalid}, Eigen::Vector3d::Zero());
  const auto& s = memory.find(1)->scores;
  EXPECT_FLOAT_EQ(s[12], 0.3f);
  for (int d = 1; d <= 8; ++d) {
    const double angle = d * 22.5 * M_PI / 180.0, sigma = 80.0 * M_PI / 180.0;
    const float expected = float(0.3 * std::exp(-angle * angle / (2 * sigma * sigma)));
    EXPECT_NEAR(s[(12 + d) % 16], expected, 1e-6);
    EXPECT_NEAR(s[(12 - d + 16) % 16], expected, 1e-6);
  }
  // Without a frontier heading the default is flat.
  memory.update({node(2, 0, 0)}, {kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_EQ(memory.find(2)->scores, std::vector<float>(16, 0.3f));
}

TEST(FrontierScoreMemory, AnInvalidProjectionKeepsThePreviousScore) {
  FrontierScoreMemory memory(flat());
  const FrontierNode v = node(1, 5, 0);
  memory.update({v}, {fresh(0.8f)}, Eigen::Vector3d::Zero());
  // Closer now but not visible (or not scored): previous S and D stay.
  memory.update({v}, {kInvalid}, Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(memory.find(1)->scores, std::vector<float>(16, 0.8f));
  EXPECT_FLOAT_EQ(memory.find(1)->D, 5.0f);
  EXPECT_EQ(memory.find(1)->source, FrontierScoreMemory::Source::kScored);
}

TEST(FrontierScoreMemory, ScoresAreReplacedOnlyWhenTheRobotIsCloserThanD) {
  FrontierScoreMemory memory(flat());
  const FrontierNode v = node(1, 6, 0);
  memory.update({v}, {fresh(0.5f)}, Eigen::Vector3d::Zero());  // D = 6
  // Farther (7 m) or as far (6 m): kept, and not wanted.
  for (double x : {-1.0, 0.0}) {
    EXPECT_FALSE(memory.wantsScore(v, Eigen::Vector3d(x, 0, 0)));
    memory.update({v}, {fresh(0.9f)}, Eigen::Vector3d(x, 0, 0));
    EXPECT_EQ(memory.find(1)->scores[0], 0.5f);
    EXPECT_FLOAT_EQ(memory.find(1)->D, 6.0f);
  }
  // Closer (4 m): replaced, D = 4 — even by a lower score.
  EXPECT_TRUE(memory.wantsScore(v, Eigen::Vector3d(2, 0, 0)));
  memory.update({v}, {fresh(0.2f)}, Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(memory.find(1)->scores[0], 0.2f);
  EXPECT_FLOAT_EQ(memory.find(1)->D, 4.0f);
  // Ground distance: height does not count.
  EXPECT_FALSE(memory.wantsScore(v, Eigen::Vector3d(2, 0, 30)));
}

TEST(FrontierScoreMemory, FusedViewsAverageTheScoresWeightedByNearness) {
  FrontierScoreMemoryParams p = flat();
  p.fuse_views = true;
  FrontierScoreMemory memory(p);
  const FrontierNode v = node(1, 6, 0);
  memory.update({v}, {fresh(0.5f)}, Eigen::Vector3d::Zero());  // 6 m: weight 1/6
  EXPECT_EQ(memory.find(1)->scores[0], 0.5f);
  // Closer (3 m, weight 1/3) with a much lower score: the mean, not the last view.
  memory.update({v}, {fresh(0.2f)}, Eigen::Vector3d(3, 0, 0));
  const float expected = (0.5f / 6.0f + 0.2f / 3.0f) / (1.0f / 6.0f + 1.0f / 3.0f);
  EXPECT_NEAR(memory.find(1)->scores[0], expected, 1e-6);
  EXPECT_FLOAT_EQ(memory.find(1)->D, 3.0f);
  // Farther views still do not count; a default never enters the mean.
  memory.update({v}, {fresh(0.9f)}, Eigen::Vector3d(-5, 0, 0));
  EXPECT_NEAR(memory.find(1)->scores[0], expected, 1e-6);
  FrontierScoreMemory fresh_memory(p);
  const FrontierNode w = node(2, 6, 0);
  fresh_memory.update({w}, {kInvalid}, Eigen::Vector3d::Zero());
  fresh_memory.update({w}, {fresh(0.8f)}, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(fresh_memory.find(2)->scores[0], 0.8f);
}

TEST(FrontierScoreMemory, ANodeWhoseFrontierFlagFlickersKeepsItsScores) {
  FrontierScoreMemory memory(flat());
  memory.update({node(1, 2, 0), node(2, 3, 0)}, {fresh(0.7f), fresh(0.6f)}, Eigen::Vector3d::Zero());
  memory.update({node(2, 3, 0)}, {kInvalid}, Eigen::Vector3d::Zero());  // 1 is no frontier now
  // Back as a frontier and not visible: its scores and D are those it had.
  memory.update({node(1, 2, 0), node(2, 3, 0)}, {kInvalid, kInvalid}, Eigen::Vector3d::Zero());
  ASSERT_NE(memory.find(1), nullptr);
  EXPECT_EQ(memory.find(1)->scores[0], 0.7f);
  EXPECT_EQ(memory.find(1)->D, 2.0f);
  EXPECT_EQ(memory.find(2)->scores[0], 0.6f);
}

TEST(FrontierScoreMemory, TheLiteralAlgorithmForgetsANodeThatStopsBeingAFrontier) {
  FrontierScoreMemoryParams p = flat();
  p.keep_left_frontiers = false;
  FrontierScoreMemory memory(p);
  memory.update({node(1, 2, 0), node(2, 3, 0)}, {fresh(0.7f), fresh(0.7f)}, Eigen::Vector3d::Zero());
  memory.update({node(2, 3, 0)}, {kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_EQ(memory.find(1), nullptr);
  EXPECT_EQ(memory.size(), 1u);
  // Back as a frontier and not visible: new again, so s_def.
  memory.update({node(1, 2, 0), node(2, 3, 0)}, {kInvalid, kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_EQ(memory.find(1)->scores[0], 0.3f);
  EXPECT_EQ(memory.find(2)->scores[0], 0.7f);
}

TEST(FrontierScoreMemory, FrontiersNearARemovedFrontierScoreZeroForGood) {
  FrontierScoreMemory memory(flat());
  memory.addRemovedFrontier({5.0, 0.0});
  const FrontierNode near = node(1, 5.5, 0.5), far = node(2, 6.0, 0.0);  // 0.71 m, 1 m
  memory.update({near, far}, {fresh(0.9f), fresh(0.9f)}, Eigen::Vector3d::Zero());
  EXPECT_EQ(memory.find(1)->scores, std::vector<float>(16, 0.0f));
  EXPECT_EQ(memory.find(1)->source, FrontierScoreMemory::Source::kRemoved);
  EXPECT_EQ(memory.find(2)->scores[0], 0.9f);
  EXPECT_FALSE(memory.wantsScore(near, Eigen::Vector3d(5.5, 0.5, 0)));  // D = 0
  memory.update({near, far}, {fresh(0.9f), kInvalid}, Eigen::Vector3d(5.5, 0.4, 0));
  EXPECT_EQ(memory.find(1)->scores[0], 0.0f);
  EXPECT_THROW(memory.addRemovedFrontier({NAN, 0.0}), std::invalid_argument);
}

TEST(FrontierScoreMemory, RejectsInconsistentFrames) {
  FrontierScoreMemory memory(flat());
  memory.update({node(1, 1, 0)}, {fresh(0.4f)}, Eigen::Vector3d::Zero());
  EXPECT_THROW(memory.update({node(1, 1, 0)}, {}, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(memory.update({node(2, 1, 0), node(2, 2, 0)}, {kInvalid, kInvalid},
                             Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(memory.update({node(3, 1, 0)}, {NodeScore{true, {0.5f}}}, Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(memory.update({node(3, NAN, 0)}, {kInvalid}, Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(memory.update({node(3, 1, 0)}, {kInvalid}, Eigen::Vector3d(NAN, 0, 0)),
               std::invalid_argument);
  EXPECT_EQ(memory.find(1)->scores[0], 0.4f);  // nothing changed
  FrontierScoreMemoryParams p;
  p.s_def = 2.0f;
  EXPECT_THROW(FrontierScoreMemory{p}, std::invalid_argument);
}

// Algorithm 8 end to end: scorer + memory over frames as a nodelet runs them.
TEST(FrontierScoreMemory, RunsAlgorithm8WithTheScorer) {
  FrontierScorer scorer;
  FrontierScoreMemory memory(flat());
  const scenes::Scripted f = scenes::scriptedFrame();
  const FrontierNode seen = f.nodeAt(1, 200, 240);
  const FrontierNode hidden = node(2, -4, 0);  // behind the camera
  const std::vector<FrontierNode> frontiers{seen, hidden};
  const Eigen::Vector3d robot = f.camera.position();
  EXPECT_EQ(scoreFrame(scorer, memory, {f.view()}, frontiers, robot), 2u);
  const float first = memory.find(1)->scores[0];
  EXPECT_GT(first, 0.3f);
  EXPECT_EQ(memory.find(1)->source, FrontierScoreMemory::Source::kScored);
  EXPECT_EQ(memory.find(2)->scores[0], 0.3f);
  // Same place: only the never-scored node is asked again, the other keeps its score.
  EXPECT_EQ(scoreFrame(scorer, memory, {f.view()}, frontiers, robot), 1u);
  EXPECT_EQ(memory.find(1)->scores[0], first);
  // A frame without cameras: nothing is visible, everything is kept.
  EXPECT_EQ(scoreFrame(scorer, memory, {}, frontiers, robot - Eigen::Vector3d(0.5, 0, 0)), 1u);
  EXPECT_EQ(memory.find(1)->scores[0], first);
  FrontierScoreMemoryParams eight = flat();
  eight.n_bins = 8;
  FrontierScoreMemory other(eight);
  EXPECT_THROW(scoreFrame(scorer, other, {f.view()}, frontiers, robot), std::invalid_argument);
}

// A live reconfiguration: scores are kept, defaults follow s_def, N_bins cannot change.
TEST(FrontierScoreMemory, SetParamsKeepsScoresRescalesDefaultsAndRefusesNewBins) {
  FrontierScoreMemory memory;  // s_def 0.3 as a Gaussian around the frontier heading
  const FrontierNode unseen = node(1, 0, 5, {1.0, 0.0}), seen = node(2, 3, 0);
  memory.update({unseen, seen}, {kInvalid, fresh(0.8f)}, Eigen::Vector3d::Zero());
  const std::vector<float> before = memory.find(1)->scores;
  FrontierScoreMemoryParams p = memory.params();
  p.s_def = 0.15f;
  memory.setParams(p);
  for (size_t k = 0; k < before.size(); ++k) EXPECT_FLOAT_EQ(memory.find(1)->scores[k], before[k] / 2);
  EXPECT_EQ(memory.find(2)->scores[0], 0.8f);
  // A node new after the change gets the new default.
  memory.update({unseen, seen, node(3, -4, 0)}, {kInvalid, kInvalid, kInvalid}, Eigen::Vector3d::Zero());
  EXPECT_FLOAT_EQ(*std::max_element(memory.find(3)->scores.begin(), memory.find(3)->scores.end()), 0.15f);
  p.n_bins = 8;
  EXPECT_THROW(memory.setParams(p), std::invalid_argument);
  p = memory.params();
  p.s_def = -0.1f;
  EXPECT_THROW(memory.setParams(p), std::invalid_argument);
  EXPECT_FLOAT_EQ(memory.params().s_def, 0.15f);
}
