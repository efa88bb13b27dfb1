#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_core/scoring/min_cost_image_path.h"

using namespace wildos;

namespace {

const float kInf = std::numeric_limits<float>::infinity();

struct Grid {
  int h, w;
  std::vector<uint8_t> kind;
  std::vector<float> weight;
};

Grid randomGrid(uint32_t seed, int h, int w, double blocked, double sinks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Grid g{h, w, std::vector<uint8_t>(size_t(h) * w), std::vector<float>(size_t(h) * w)};
  for (size_t i = 0; i < g.kind.size(); ++i) {
    const double x = U(rng);
    g.kind[i] = x < blocked ? MinCostImagePath::kBlocked
                : x < blocked + sinks ? MinCostImagePath::kSink
                                      : MinCostImagePath::kPassable;
    g.weight[i] = float(1.0 / (0.1 + U(rng) + 1e-3));
  }
  return g;
}

void load(MinCostImagePath& m, const Grid& g) {
  m.reset(g.h, g.w);
  for (int r = 0; r < g.h; ++r)
    for (int c = 0; c < g.w; ++c)
      m.setCell(r, c, g.kind[size_t(r) * g.w + c], g.weight[size_t(r) * g.w + c]);
}

// Bellman-Ford over the same rules, written independently.
std::vector<double> bellmanFord(const Grid& g, int sr, int sc) {
  std::vector<double> d(g.kind.size(), std::numeric_limits<double>::infinity());
  d[size_t(sr) * g.w + sc] = 0.0;
  auto kind = [&](int r, int c) {
    return (r < 0 || c < 0 || r >= g.h || c >= g.w) ? MinCostImagePath::kBlocked
                                                     : g.kind[size_t(r) * g.w + c];
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int r = 0; r < g.h; ++r)
      for (int c = 0; c < g.w; ++c) {
        const double dr0 = d[size_t(r) * g.w + c];
        const bool source = r == sr && c == sc;
        if (!std::isfinite(dr0) || (!source && kind(r, c) != MinCostImagePath::kPassable))
          continue;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            if ((dr == 0 && dc == 0) || kind(r + dr, c + dc) == MinCostImagePath::kBlocked) continue;
            if (dr && dc && (kind(r + dr, c) != MinCostImagePath::kPassable ||
                             kind(r, c + dc) != MinCostImagePath::kPassable))
              continue;
            const size_t j = size_t(r + dr) * g.w + c + dc;
            const double nd = dr0 + (dr && dc ? std::sqrt(2.0) : 1.0) * g.weight[j];
            if (nd < d[j] - 1e-12) {
              d[j] = nd;
              changed = true;
            }
          }
      }
  }
  return d;
}

auto always = [](auto&&...) { return true; };

}  // namespace

TEST(MinCostImagePath, MatchesBellmanFordOnRandomGrids) {
  MinCostImagePath m;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const Grid g = randomGrid(seed, 17 + int(seed % 5), 23 + int(seed % 7), 0.25, 0.05);
    load(m, g);
    const int sr = int(seed * 7) % g.h, sc = int(seed * 11) % g.w;
    m.run(m.index(sr, sc), always, always);
    const auto expected = bellmanFord(g, sr, sc);
    for (int r = 0; r < g.h; ++r)
      for (int c = 0; c < g.w; ++c) {
        const double e = expected[size_t(r) * g.w + c];
        const float got = m.cost(m.index(r, c));
        if (std::isinf(e))
          EXPECT_TRUE(std::isinf(got)) << "seed " << seed << " (" << r << ", " << c << ")";
        else
          EXPECT_NEAR(got, e, 1e-4 * (1.0 + e)) << "seed " << seed << " (" << r << ", " << c << ")";
      }
  }
}

