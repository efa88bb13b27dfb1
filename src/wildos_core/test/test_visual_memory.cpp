#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_core/memory/visual_memory.h"
#include "wildos_core/triangulation/triangulation_view.h"

using namespace wildos;

namespace {

std::vector<float> unitVector(std::mt19937& rng, int dim) {
  std::normal_distribution<float> n(0.f, 1.f);
  std::vector<float> v(static_cast<size_t>(dim));
  double s = 0.0;
  for (float& x : v) {
    x = n(rng);
    s += static_cast<double>(x) * x;
  }
  for (float& x : v) x = static_cast<float>(x / std::sqrt(s));
  return v;
}

std::vector<float> basis(int dim, int axis) {
  std::vector<float> v(static_cast<size_t>(dim), 0.f);
  v[static_cast<size_t>(axis)] = 1.f;
  return v;
}

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t d = 0; d < a.size(); ++d) {
    ab += static_cast<double>(a[d]) * b[d];
    aa += static_cast<double>(a[d]) * a[d];
    bb += static_cast<double>(b[d]) * b[d];
  }
  return ab / std::sqrt(aa * bb);
}

// A level camera at `position` looking along +x of the world (optical z forward, x right, y down).
Eigen::Isometry3d levelCamera(const Eigen::Vector3d& position) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1,  //
      -1, 0, 0,           //
      0, -1, 0;
  T.translation() = position;
  return T;
}

// A feature map of h x w patches (D), every patch `fill`, with patches set by `paint`.
struct Grid {
  int h, w, dim;
  std::vector<float> data;
  Grid(int h_, int w_, const std::vector<float>& fill) : h(h_), w(w_), dim(static_cast<int>(fill.size())) {
    for (int i = 0; i < h * w; ++i) data.insert(data.end(), fill.begin(), fill.end());
  }
  void paint(int x, int y, const std::vector<float>& f) {
    std::copy(f.begin(), f.end(), data.begin() + (static_cast<size_t>(y) * w + x) * dim);
  }
  MemoryFrame frame(const Eigen::Isometry3d& T, int image_w = 160, int image_h = 128) const {
    MemoryFrame m;
    m.height = h;
    m.width = w;
    m.dim = dim;
    m.data = data.data();
    m.K << 100, 0, image_w / 2.0, 0, 100, image_h / 2.0, 0, 0, 1;
    m.image_width = image_w;
    m.image_height = image_h;
    m.T_world_optical = T;
    return m;
  }
};

}  // namespace

// The object's patches make one entry whose ray passes through their pixel centroid; the
// uniform background is the least distinctive and comes last.
TEST(VisualMemory, PoolsAFrameIntoItsMostDistinctiveRegions) {
  const int D = 16;
  Grid g(8, 10, basis(D, 0));
  const std::vector<float> object = basis(D, 1);
  for (int y = 2; y <= 3; ++y)
    for (int x = 6; x <= 7; ++x) g.paint(x, y, object);
  std::vector<float> shrub = basis(D, 0);  // a little like the background
  shrub[2] = 1.0f;  // cos 0.71 with the background: below cluster_cosine, its own region
  g.paint(1, 6, shrub);
  VisualMemoryParams p;
  p.entries_per_view = 2;
  VisualMemory memory(p);
  const Eigen::Isometry3d T = levelCamera({1.0, 2.0, 1.5});
  ASSERT_EQ(memory.addFrame(7, 3.5, g.frame(T)), 2u);
  const auto entries = memory.entries();
  ASSERT_EQ(entries.size(), 2u);
  const MemoryEntry& e = *entries[0];
  EXPECT_EQ(e.node, 7u);
  EXPECT_EQ(e.stamp, 3.5);
  EXPECT_EQ(e.patches, 4u);
  EXPECT_GT(cosine(e.feature(), object), 0.999);
  // Patches 16 px wide: columns 6-7 centre at u = 111.5, rows 2-3 at v = 47.5.
  const CentroidRay expected = centroidRay(g.frame(T).K, T, {Eigen::Vector2f(111.5f, 47.5f)});
  EXPECT_LT((e.direction - expected.direction).norm(), 1e-6);
  EXPECT_LT((e.origin - T.translation()).norm(), 1e-12);
  EXPECT_EQ(entries[1]->patches, 1u);  // the shrub, not the background
  EXPECT_GT(cosine(entries[1]->feature(), shrub), 0.999);
  EXPECT_GT(e.distinctiveness, entries[1]->distinctiveness);
  EXPECT_TRUE(std::isnan(e.depth));  // no ground height given
}

