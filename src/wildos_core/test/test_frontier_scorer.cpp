#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scoring_scenes.h"
#include "wildos_core/planning/planning_graph.h"
#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/reference_frontier_scorer.h"

using namespace wildos;

namespace {

double maxDifference(const std::vector<NodeScore>& a, const std::vector<NodeScore>& b) {
  double worst = 0.0;
  EXPECT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    EXPECT_EQ(a[i].valid, b[i].valid) << "node " << i;
    if (!a[i].valid || !b[i].valid) continue;
    for (size_t k = 0; k < a[i].scores.size(); ++k)
      worst = std::max(worst, double(std::abs(a[i].scores[k] - b[i].scores[k])));
  }
  return worst;
}

float maxScore(const NodeScore& s) { return *std::max_element(s.scores.begin(), s.scores.end()); }

struct Frame {
  PinholeCamera camera;
  scenes::Maps maps;
  CameraFrame view() const { return {camera, &maps.T, &maps.F}; }
};

Frame realisticFrame(int h, int w, uint32_t seed, double yaw = 0.0) {
  const PinholeCamera cam = scenes::forwardCamera(h, w, {0, 0, 1.0}, yaw);
  return {cam, scenes::realisticMaps(h, w, scenes::horizonRow(cam), seed, 12, 4, h / 12, h / 30)};
}

// Fast and reference on the same frames and nodes; returns the max difference.
double compare(const ScoringParams& p, const std::vector<CameraFrame>& frames,
               const std::vector<FrontierNode>& nodes, const Eigen::Vector3d& robot) {
  FrontierScorer fast(p);
  const auto a = fast.score(frames, nodes, robot);
  const auto b = ReferenceFrontierScorer(p).score(frames, nodes, robot);
  const double d = maxDifference(a, b);
  std::cout << "  max |fast - reference| = " << d << " (" << fast.lastStats().evaluations
            << " node-camera pairs, " << fast.lastStats().full_resolution
            << " at full resolution)\n";
  return d;
}

}  // namespace

// The acceptance bound: within 0.02 of the literal reading at the real image size,
// on seeded realistic frames (trees, rocks, bushes, a broken frontier band).
TEST(FrontierScorer, MatchesTheReferenceOnRandomRealisticFrames) {
  double worst = 0.0;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    const Frame f = realisticFrame(540, 960, seed);
    const auto nodes = scenes::nodesInView(f.camera, 6, 290, 100 + seed);
    worst = std::max(worst, compare({}, {f.view()}, nodes, f.camera.position()));
  }
  RecordProperty("max_difference", std::to_string(worst));
  EXPECT_LE(worst, 0.02);
}

// Structureless patch noise in both maps (no opening, so the noise frontier stays):
// many small gaps, islands and frontier specks.
TEST(FrontierScorer, MatchesTheReferenceOnRandomNoiseFrames) {
  ScoringParams p;
  p.frontier_opening = 0;
  double worst = 0.0;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    const PinholeCamera cam = scenes::forwardCamera(270, 480, {0, 0, 1.0}, 0.3 * seed);
    const scenes::Maps m = scenes::noiseMaps(270, 480, seed, 8 + 4 * int(seed % 3));
    const auto nodes = scenes::nodesInView(cam, 6, 160, 200 + seed);
    worst = std::max(worst, compare(p, {{cam, &m.T, &m.F}}, nodes, cam.position()));
  }
  EXPECT_LE(worst, 0.02);
}

