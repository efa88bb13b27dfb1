#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_core/memory/retrospective_query.h"
#include "wildos_core/triangulation/goal_triangulator.h"

using namespace wildos;

namespace {

constexpr int kD = 32;

std::vector<float> axis(int a, float other = 0.f) {
  std::vector<float> v(kD, other);
  v[static_cast<size_t>(a)] = 1.f;
  return v;
}

// A remembered sighting: the camera at `origin` saw something of feature `f` along the
// ray to `target`, the bearing off by up to `noise` rad.
MemoryEntry sighting(const Eigen::Vector3d& origin, const Eigen::Vector3d& target, const std::vector<float>& f,
                     uint32_t node, double stamp, std::mt19937& rng, double noise = 0.003) {
  std::normal_distribution<double> n(0.0, noise);
  MemoryEntry e;
  e.node = node;
  e.stamp = stamp;
  e.origin = origin;
  e.direction = ((target - origin).normalized() + Eigen::Vector3d(n(rng), n(rng), n(rng))).normalized();
  e.distinctiveness = 0.5f;
  quantise(f, e.scale, e.code);
  return e;
}

// A drive along y = 0 with the golf cart at `cart` and a water tank at `tank`, seen every
// 2 m; trees (other features) in other directions on every frame.
VisualMemory drive(const Eigen::Vector3d& cart, int cart_views, const Eigen::Vector3d& tank, int tank_views,
                   std::mt19937& rng) {
  VisualMemory memory;
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector3d cam(2.0 * k, 0.0, 1.5);
    const uint32_t node = static_cast<uint32_t>(k);
    if (k < cart_views) memory.addEntry(sighting(cam, cart, axis(1), node, k, rng));
    if (k >= 30 - tank_views) memory.addEntry(sighting(cam, tank, axis(2), node, k, rng));
    for (int t = 0; t < 3; ++t) memory.addEntry(sighting(cam, {u(rng), 60.0 + u(rng), 3.0}, axis(5 + t), node, k, rng));
  }
  return memory;
}

RetrospectiveQueryParams params() {
  RetrospectiveQueryParams p;
  p.tau_sim = 0.5f;
  p.rays = rayIntersectionParams(GoalTriangulatorParams());
  return p;
}

}  // namespace

// The memory's best candidate is the triangulation's estimate from the same rays: the
// robust estimator run on them, and GoalTriangulator fed them as views (as the nodelet is).
TEST(RetrospectiveQuery, CandidatesMatchTheTriangulationOfTheSameRays) {
  std::mt19937 rng(1);
  const Eigen::Vector3d cart(25.0, 35.0, 1.0), tank(40.0, -30.0, 2.0);
  const VisualMemory memory = drive(cart, 12, tank, 5, rng);
  const RetrospectiveResult r = retrospectiveQuery(memory, axis(1, 0.05f), params());
  EXPECT_EQ(r.hits, 12u);
  ASSERT_EQ(r.candidates.size(), 1u);
  const MemoryCandidate& c = r.candidates[0];
  EXPECT_TRUE(c.confident);
  EXPECT_EQ(c.views, 12u);
  EXPECT_NEAR(c.baseline, 22.0, 1e-9);
  EXPECT_NEAR(c.similarity, 1.0 / std::sqrt(1.0 + 31 * 0.05 * 0.05), 0.01);  // the query is not quite the feature
  EXPECT_LT((c.point - cart).norm(), 1.0);

  std::vector<CentroidRay> rays;
  for (size_t i : c.entries) rays.push_back({memory.entries()[i]->origin, memory.entries()[i]->direction});
  const RayIntersection direct = robustRayIntersection(rays, params().rays);
  ASSERT_TRUE(direct.ok);
  EXPECT_LT((direct.point - c.point).norm(), 1e-9);
  EXPECT_LT((direct.covariance - c.covariance).norm(), 1e-9);

  GoalTriangulator triangulator;  // the live defaults: robust estimator
  for (size_t k = 0; k < c.rays.size(); ++k) {
    const RayView v = viewOfRay(c.rays[k]);
    ASSERT_TRUE(triangulator.addView(v.K, v.T_world_optical, v.mask, c.stamps[k]));
  }
  ASSERT_EQ(triangulator.activeEstimator(), TriangulationEstimator::kRobustRayIntersection);
  EXPECT_LT((*triangulator.estimate() - c.point).norm(), 1e-6);
  for (size_t k = 0; k < c.rays.size(); ++k)  // the view's centroid ray is the ray
    EXPECT_LT((triangulator.rays()[k].direction - c.rays[k].direction).norm(), 1e-9);
}