// With the ground's height known, a region standing on it gets the depth of its foot.
TEST(VisualMemory, FlatGroundGivesTheDepthOfARegionStandingOnTheGround) {
  const int D = 8;
  // 1 px patches (image = grid) so that the foot is exact to a pixel.
  Grid g(120, 160, basis(D, 0));
  const double range = 12.0, cam_z = 1.5;
  // The object's foot at v = cy + f * cam_z / range = 60 + 100 * 1.5 / 12 = 72.5: rows up to 72 (bottom edge 72.5).
  for (int y = 60; y <= 72; ++y)
    for (int x = 78; x <= 81; ++x) g.paint(x, y, basis(D, 3));
  MemoryFrame f = g.frame(levelCamera({0, 0, cam_z}), 160, 120);
  f.ground_z = 0.0;
  VisualMemoryParams p;
  p.entries_per_view = 1;
  VisualMemory memory(p);
  memory.addFrame(1, 0.0, f);
  ASSERT_EQ(memory.size(), 1u);
  const MemoryEntry& e = *memory.entries()[0];
  ASSERT_FALSE(std::isnan(e.depth));
  // Horizontal reach of the point at that depth on the centroid ray: the object's range.
  EXPECT_NEAR(e.depth * e.direction.head<2>().norm(), range, 0.2);
}

namespace {

// The caps, written plainly: after each insert drop the node's least distinctive above
// the per-node cap, then the mission's least distinctive while over budget.
struct ReferenceCaps {
  struct Item {
    uint32_t node;
    float distinctiveness;
    uint64_t id;
  };
  VisualMemoryParams p;
  size_t entry_bytes;
  std::vector<Item> items;
  uint64_t next = 0;
  void add(uint32_t node, float distinct) {
    items.push_back({node, distinct, next++});
    auto least = [&](auto pred) {
      auto best = items.end();
      for (auto it = items.begin(); it != items.end(); ++it)
        if (pred(*it) && (best == items.end() || std::make_pair(it->distinctiveness, it->id) <
                                                     std::make_pair(best->distinctiveness, best->id)))
          best = it;
      return best;
    };
    auto count = [&](uint32_t n) { return std::count_if(items.begin(), items.end(), [&](const Item& i) { return i.node == n; }); };
    while (static_cast<size_t>(count(node)) > p.max_entries_per_node) items.erase(least([&](const Item& i) { return i.node == node; }));
    auto budget = [&] {
      std::vector<uint32_t> nodes;
      for (const Item& i : items) nodes.push_back(i.node);
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      const size_t b = nodes.size() * p.bytes_per_node;
      return p.max_total_bytes > 0 ? std::min(b, p.max_total_bytes) : b;
    };
    while (!items.empty() && items.size() * entry_bytes > budget()) items.erase(least([](const Item&) { return true; }));
  }
};

MemoryEntry randomEntry(std::mt19937& rng, int dim, uint32_t node, double stamp) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  MemoryEntry e;
  e.node = node;
  e.stamp = stamp;
  e.origin = Eigen::Vector3d(u(rng) * 100, u(rng) * 100, 1.5);
  e.direction = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
  e.depth = u(rng) < 0.5f ? std::numeric_limits<float>::quiet_NaN() : 1.f + 30.f * u(rng);
  e.distinctiveness = u(rng);
  e.patches = static_cast<uint16_t>(1 + rng() % 50);
  quantise(unitVector(rng, dim), e.scale, e.code);
  return e;
}

}  // namespace

