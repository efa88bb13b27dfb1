#include <random>

#include <gtest/gtest.h>

#include "reference/brute_force_sdf.h"
#include "wildos_core/grid/signed_distance_field.h"

using wildos::SignedDistanceField;

namespace {
std::vector<uint8_t> randomRegion(int w, int h, double fill, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution in(fill);
  std::vector<uint8_t> region(static_cast<size_t>(w) * h);
  for (auto& c : region) c = in(rng);
  return region;
}

void expectMatchesReference(const std::vector<uint8_t>& region, int w, int h, bool border) {
  SignedDistanceField sdf;
  sdf.compute(region, w, h, 0.1, border);
  const auto ref = wildos::reference::bruteForceSdf(region, w, h, 0.1, border);
  for (int i = 0; i < w * h; ++i) ASSERT_NEAR(sdf.at(i), ref[i], 1e-4) << "cell " << i;
}
}  // namespace

TEST(SignedDistanceField, MatchesBruteForceOnRandomMaps) {
  for (uint32_t seed = 0; seed < 12; ++seed) {
    const double fill = 0.02 + 0.08 * (seed % 4);
    expectMatchesReference(randomRegion(37, 23, fill, seed), 37, 23, seed % 2 == 0);
  }
}

TEST(SignedDistanceField, MatchesBruteForceOnDenseRegions) {
  expectMatchesReference(randomRegion(31, 40, 0.7, 99), 31, 40, false);
  expectMatchesReference(randomRegion(31, 40, 0.9, 98), 31, 40, true);
}

TEST(SignedDistanceField, IsFarEverywhereForAnEmptyRegion) {
  SignedDistanceField sdf;
  sdf.compute(std::vector<uint8_t>(50, 0), 10, 5, 0.1, false);
  for (float v : sdf.values()) EXPECT_EQ(v, SignedDistanceField::kFar);
}

TEST(SignedDistanceField, BorderCountsAsRegionWhenAsked) {
  SignedDistanceField sdf;
  sdf.compute(std::vector<uint8_t>(9 * 9, 0), 9, 9, 0.5, true);
  EXPECT_FLOAT_EQ(sdf.at(4, 4), 2.5f);  // five cells to the ring beyond the grid
  EXPECT_FLOAT_EQ(sdf.at(0, 4), 0.5f);
}

TEST(SignedDistanceField, IsNegativeInsideTheRegion) {
  std::vector<uint8_t> region(11 * 11, 0);
  for (int y = 3; y <= 7; ++y)
    for (int x = 3; x <= 7; ++x) region[y * 11 + x] = 1;
  SignedDistanceField sdf;
  sdf.compute(region, 11, 11, 1.0, false);
  EXPECT_FLOAT_EQ(sdf.at(5, 5), -3.0f);
  EXPECT_FLOAT_EQ(sdf.at(3, 5), -1.0f);
  EXPECT_FLOAT_EQ(sdf.at(0, 5), 3.0f);
}

// Values and scratch are counted, and a second field of the same size allocates nothing.
TEST(SignedDistanceField, MemoryBytesCountsValuesAndScratch) {
  SignedDistanceField sdf;
  EXPECT_EQ(sdf.memoryBytes(), 0u);
  const int w = 64, h = 48;
  sdf.compute(randomRegion(w, h, 0.3, 7), w, h, 0.1, true);
  const size_t bytes = sdf.memoryBytes();
  // Values (float), the padded grid (byte) and two squared-distance grids (int32) at least.
  EXPECT_GE(bytes, size_t(w) * h * (sizeof(float) + 1 + 2 * sizeof(int32_t)));
  sdf.compute(randomRegion(w, h, 0.6, 8), w, h, 0.1, false);
  EXPECT_EQ(sdf.memoryBytes(), bytes);
}
