// FrontierClusters: 8-connected components with centroid and size, small ones
// dropped, long ones tiled; the same partition as the O(n^2) union-find.
#include <random>

#include <gtest/gtest.h>

#include "wildos_octomap/frontier_clusters.h"
#include "wildos_octomap/frontier_clusters_naive.h"

using namespace wildos_octomap;

namespace {

constexpr double kRes = 0.1;
constexpr uint16_t kO = 32768;  // key of [0, 0.1)

std::vector<SliceKey> sorted(std::vector<SliceKey> k) {
  std::sort(k.begin(), k.end());
  k.erase(std::unique(k.begin(), k.end()), k.end());
  return k;
}

}  // namespace

TEST(FrontierClusters, ComponentsCentroidsAndSizes) {
  std::vector<SliceKey> keys;
  for (int i = 0; i < 10; ++i) keys.push_back({static_cast<uint16_t>(kO + i), kO});  // a row, x 0..1
  for (int i = 0; i < 10; ++i)  // a diagonal: 8-connected
    keys.push_back({static_cast<uint16_t>(kO + 100 + i), static_cast<uint16_t>(kO + 50 + i)});
  for (int i = 0; i < 3; ++i) keys.push_back({static_cast<uint16_t>(kO + 300 + i), kO});  // noise
  FrontierClusterParams p;
  p.min_cluster_size = 5;
  p.split_size = 0.0;
  const auto clusters = FrontierClusters(p).compute(sorted(keys), kRes);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size(), 10u);
  EXPECT_NEAR(clusters[0].centroid.x(), 0.5, 1e-9);  // centres 0.05 ... 0.95
  EXPECT_NEAR(clusters[0].centroid.y(), 0.05, 1e-9);
  EXPECT_EQ(clusters[1].size(), 10u);
  EXPECT_NEAR(clusters[1].centroid.x(), 10.5, 1e-9);
  EXPECT_NEAR(clusters[1].centroid.y(), 5.5, 1e-9);
  EXPECT_EQ(clusters[1].points.size(), clusters[1].keys.size());
}

TEST(FrontierClusters, LongFrontiersAreTiled) {
  std::vector<SliceKey> keys;
  for (int i = 0; i < 200; ++i) keys.push_back({static_cast<uint16_t>(kO + i), kO});  // 20 m
  FrontierClusterParams p;
  p.split_size = 5.0;
  const auto clusters = FrontierClusters(p).compute(keys, kRes);
  ASSERT_EQ(clusters.size(), 4u);  // x in [0, 20) m: four 5 m tiles of 50 voxels
  size_t total = 0;
  for (const auto& c : clusters) {
    total += c.size();
    EXPECT_EQ(c.size(), 50u);
  }
  EXPECT_EQ(total, 200u);
}

TEST(FrontierClusters, SamePartitionAsUnionFind) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> at(0, 60);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<SliceKey> keys;
    for (int i = 0; i < 400; ++i)
      keys.push_back({static_cast<uint16_t>(kO + at(rng)), static_cast<uint16_t>(kO + at(rng))});
    keys = sorted(keys);
    FrontierClusterParams p;
    p.min_cluster_size = static_cast<size_t>(trial % 4);
    p.split_size = trial % 2 ? 2.0 : 0.0;
    const auto fast = FrontierClusters(p).compute(keys, kRes);
    const auto naive = frontierClustersNaive(keys, kRes, p);
    ASSERT_EQ(fast.size(), naive.size()) << "trial " << trial;
    for (size_t c = 0; c < fast.size(); ++c) {
      EXPECT_EQ(fast[c].keys, naive[c].keys);
      EXPECT_TRUE(fast[c].centroid.isApprox(naive[c].centroid));
    }
  }
}