// Over a long drive the memory never exceeds its per-node cap nor its average budget
// (default 4 kB per node), and it keeps exactly what the plain reference keeps.
TEST(VisualMemory, StaysWithinItsBudgetDroppingTheLeastDistinctiveFirst) {
  const int D = 384;
  std::mt19937 rng(5);
  VisualMemoryParams p;  // defaults: 24 per node, 4096 bytes per node on average
  VisualMemory memory(p);
  ReferenceCaps ref{p, entryBytes(D), {}, 0};
  for (int k = 0; k < 3000; ++k) {
    const uint32_t node = static_cast<uint32_t>(k / 30);  // 30 entries seen from each node
    MemoryEntry e = randomEntry(rng, D, node, k);
    ref.add(node, e.distinctiveness);
    memory.addEntry(e);
    ASSERT_LE(memory.bytes(), memory.budgetBytes());
    ASSERT_LE(memory.bytes(), 4096 * memory.nodes());
  }
  ASSERT_EQ(memory.size(), ref.items.size());
  const auto kept = memory.entries();
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i]->node, ref.items[i].node);
    EXPECT_EQ(kept[i]->distinctiveness, ref.items[i].distinctiveness);
  }
  EXPECT_GT(memory.size(), 500u);  // the budget holds ~9 of these per node: not all dropped

  // A mission-wide cap below the average budget wins.
  p.max_total_bytes = 20 * entryBytes(D);
  VisualMemory capped(p);
  for (int k = 0; k < 300; ++k) capped.addEntry(randomEntry(rng, D, static_cast<uint32_t>(k), k));
  EXPECT_EQ(capped.size(), 20u);
}

// 8-bit codes with a per-entry scale: the cosine with a query moves by less than 0.01 from
// the fp32 cosine (D = 384 and 1152, spread and peaky features), and similarities() equals
// the cosine of the decoded features.
TEST(VisualMemory, QuantisationKeepsTheCosineWithinItsStatedError) {
  constexpr double kStatedError = 0.01;
  std::mt19937 rng(11);
  for (int D : {384, 1152}) {
    VisualMemory memory;
    std::vector<std::vector<float>> originals;
    for (int k = 0; k < 200; ++k) {
      std::vector<float> f = unitVector(rng, D);
      if (k % 4 == 0) {  // peaky: one channel dominates, the scale is large
        f[static_cast<size_t>(k % D)] += 3.f;
        double s = 0.0;
        for (float v : f) s += static_cast<double>(v) * v;
        for (float& v : f) v = static_cast<float>(v / std::sqrt(s));
      }
      MemoryEntry e = randomEntry(rng, D, static_cast<uint32_t>(k), k);
      quantise(f, e.scale, e.code);
      originals.push_back(f);
      memory.addEntry(e);
    }
    ASSERT_EQ(memory.size(), originals.size());
    double worst = 0.0;
    for (int q = 0; q < 20; ++q) {
      // Queries near some entries (cosine ~0.5-0.9) and random ones.
      std::vector<float> query = unitVector(rng, D);
      if (q % 2 == 0)
        for (size_t d = 0; d < query.size(); ++d) query[d] = query[d] * 0.5f + originals[static_cast<size_t>(q)][d];
      const std::vector<float> sims = memory.similarities(query);
      const auto entries = memory.entries();
      for (size_t i = 0; i < sims.size(); ++i) {
        worst = std::max(worst, std::abs(sims[i] - cosine(originals[i], query)));
        EXPECT_NEAR(sims[i], cosine(entries[i]->feature(), query), 1e-5);  // the naive decode
      }
    }
    EXPECT_LT(worst, kStatedError) << "D = " << D;
  }
}