TEST(MinCostImagePath, StepsCostLengthTimesTheWeightOfTheCellEntered) {
  MinCostImagePath m;
  m.reset(3, 4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.setCell(r, c, MinCostImagePath::kPassable, c == 3 ? 5.0f : 1.0f);
  m.run(m.index(0, 0), always, always);
  EXPECT_FLOAT_EQ(m.cost(m.index(0, 0)), 0.0f);
  EXPECT_FLOAT_EQ(m.cost(m.index(0, 2)), 2.0f);
  EXPECT_FLOAT_EQ(m.cost(m.index(1, 1)), std::sqrt(2.0f));
  EXPECT_FLOAT_EQ(m.cost(m.index(2, 2)), 2.0f * std::sqrt(2.0f));
  EXPECT_FLOAT_EQ(m.cost(m.index(0, 3)), 2.0f + 5.0f);
}

TEST(MinCostImagePath, ADiagonalBarrierOneCellThickStaysClosed) {
  // Passable everywhere except the anti-diagonal r + c = 4 of a 5 x 5 grid.
  MinCostImagePath m;
  m.reset(5, 5);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      m.setCell(r, c, r + c == 4 ? MinCostImagePath::kBlocked : MinCostImagePath::kPassable, 1.0f);
  m.run(m.index(0, 0), always, always);
  EXPECT_TRUE(std::isfinite(m.cost(m.index(1, 2))));
  EXPECT_TRUE(std::isinf(m.cost(m.index(2, 3))));  // corner cutting would reach it
  EXPECT_TRUE(std::isinf(m.cost(m.index(4, 4))));
}

TEST(MinCostImagePath, LeavesABlockedSourceButNeverASink) {
  MinCostImagePath m;
  m.reset(1, 5);
  m.setCell(0, 0, MinCostImagePath::kPassable, 1.0f);
  m.setCell(0, 2, MinCostImagePath::kPassable, 1.0f);
  m.setCell(0, 3, MinCostImagePath::kSink, 1.0f);
  m.setCell(0, 4, MinCostImagePath::kPassable, 1.0f);
  m.run(m.index(0, 1), always, always);  // (0, 1) is blocked
  EXPECT_FLOAT_EQ(m.cost(m.index(0, 0)), 1.0f);
  EXPECT_FLOAT_EQ(m.cost(m.index(0, 3)), 2.0f);  // entered
  EXPECT_TRUE(std::isinf(m.cost(m.index(0, 4))));  // not through the sink
}

TEST(MinCostImagePath, ReportsMarkedCellsInCostOrderAndStopsWhenAsked) {
  MinCostImagePath m;
  const Grid g = randomGrid(3, 30, 40, 0.1, 0.0);
  load(m, g);
  for (int c = 0; c < 40; c += 3) m.mark(m.index(29, c));
  std::vector<float> costs;
  float last_bound = -1.0f;
  bool bounds_ok = true;
  m.run(m.index(0, 0),
        [&](int, float cost) {
          costs.push_back(cost);
          return true;
        },
        [&](float lower_bound) {
          bounds_ok = bounds_ok && lower_bound > last_bound;
          last_bound = lower_bound;
          return true;
        });
  EXPECT_TRUE(bounds_ok);
  ASSERT_GT(costs.size(), 3u);
  // Settled in bucket order: never more than one bucket (< cheapest step) out of order.
  const float w_min = m.minWeight();
  for (size_t i = 1; i < costs.size(); ++i) EXPECT_GE(costs[i], costs[i - 1] - w_min);
  const size_t all = m.settledCount();
  int reported = 0;
  m.run(m.index(0, 0), [&](int, float) { return ++reported < 2; }, always);
  EXPECT_EQ(reported, 2);
  EXPECT_LT(m.settledCount(), all);
}

TEST(MinCostImagePath, RejectsBadCellsAndSources) {
  MinCostImagePath m;
  EXPECT_THROW(m.reset(0, 3), std::invalid_argument);
  m.reset(2, 3);
  EXPECT_THROW(m.setCell(2, 0, MinCostImagePath::kPassable, 1.0f), std::invalid_argument);
  EXPECT_THROW(m.setCell(0, 0, MinCostImagePath::kPassable, 0.0f), std::invalid_argument);
  EXPECT_THROW(m.setCell(0, 0, MinCostImagePath::kPassable, kInf), std::invalid_argument);
  EXPECT_THROW(m.setCell(0, 0, 7, 1.0f), std::invalid_argument);
  EXPECT_THROW(m.run(0, always, always), std::invalid_argument);  // the border
  EXPECT_THROW(m.run(int(m.numIndices()), always, always), std::invalid_argument);
}
