#include "wildos_sim/sensors/oracle_vision.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace wildos_sim;

namespace {

// Traversable lower half, sky above, a frontier band on the horizon rows 48-50 in
// two separate pieces, the object on a few pixels.
CameraFrame scene() {
  CameraFrame f;
  f.resize(160, 100);
  std::fill(f.traversability.begin(), f.traversability.end(), 0.0f);
  std::fill(f.frontier.begin(), f.frontier.end(), 0);
  std::fill(f.object_mask.begin(), f.object_mask.end(), 0);
  for (int v = 50; v < 100; ++v)
    for (int u = 0; u < 160; ++u) f.traversability[f.index(u, v)] = u < 150 ? 0.9f : 0.2f;  // grass, bush
  for (int v = 48; v < 51; ++v)
    for (int u = 0; u < 160; ++u)
      if (u < 70 || u > 90) f.frontier[f.index(u, v)] = 1;
  f.object_mask[f.index(10, 60)] = 1;
  return f;
}

double sum(const std::vector<float>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

TEST(OracleVision, WithoutDegradationTheMapsAreTheGroundTruthsSafeLabels) {
  const CameraFrame f = scene();
  OracleVisionParams raw;
  raw.frontier_radius = 0.0;
  OracleVision oracle(raw);
  VisionMapsImage maps;
  oracle.makeMaps(f, maps);
  ASSERT_EQ(maps.width, 160);
  for (size_t i = 0; i < f.frontier.size(); ++i) {
    EXPECT_EQ(maps.traversability[i], f.traversability[i] >= 0.5f ? 1.0f : 0.0f);
    EXPECT_EQ(maps.frontiers[i], f.frontier[i] ? 1.0f : 0.0f);
    EXPECT_EQ(maps.object_mask[i], f.object_mask[i] ? 255 : 0);
  }
}

TEST(OracleVision, TheFrontierBandIsWidenedLikeAModelsOutput) {
  OracleVision oracle;  // radius 3 % of 160 px = 5 px
  VisionMapsImage maps;
  oracle.makeMaps(scene(), maps);
  EXPECT_EQ(maps.frontiers[54 * 160 + 20], 1.0f);  // 4 rows below the band
  EXPECT_EQ(maps.frontiers[58 * 160 + 20], 0.0f);  // beyond the radius
}

TEST(OracleVision, BlurKeepsTheFrontierBandAboveTauFront) {
  OracleVisionParams p;
  p.frontier_radius = 0.0;
  p.blur_sigma = 3.0;
  OracleVision oracle(p);
  VisionMapsImage maps;
  oracle.makeMaps(scene(), maps);
  const float peak = maps.frontiers[49 * 160 + 20];
  EXPECT_GT(peak, 0.6f);  // tau_front of the scorer
  EXPECT_LT(maps.frontiers[30 * 160 + 20], 0.05f);  // far from the band: nothing
  EXPECT_GT(maps.traversability[49 * 160 + 20], 0.0f);  // the traversable edge is soft now
  EXPECT_LT(maps.traversability[49 * 160 + 20], 1.0f);
}

TEST(OracleVision, MissedFrontiersDropWholeRegions) {
  OracleVisionParams p;
  p.frontier_radius = 0.0;
  p.missed_frontier_rate = 1.0;
  OracleVision all_missed(p);
  VisionMapsImage maps;
  all_missed.makeMaps(scene(), maps);
  EXPECT_EQ(sum(maps.frontiers), 0.0);

  p.missed_frontier_rate = 0.5;
  int one_region_dropped = 0;
  for (uint32_t seed = 0; seed < 20; ++seed) {
    p.seed = seed;
    OracleVision oracle(p);
    oracle.makeMaps(scene(), maps);
    const double left = maps.frontiers[49 * 160 + 20], right = maps.frontiers[49 * 160 + 120];
    // A region is kept or dropped whole: each piece is all 1 or all 0.
    EXPECT_EQ(left, maps.frontiers[49 * 160 + 60]);
    EXPECT_EQ(right, maps.frontiers[49 * 160 + 150]);
    one_region_dropped += (left != right);
  }
  EXPECT_GT(one_region_dropped, 3);
}

TEST(OracleVision, FalseFrontiersAndNoiseStayInTheUnitRangeAndAreSeeded) {
  const OracleVisionParams p = OracleVisionParams::preset("strong", 3);
  OracleVision a(p), b(p);
  VisionMapsImage ma, mb;
  a.makeMaps(scene(), ma);
  b.makeMaps(scene(), mb);
  EXPECT_EQ(ma.frontiers, mb.frontiers);
  EXPECT_EQ(ma.traversability, mb.traversability);
  for (float x : ma.frontiers) ASSERT_TRUE(x >= 0.0f && x <= 1.0f);
  for (float x : ma.traversability) ASSERT_TRUE(x >= 0.0f && x <= 1.0f);
  a.makeMaps(scene(), ma);  // a new frame draws new noise
  EXPECT_NE(ma.frontiers, mb.frontiers);
}

TEST(OracleVision, RejectsBadParameters) {
  EXPECT_THROW(OracleVisionParams::preset("extreme"), std::invalid_argument);
  OracleVisionParams p;
  p.missed_frontier_rate = 1.5;
  EXPECT_THROW(OracleVision{p}, std::invalid_argument);
  p = OracleVisionParams();
  p.blur_sigma = -1.0;
  EXPECT_THROW(OracleVision{p}, std::invalid_argument);
}

TEST(OracleVision, TheCorrelatedPresetPlacesItsErrorsOnlyWithTheView) {
  const OracleVisionParams p = OracleVisionParams::preset("correlated", 5);
  ASSERT_TRUE(p.correlated.has_value());
  // A frame whose lower half is ground 5 m ahead, the upper half ground 100 m ahead (beyond
  // the frontier range), frontier everywhere on it.
  CameraFrame f = scene();
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 160; ++u) {
      const size_t i = f.index(u, v);
      f.depth[i] = v < 50 ? 100.0f : 5.0f;
      f.label[i] = static_cast<uint8_t>(GroundClass::kGrass);
      f.instance[i] = -1;
      f.frontier[i] = 1;
      f.traversability[i] = 0.9f;
    }
  const PinholeCamera camera = PinholeCamera::fromFov(160, 100, 1.2);
  OracleVision with_view(p), without_view(p);
  VisionMapsImage a, b;
  with_view.makeMaps(f, camera, Eigen::Isometry3d::Identity(), 0.0, a);
  without_view.makeMaps(f, b);
  EXPECT_LT(a.frontiers[f.index(80, 10)], 0.05f);  // far: no frontier
  EXPECT_GT(a.frontiers[f.index(80, 90)], 0.5f);   // near: kept
  EXPECT_GT(b.frontiers[f.index(80, 10)], 0.5f);   // no view, no correlated errors
}
