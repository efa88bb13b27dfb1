#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scoring_scenes.h"
#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/reference_frontier_scorer.h"

using namespace wildos;

namespace {

double maxDifference(const std::vector<NodeScore>& a, const std::vector<NodeScore>& b) {
  double worst = 0.0;
  EXPECT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].valid, b[i].valid) << "node " << i;
    if (!a[i].valid || !b[i].valid) continue;
    for (size_t k = 0; k < a[i].scores.size(); ++k)
      worst = std::max(worst, double(std::abs(a[i].scores[k] - b[i].scores[k])));
  }
  return worst;
}

struct Frame {
  PinholeCamera camera;
  scenes::Maps maps;
  CameraFrame view() const { return {camera, &maps.T, &maps.F}; }
};

Frame realisticFrame(int h, int w, uint32_t seed, double yaw = 0.0) {
  const PinholeCamera cam = scenes::forwardCamera(h, w, {0, 0, 1.0}, yaw);
  return {cam, scenes::realisticMaps(h, w, scenes::horizonRow(cam), seed, 12, 4, h / 12, h / 30)};
}

}  // namespace

// The acceptance bound: fast within 0.02 of the literal reading at the real image
// size, on seeded realistic frames (obstacles, bushes, a broken frontier band).
TEST(FrontierScorer, MatchesTheReferenceOnRandomRealisticFrames) {
  const ReferenceFrontierScorer reference;
  FrontierScorer fast;
  double worst = 0.0;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    const Frame f = realisticFrame(540, 960, seed);
    const auto nodes = scenes::nodesInView(f.camera, 6, 290, 100 + seed);
    const auto a = fast.score({f.view()}, nodes, f.camera.position());
    const auto b = reference.score({f.view()}, nodes, f.camera.position());
    for (const NodeScore& s : b) EXPECT_TRUE(s.valid);
    worst = std::max(worst, maxDifference(a, b));
  }
  std::cout << "max |fast - reference| = " << worst << "\n";
  EXPECT_LE(worst, 0.02);
}
