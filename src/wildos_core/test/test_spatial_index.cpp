#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "wildos_core/graph/spatial_index.h"

using wildos::SpatialIndex;

TEST(SpatialIndex, BoxQueryReturnsEveryPointInsideTheBox) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  SpatialIndex index(4.0);
  std::vector<Eigen::Vector2d> points;
  for (uint32_t i = 0; i < 2000; ++i) {
    points.emplace_back(coord(rng), coord(rng));
    index.insert(i, points.back());
  }
  for (int q = 0; q < 50; ++q) {
    const Eigen::Vector2d lo(coord(rng), coord(rng));
    const Eigen::Vector2d hi = lo + Eigen::Vector2d(q, 2 * q);
    std::vector<uint32_t> found;
    index.queryBox(lo, hi, found);
    for (uint32_t i = 0; i < points.size(); ++i) {
      const bool inside = (points[i].array() >= lo.array()).all() &&
                          (points[i].array() <= hi.array()).all();
      if (inside) {
        EXPECT_NE(std::find(found.begin(), found.end(), i), found.end()) << i;
      }
    }
  }
}

TEST(SpatialIndex, HugeBoxesWalkTheBucketsInstead) {
  SpatialIndex index(1.0);
  index.insert(1, {0.5, 0.5});
  index.insert(2, {-1e6, 3e5});
  std::vector<uint32_t> found;
  index.queryBox({-1e7, -1e7}, {1e7, 1e7}, found);
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<uint32_t>{1, 2}));
}

TEST(SpatialIndex, ErasedIdsAreNotReturned) {
  SpatialIndex index(2.0);
  index.insert(7, {-3.0, -3.0});
  index.insert(8, {-3.1, -3.1});
  index.erase(7, {-3.0, -3.0});
  std::vector<uint32_t> found;
  index.queryBox({-5, -5}, {0, 0}, found);
  EXPECT_EQ(found, std::vector<uint32_t>{8});
}