// Nothing in memory looks like the query: no hit, no candidate, and the search runs as
// without memory. An empty memory answers the same.
TEST(RetrospectiveQuery, AQueryWithNoMatchingEntryGivesNoCandidate) {
  std::mt19937 rng(2);
  const VisualMemory memory = drive({25, 35, 1}, 12, {40, -30, 2}, 5, rng);
  const RetrospectiveResult r = retrospectiveQuery(memory, axis(20), params());
  EXPECT_EQ(r.hits, 0u);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_TRUE(retrospectiveQuery(VisualMemory(), axis(1), params()).candidates.empty());
}

// Two objects that match the query: one candidate each, the better seen first.
TEST(RetrospectiveQuery, TwoSeenObjectsGiveTwoCandidatesRankedByEvidence) {
  std::mt19937 rng(3);
  const Eigen::Vector3d cart(25.0, 35.0, 1.0), tank(40.0, -30.0, 2.0);
  VisualMemory memory = drive(cart, 4, tank, 14, rng);
  std::vector<float> both(kD, 0.f);
  both[1] = both[2] = 1.f;  // cos 0.71 with each
  const RetrospectiveResult r = retrospectiveQuery(memory, both, params());
  EXPECT_EQ(r.hits, 18u);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_LT((r.candidates[0].point - tank).norm(), 1.0);
  EXPECT_LT((r.candidates[1].point - cart).norm(), 1.5);
  EXPECT_EQ(r.candidates[0].views, 14u);
  EXPECT_EQ(r.candidates[1].views, 4u);
  EXPECT_GT(r.candidates[0].evidence, r.candidates[1].evidence);
}

// Rays from cameras a metre apart fix no depth: a candidate, but not a confident one.
TEST(RetrospectiveQuery, AShortBaselineIsNotConfident) {
  std::mt19937 rng(4);
  VisualMemory memory;
  const Eigen::Vector3d cart(5.0, 60.0, 1.0);
  for (int k = 0; k < 5; ++k) memory.addEntry(sighting({0.3 * k, 0, 1.5}, cart, axis(1), 0, k, rng, 0.0005));
  const RetrospectiveResult r = retrospectiveQuery(memory, axis(1), params());
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_FALSE(r.candidates[0].confident);
  EXPECT_LT(r.candidates[0].baseline, 2.0);
}

TEST(RetrospectiveQuery, RefusesABadQueryOrParameters) {
  std::mt19937 rng(5);
  const VisualMemory memory = drive({25, 35, 1}, 6, {40, -30, 2}, 5, rng);
  EXPECT_THROW(retrospectiveQuery(memory, std::vector<float>(kD + 1, 1.f), params()), std::invalid_argument);
  EXPECT_THROW(retrospectiveQuery(memory, std::vector<float>(kD, 0.f), params()), std::invalid_argument);
  std::vector<float> nan = axis(1);
  nan[0] = std::nanf("");
  EXPECT_THROW(retrospectiveQuery(memory, nan, params()), std::invalid_argument);
  RetrospectiveQueryParams p = params();
  p.min_views = 1;
  EXPECT_THROW(retrospectiveQuery(memory, axis(1), p), std::invalid_argument);
}