// Every field survives a save and a load; cut, foreign and future files are refused with
// the memory left as it was.
TEST(VisualMemory, SavesAndLoadsFieldByField) {
  const int D = 64;
  std::mt19937 rng(3);
  VisualMemory memory;
  for (int k = 0; k < 40; ++k) memory.addEntry(randomEntry(rng, D, static_cast<uint32_t>(k / 3), 0.25 * k));
  const std::string path = (std::filesystem::temp_directory_path() / ("vmem_test_" + std::to_string(::getpid()))).string();
  memory.save(path);
  VisualMemory loaded;
  ASSERT_TRUE(loaded.loadIfExists(path));
  ASSERT_EQ(loaded.size(), memory.size());
  EXPECT_EQ(loaded.dim(), D);
  EXPECT_EQ(loaded.nodes(), memory.nodes());
  const auto a = memory.entries(), b = loaded.entries();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]->node, b[i]->node);
    EXPECT_EQ(a[i]->stamp, b[i]->stamp);
    EXPECT_EQ(a[i]->origin, b[i]->origin);
    EXPECT_LT((a[i]->direction - b[i]->direction).norm(), 1e-6);  // stored as float
    EXPECT_TRUE(a[i]->depth == b[i]->depth || (std::isnan(a[i]->depth) && std::isnan(b[i]->depth)));
    EXPECT_EQ(a[i]->distinctiveness, b[i]->distinctiveness);
    EXPECT_EQ(a[i]->patches, b[i]->patches);
    EXPECT_EQ(a[i]->scale, b[i]->scale);
    EXPECT_EQ(a[i]->code, b[i]->code);
    EXPECT_EQ(a[i]->code_norm, b[i]->code_norm);
  }

  std::stringstream whole;
  memory.write(whole);
  const std::string bytes = whole.str();
  VisualMemory keep;
  keep.addEntry(randomEntry(rng, D, 99, 0.0));
  for (size_t cut : {size_t(3), size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    std::stringstream in(bytes.substr(0, cut));
    EXPECT_THROW(keep.read(in), std::runtime_error) << "cut at " << cut;
    EXPECT_EQ(keep.size(), 1u);
  }
  std::string future = bytes;
  future[8] = 2;  // version 2
  std::stringstream in(future);
  EXPECT_THROW(keep.read(in), std::runtime_error);
  std::stringstream foreign("wildos_navgraph 2\nnext_id 0\nend 0 0\n");
  EXPECT_THROW(keep.read(foreign), std::runtime_error);
  EXPECT_EQ(keep.size(), 1u);
  // A graph saved before the memory existed has no file beside it: nothing to load.
  EXPECT_FALSE(keep.loadIfExists(memoryPathFor(path + "_none")));
  EXPECT_EQ(keep.size(), 1u);
  std::filesystem::remove(path);
}

// NaN features, all-zero patches, a D other than the memory's and a bad pose are refused
// with the reason, and the memory is unchanged.
TEST(VisualMemory, RefusesBadFramesAndQueries) {
  const int D = 8;
  Grid g(4, 5, basis(D, 0));
  g.paint(2, 2, basis(D, 4));
  VisualMemory memory;
  const Eigen::Isometry3d T = levelCamera({0, 0, 1.5});
  ASSERT_GT(memory.addFrame(1, 0.0, g.frame(T)), 0u);
  const size_t n = memory.size();

  Grid nan = g;
  nan.data[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(memory.addFrame(1, 1.0, nan.frame(T)), std::invalid_argument);
  Grid zero = g;
  zero.paint(0, 0, std::vector<float>(D, 0.f));
  EXPECT_THROW(memory.addFrame(1, 1.0, zero.frame(T)), std::invalid_argument);
  Grid wider(4, 5, basis(D + 1, 0));
  EXPECT_THROW(memory.addFrame(1, 1.0, wider.frame(T)), std::invalid_argument);
  Eigen::Isometry3d skew = T;
  skew.linear()(0, 0) = 2.0;
  EXPECT_THROW(memory.addFrame(1, 1.0, g.frame(skew)), std::invalid_argument);
  MemoryFrame empty = g.frame(T);
  empty.data = nullptr;
  EXPECT_THROW(memory.addFrame(1, 1.0, empty), std::invalid_argument);
  EXPECT_EQ(memory.size(), n);

  EXPECT_THROW(memory.similarities(std::vector<float>(D + 1, 1.f)), std::invalid_argument);
  EXPECT_THROW(memory.similarities(std::vector<float>(D, 0.f)), std::invalid_argument);
  std::vector<float> q(D, 1.f);
  q[1] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(memory.similarities(q), std::invalid_argument);
  MemoryEntry bad = *memory.entries()[0];
  bad.code.push_back(1);
  EXPECT_THROW(memory.addEntry(bad), std::invalid_argument);
  EXPECT_THROW(VisualMemory(VisualMemoryParams{0}), std::invalid_argument);
  EXPECT_EQ(memory.size(), n);
}