TEST(FrontierScorer, MatchesTheReferenceOnScriptedFrames) {
  const scenes::Scripted open = scenes::scriptedFrame();
  const Eigen::Vector3d robot = open.camera.position();
  std::vector<FrontierNode> nodes;
  for (int col : {30, 120, 240, 359, 470}) nodes.push_back(open.nodeAt(nodes.size() + 1, 200, col));
  nodes.push_back(open.nodeAt(9, 265, 240));
  EXPECT_LE(compare({}, {open.view()}, nodes, robot), 0.02) << "open ground";

  scenes::Scripted wall = scenes::scriptedFrame();
  wall.maps.T(cv::Range(160, 166), cv::Range(0, 240)).setTo(0.0f);
  EXPECT_LE(compare({}, {wall.view()}, nodes, robot), 0.02) << "wall";

  // A one-pixel wall across the image but for a 2 px gap: blocks close the gap, the
  // gap check must notice and fall back to full resolution.
  scenes::Scripted gap = scenes::scriptedFrame();
  gap.maps.T.row(170).setTo(0.0f);
  gap.maps.T(cv::Range(170, 171), cv::Range(301, 303)).setTo(1.0f);
  EXPECT_LE(compare({}, {gap.view()}, nodes, robot), 0.02) << "gap";

  // A diagonal one-pixel fence: closed at every resolution.
  scenes::Scripted fence = scenes::scriptedFrame();
  for (int r = open.horizon + 31; r < 270; ++r) {
    const int c = 100 + (r - open.horizon) * 2;
    if (c < 480) fence.maps.T.at<float>(r, c) = 0.0f;
    if (c + 1 < 480) fence.maps.T.at<float>(r, c + 1) = 0.0f;
  }
  EXPECT_LE(compare({}, {fence.view()}, nodes, robot), 0.02) << "fence";

  // Occluded nodes: a rock in front of one node, another on the rock's edge.
  scenes::Scripted rock = scenes::scriptedFrame();
  rock.maps.T(cv::Range(190, 211), cv::Range(110, 131)).setTo(0.05f);
  std::vector<FrontierNode> hidden = nodes;
  hidden.push_back(rock.nodeAt(20, 190, 110));
  EXPECT_LE(compare({}, {rock.view()}, hidden, robot), 0.02) << "occluded";

  // Two cameras, frontier left in one and right in the other.
  const scenes::Scripted left = scenes::scriptedFrame(0.0, 0, 100);
  const scenes::Scripted right = scenes::scriptedFrame(0.0, 380, 480);
  EXPECT_LE(compare({}, {left.view(), right.view()}, nodes, robot), 0.02) << "two cameras";
}

TEST(FrontierScorer, IsExactAtFullResolution) {
  ScoringParams p;
  p.downscale = 1.0;
  const Frame f = realisticFrame(270, 480, 9);
  const auto nodes = scenes::nodesInView(f.camera, 8, 150, 9);
  EXPECT_LE(compare(p, {f.view()}, nodes, f.camera.position()), 1e-5);
}

TEST(FrontierScorer, ANarrowGapIsSettledAtFullResolution) {
  scenes::Scripted f = scenes::scriptedFrame();
  // A wall across the ground; a 1 px gap in it far from the node. Block pooling
  // closes the gap (a long detour does not exist: no path at all).
  f.maps.T(cv::Range(170, 173), cv::Range(0, 480)).setTo(0.0f);
  f.maps.T(cv::Range(170, 173), cv::Range(301, 302)).setTo(1.0f);
  const std::vector<FrontierNode> nodes{f.nodeAt(1, 200, 240)};
  const auto reference = ReferenceFrontierScorer().score({f.view()}, nodes, f.camera.position());
  ASSERT_GT(maxScore(reference[0]), 0.5f);  // through the gap
  FrontierScorer checked;
  const auto a = checked.score({f.view()}, nodes, f.camera.position());
  EXPECT_EQ(checked.lastStats().full_resolution, 1u);
  EXPECT_LE(maxDifference(a, reference), 1e-5);
  ScoringParams p;
  p.gap_tolerance = 1.0f;  // the check off: the gap is lost
  FrontierScorer unchecked(p);
  const auto b = unchecked.score({f.view()}, nodes, f.camera.position());
  EXPECT_EQ(unchecked.lastStats().full_resolution, 0u);
  EXPECT_EQ(maxScore(b[0]), 0.0f);
}

TEST(FrontierScorer, AnUntraversableBarrierOnThePathLowersTheScore) {
  FrontierScorer scorer;
  scenes::Scripted f = scenes::scriptedFrame();
  const FrontierNode a = f.nodeAt(1, 200, 120), b = f.nodeAt(2, 200, 359);
  const auto open = scorer.score({f.view()}, {a, b}, f.camera.position());
  f.maps.T(cv::Range(160, 166), cv::Range(0, 240)).setTo(0.0f);
  const auto walled = scorer.score({f.view()}, {a, b}, f.camera.position());
  EXPECT_LT(maxScore(walled[0]), maxScore(walled[1]) - 0.03);
  EXPECT_LT(maxScore(walled[0]), maxScore(open[0]) - 0.03);
}

TEST(FrontierScorer, AFrontierTowardsTheGoalScoresHigherInTheGoalsBin) {
  FrontierScorer scorer;
  const scenes::Scripted f = scenes::scriptedFrame(0.0, 0, 60);
  const auto r = scorer.score({f.view()}, {f.nodeAt(1, 200, 240)}, f.camera.position());
  ASSERT_TRUE(r[0].valid);
  const int goal = PlanningGraph::headingBin(f.camera.pixelHeading(30, f.horizon + 15), 16);
  const int opposite = (goal + 8) % 16;
  EXPECT_GT(r[0].scores[goal], r[0].scores[opposite] + 0.1);
  EXPECT_GE(r[0].scores[opposite], 0.5f * r[0].scores[goal]);
  for (float s : r[0].scores) EXPECT_GE(s, 0.5f * r[0].scores[goal]);
}

TEST(FrontierScorer, InvalidNodesAreNotScoredAndBuffersAreReused) {
  FrontierScorer scorer;
  const scenes::Scripted f = scenes::scriptedFrame();
  FrontierNode behind;
  behind.position = {-3, 0, 0};
  FrontierNode far_ahead;
  far_ahead.position = {12, 0, 0};
  const std::vector<FrontierNode> nodes{behind, f.nodeAt(2, 200, 240), far_ahead};
  const auto first = scorer.score({f.view()}, nodes, f.camera.position());
  EXPECT_FALSE(first[0].valid);
  EXPECT_TRUE(first[1].valid);
  EXPECT_FALSE(first[2].valid);
  EXPECT_EQ(scorer.lastStats().evaluations, 1u);
  // Another camera size in between, then the same call again: the same answer.
  const Frame other = realisticFrame(540, 960, 3);
  scorer.score({other.view()}, scenes::nodesInView(other.camera, 3, 300, 1), other.camera.position());
  EXPECT_EQ(scorer.score({f.view()}, nodes, f.camera.position())[1].scores, first[1].scores);
}

TEST(FrontierScorer, ANodeUnderTheRobotIsScoredFromTheCamerasFootprint) {
  const scenes::Scripted f = scenes::scriptedFrame();
  const Eigen::Vector3d robot = f.camera.position();
  FrontierNode under;  // 1 m behind the camera, on the ground: not in the image
  under.position = robot + Eigen::Vector3d(-1.0, 0.0, -robot.z());
  FrontierNode behind;  // 5 m behind: beyond the footprint
  behind.position = robot + Eigen::Vector3d(-5.0, 0.0, -robot.z());
  const std::vector<FrontierNode> nodes{under, behind};
  ASSERT_FALSE(f.camera.projectToPixel(under.position).has_value());
  // Algorithm 8: neither is scored.
  EXPECT_FALSE(FrontierScorer().score({f.view()}, nodes, robot)[0].valid);
  ScoringParams p;
  p.footprint_radius = 3.0;
  FrontierScorer scorer(p);
  const auto r = scorer.score({f.view()}, nodes, robot);
  ASSERT_TRUE(r[0].valid);
  EXPECT_FALSE(r[1].valid);
  // The same as a node standing on the bottom-centre pixel, and as the reference.
  const auto at_bottom =
      scorer.score({f.view()}, {f.nodeAt(3, f.camera.height() - 1, f.camera.width() / 2)}, robot);
  ASSERT_TRUE(at_bottom[0].valid);
  for (size_t k = 0; k < r[0].scores.size(); ++k)
    EXPECT_NEAR(r[0].scores[k], at_bottom[0].scores[k], 0.02) << "bin " << k;
  EXPECT_GT(maxScore(r[0]), 0.3f);
  EXPECT_LE(compare(p, {f.view()}, nodes, robot), 0.02);
}

TEST(FrontierScorer, NaNPixelsAreUntraversableAndBadInputThrows) {
  FrontierScorer scorer;
  scenes::Scripted f = scenes::scriptedFrame();
  const FrontierNode v = f.nodeAt(1, 200, 240);
  const Eigen::Vector3d robot = f.camera.position();
  scenes::Scripted zero = scenes::scriptedFrame();
  zero.maps.T(cv::Range(160, 166), cv::Range(100, 380)).setTo(0.0f);
  f.maps.T(cv::Range(160, 166), cv::Range(100, 380)).setTo(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(scorer.score({f.view()}, {v}, robot)[0].scores,
            scorer.score({zero.view()}, {v}, robot)[0].scores);
  const cv::Mat small(100, 100, CV_32FC1, cv::Scalar(1.0f)), empty, doubles(270, 480, CV_64FC1);
  EXPECT_THROW(scorer.score({{f.camera, &small, &f.maps.F}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({{f.camera, &f.maps.T, &empty}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({{f.camera, &f.maps.T, &doubles}}, {v}, robot), std::invalid_argument);
  EXPECT_THROW(scorer.score({f.view()}, {v}, Eigen::Vector3d(0, INFINITY, 0)), std::invalid_argument);
  ScoringParams p;
  p.gap_tolerance = -1.0f;
  EXPECT_THROW(FrontierScorer{p}, std::invalid_argument);
}
