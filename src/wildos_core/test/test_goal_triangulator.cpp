#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "triangulation_scenario.h"
#include "wildos_core/triangulation/goal_triangulator.h"
#include "wildos_core/triangulation/reference_goal_triangulator.h"

using namespace wildos;
using namespace wildos::testing;

namespace {

GoalTriangulatorParams withEstimator(TriangulationEstimator e) {
  GoalTriangulatorParams p;
  p.estimator = e;
  return p;
}

template <class Triangulator>
void feed(Triangulator& t, const Scenario& sc) {
  for (const SyntheticView& v : sc.views) t.addView(v.K, v.T_world_optical, v.mask, v.stamp);
}

double relativeError(const GoalTriangulator& t, const Scenario& sc) {
  return (*t.estimate() - sc.object).norm() / sc.range;
}

// Signed depth error: distance from the path midpoint to the estimate minus the
// range, over the range (negative: pulled toward the cameras).
double depthBias(const GoalTriangulator& t, const Scenario& sc) {
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (const SyntheticView& v : sc.views) mid += v.T_world_optical.translation();
  mid /= double(sc.views.size());
  Eigen::Vector3d flat_est = *t.estimate() - mid, flat_obj = sc.object - mid;
  return (flat_est.norm() - flat_obj.norm()) / sc.range;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Errors {
  std::vector<double> paper, robust, paper_depth, robust_depth;
};

// Trials of the target distribution at one range, every other one with a
// false-positive view; both estimators see the same views.
Errors trialsAt(double range, int trials, uint32_t seed) {
  std::mt19937 rng(seed);
  Errors e;
  for (int i = 0; i < trials; ++i) {
    const Scenario sc = makeScenario(randomScenarioParams(rng, range, i % 2 == 1), rng);
    GoalTriangulator paper(withEstimator(TriangulationEstimator::kRayWeightedMean));
    GoalTriangulator robust(withEstimator(TriangulationEstimator::kRobustRayIntersection));
    feed(paper, sc);
    feed(robust, sc);
    e.paper.push_back(relativeError(paper, sc));
    e.robust.push_back(relativeError(robust, sc));
    e.paper_depth.push_back(depthBias(paper, sc));
    e.robust_depth.push_back(depthBias(robust, sc));
  }
  return e;
}

}  // namespace

// The literal estimator's pull toward the cameras, and ours, side by side.
TEST(GoalTriangulator, AccuracyTableLiteralVersusRobust) {
  std::printf("\n  synthetic views: 4-12 views, baseline <= 25 m, path 30-150 deg off the line of sight,\n"
              "  0.5 deg mask noise, odometry noise; every other trial has one false-positive view\n"
              "  |error| / range (median) and signed depth error / range (median; < 0: toward the cameras)\n");
  std::printf("  %7s %6s | %10s %10s | %10s %10s %10s\n", "range", "trials", "Alg.7 err", "Alg.7 depth",
              "ours err", "ours depth", "ours p90");
  std::vector<double> all_paper, all_robust, all_paper_depth;
  for (double range : {30.0, 45.0, 60.0, 75.0, 90.0}) {
    const Errors e = trialsAt(range, 60, 1000 + uint32_t(range));
    all_paper.insert(all_paper.end(), e.paper.begin(), e.paper.end());
    all_robust.insert(all_robust.end(), e.robust.begin(), e.robust.end());
    all_paper_depth.insert(all_paper_depth.end(), e.paper_depth.begin(), e.paper_depth.end());
    std::vector<double> sorted = e.robust;
    std::sort(sorted.begin(), sorted.end());
    std::printf("  %5.0f m %6zu | %9.1f %% %9.1f %% | %9.1f %% %9.1f %% %9.1f %%\n", range, e.paper.size(),
                100 * median(e.paper), 100 * median(e.paper_depth), 100 * median(e.robust),
                100 * median(e.robust_depth), 100 * sorted[sorted.size() * 9 / 10]);
    EXPECT_LE(median(e.robust), 0.10) << "range " << range;
    // The literal pull toward the cameras (at 30 m the depth range's far half balances it).
    if (range >= 45.0) {
      EXPECT_LT(median(e.paper_depth), -0.1) << "range " << range;
    }
  }
  std::printf("  %7s %6zu | %9.1f %% %9.1f %% | %9.1f %%\n", "30-90 m", all_paper.size(), 100 * median(all_paper),
              100 * median(all_paper_depth), 100 * median(all_robust));
  EXPECT_LE(median(all_robust), 0.10);
  EXPECT_GE(median(all_paper), 0.2);
}

// More views along the same drive (1.25 m apart, so each is kept): the error shrinks.
TEST(GoalTriangulator, ErrorShrinksAsViewsAreAdded) {
  const std::vector<size_t> counts = {3, 5, 10, 20};
  std::vector<std::vector<double>> errors(counts.size()), paper_errors(counts.size());
  std::mt19937 rng(77);
  for (int trial = 0; trial < 40; ++trial) {
    ScenarioParams p;
    p.range = 60.0;
    p.num_views = 20;
    p.baseline = 19 * 1.25;
    p.path_angle = std::uniform_real_distribution<double>(45 * kDeg, 135 * kDeg)(rng);
    const Scenario sc = makeScenario(p, rng);
    GoalTriangulator robust(withEstimator(TriangulationEstimator::kRobustRayIntersection));
    GoalTriangulator paper(withEstimator(TriangulationEstimator::kRayWeightedMean));
    size_t next = 0;
    for (size_t i = 0; i < sc.views.size(); ++i) {
      const SyntheticView& v = sc.views[i];
      ASSERT_TRUE(robust.addView(v.K, v.T_world_optical, v.mask, v.stamp));
      paper.addView(v.K, v.T_world_optical, v.mask, v.stamp);
      if (next < counts.size() && i + 1 == counts[next]) {
        errors[next].push_back(relativeError(robust, sc));
        paper_errors[next].push_back(relativeError(paper, sc));
        ++next;
      }
    }
  }
  std::printf("\n  range 60 m, views 1.25 m apart: median |error| / range\n  %6s %10s %10s\n", "views",
              "Alg.7", "ours");
  for (size_t k = 0; k < counts.size(); ++k)
    std::printf("  %6zu %9.1f %% %9.1f %%\n", counts[k], 100 * median(paper_errors[k]), 100 * median(errors[k]));
  for (size_t k = 1; k < counts.size(); ++k) EXPECT_LT(median(errors[k]), median(errors[k - 1])) << counts[k];
  EXPECT_LE(median(errors.back()), 0.05);
}

// One extra view whose mask lies on something else moves our estimate by less
// than 0.5 % of the range (the Tukey cut-off gives it no weight), in every trial.
TEST(GoalTriangulator, OneFalsePositiveViewBarelyMovesTheEstimate) {
  std::mt19937 rng(5);
  std::vector<double> moved_paper, moved_robust;
  for (int trial = 0; trial < 40; ++trial) {
    ScenarioParams p = randomScenarioParams(rng, 60.0, false);
    const Scenario sc = makeScenario(p, rng);
    // The false positive is seen from 1.5 m beside the middle view.
    const SyntheticView& mid = sc.views[sc.views.size() / 2];
    SyntheticView fp = mid;
    fp.T_world_optical.translation() += mid.T_world_optical.linear() * Eigen::Vector3d(1.5, 0.0, 0.0);
    const Eigen::Vector3d px = projectObject(fp.T_world_optical, sc.object, p.object_radius, p.camera);
    fp.mask = falsePositiveMask(px.x(), p.camera, rng);
    for (auto e : {TriangulationEstimator::kRayWeightedMean, TriangulationEstimator::kRobustRayIntersection}) {
      GoalTriangulatorParams params = withEstimator(e);
      params.min_view_distance = 0.5;
      GoalTriangulator clean(params), dirty(params);
      feed(clean, sc);
      feed(dirty, sc);
      ASSERT_TRUE(dirty.addView(fp.K, fp.T_world_optical, fp.mask, 99.0));
      const double moved = (*dirty.estimate() - *clean.estimate()).norm() / sc.range;
      (e == TriangulationEstimator::kRayWeightedMean ? moved_paper : moved_robust).push_back(moved);
    }
  }
  std::printf("\n  one false-positive view added: estimate moved / range, median and max\n"
              "  Alg.7 %.2f %% / %.2f %%, ours %.4f %% / %.4f %%\n",
              100 * median(moved_paper), 100 * *std::max_element(moved_paper.begin(), moved_paper.end()),
              100 * median(moved_robust), 100 * *std::max_element(moved_robust.begin(), moved_robust.end()));
  for (double m : moved_robust) EXPECT_LT(m, 0.005);
}

// The incremental weights equal the literal recomputation, before and after the
// view cap (oldest views dropped), for both estimators.
void expectSameAsReference(GoalTriangulatorParams params, int views, int check_every) {
  std::mt19937 rng(3);
  ScenarioParams sp;
  sp.false_positive = true;
  const Scenario sc = circleScenario(80.0, views, sp, rng);  // views 1.3 m apart
  GoalTriangulator fast(params);
  ReferenceGoalTriangulator slow(params);
  for (int i = 0; i < views; ++i) {
    const SyntheticView& v = sc.views[size_t(i)];
    const bool kept = fast.addView(v.K, v.T_world_optical, v.mask, v.stamp);
    ASSERT_EQ(kept, slow.addView(v.K, v.T_world_optical, v.mask, v.stamp));
    ASSERT_EQ(fast.numViews(), slow.numViews());
    if (i % check_every != check_every - 1 && i != views - 1) continue;
    const double scale = 1.0 + fast.estimate()->norm();
    EXPECT_LT((*fast.estimate() - *slow.estimate()).norm(), 1e-9 * scale) << "view " << i;
    EXPECT_LT((*fast.rayWeightedMean() - *slow.rayWeightedMean()).norm(), 1e-9 * scale) << "view " << i;
    EXPECT_LT((*fast.spread() - *slow.spread()).norm(), 1e-7 * (1.0 + slow.spread()->norm())) << "view " << i;
    // Same particles (the ring's slot order rotated to oldest first) and weights.
    const size_t n = fast.particles().size(), N_p = params.N_p;
    ASSERT_EQ(n, slow.particles().size());
    const size_t oldest_slot = (fast.numViews() == params.max_views) ? (size_t(i + 1) % params.max_views) : 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t fk = (oldest_slot * N_p + k) % n;
      ASSERT_EQ(fast.particles()[fk], slow.particles()[k]) << k;
      ASSERT_NEAR(fast.weights()[fk], slow.weights()[k], 1e-9 * slow.weights()[k]) << k;
    }
  }
  EXPECT_EQ(fast.numViews(), std::min<size_t>(size_t(views), params.max_views));
}

TEST(GoalTriangulator, IncrementalEqualsLiteralAcrossTheCap) {
  for (auto e : {TriangulationEstimator::kRayWeightedMean, TriangulationEstimator::kRobustRayIntersection}) {
    GoalTriangulatorParams p = withEstimator(e);
    p.N_p = 100;
    p.max_views = 40;
    expectSameAsReference(p, 150, 7);  // the cap is reached at view 40, then 110 evictions
  }
}

TEST(GoalTriangulator, IncrementalEqualsLiteralAtTheDefaultCap) {
  GoalTriangulatorParams p = withEstimator(TriangulationEstimator::kRayWeightedMean);
  p.N_p = 8;  // the default 350 views; few particles keep the literal O(V^2) reference quick
  expectSameAsReference(p, 380, 50);
}

TEST(GoalTriangulator, KeepsAViewOnlyWhenTheCameraMovedAndTheMaskIsNotEmpty) {
  std::mt19937 rng(1);
  const Scenario sc = makeScenario(ScenarioParams(), rng);
  const SyntheticView& v = sc.views[0];
  GoalTriangulator t;
  EXPECT_FALSE(t.estimate());
  EXPECT_FALSE(t.addView(v.K, v.T_world_optical, {}, 0.0));  // nothing seen
  EXPECT_TRUE(t.addView(v.K, v.T_world_optical, v.mask, 0.0));
  Eigen::Isometry3d near = v.T_world_optical, far = v.T_world_optical;
  near.translation().x() += 0.99;
  far.translation().x() += 1.01;
  EXPECT_FALSE(t.addView(v.K, near, v.mask, 1.0));
  EXPECT_TRUE(t.addView(v.K, far, v.mask, 2.0));
  EXPECT_EQ(t.numViews(), 2u);
  EXPECT_EQ(t.particles().size(), 2000u);
  EXPECT_EQ(t.stamps(), (std::vector<double>{0.0, 2.0}));
  t.reset();
  EXPECT_EQ(t.numViews(), 0u);
  EXPECT_FALSE(t.estimate());
}

TEST(GoalTriangulator, DropsTheOldestViewAtTheCap) {
  GoalTriangulatorParams p;
  p.max_views = 5;
  p.N_p = 10;
  GoalTriangulator t(p);
  std::mt19937 rng(2);
  ScenarioParams sp;
  const Scenario sc = circleScenario(40.0, 12, sp, rng);
  for (const SyntheticView& v : sc.views) ASSERT_TRUE(t.addView(v.K, v.T_world_optical, v.mask, v.stamp));
  EXPECT_EQ(t.numViews(), 5u);
  EXPECT_EQ(t.particles().size(), 50u);
  EXPECT_EQ(t.stamps(), (std::vector<double>{7, 8, 9, 10, 11}));
  EXPECT_EQ(t.rays().back().origin, sc.views.back().T_world_optical.translation());
}

TEST(GoalTriangulator, BadViewsThrowAndLeaveTheStateAlone) {
  std::mt19937 rng(4);
  const Scenario sc = makeScenario(ScenarioParams(), rng);
  const SyntheticView& v = sc.views[0];
  GoalTriangulator t;
  ASSERT_TRUE(t.addView(v.K, v.T_world_optical, v.mask, 0.0));
  const Eigen::Vector3d before = *t.estimate();
  Eigen::Isometry3d nan_pose = sc.views[3].T_world_optical;
  nan_pose.translation().x() = std::nan("");
  EXPECT_THROW(t.addView(v.K, nan_pose, v.mask, 1.0), std::invalid_argument);
  EXPECT_THROW(t.addView(Eigen::Matrix3d::Zero(), sc.views[3].T_world_optical, v.mask, 1.0),
               std::invalid_argument);
  Eigen::Isometry3d scaled = sc.views[3].T_world_optical;
  scaled.linear() *= 2.0;
  EXPECT_THROW(t.addView(v.K, scaled, v.mask, 1.0), std::invalid_argument);
  MaskPixels bad = v.mask;
  bad.back().x() = std::numeric_limits<float>::infinity();
  EXPECT_THROW(t.addView(v.K, sc.views[3].T_world_optical, bad, 1.0), std::invalid_argument);
  EXPECT_EQ(t.numViews(), 1u);
  EXPECT_EQ(*t.estimate(), before);
  GoalTriangulatorParams p;
  p.d_min = 0.0;
  EXPECT_THROW(GoalTriangulator{p}, std::invalid_argument);
}

TEST(GoalTriangulator, SameSeedSameParticles) {
  std::mt19937 rng(6);
  const Scenario sc = makeScenario(ScenarioParams(), rng);
  GoalTriangulatorParams p;
  GoalTriangulator a(p), b(p);
  p.seed = 1;
  GoalTriangulator c(p);
  feed(a, sc);
  feed(b, sc);
  feed(c, sc);
  EXPECT_EQ(a.particles(), b.particles());
  EXPECT_EQ(*a.estimate(), *b.estimate());
  EXPECT_NE(a.particles(), c.particles());
}

// One view: no triangulation yet; the robust estimator falls back to Algorithm 7,
// whose estimate lies along the view's ray.
TEST(GoalTriangulator, OneViewFallsBackToTheRayWeightedMean) {
  std::mt19937 rng(8);
  const Scenario sc = makeScenario(ScenarioParams(), rng);
  GoalTriangulator t;
  const SyntheticView& v = sc.views[0];
  ASSERT_TRUE(t.addView(v.K, v.T_world_optical, v.mask, 0.0));
  EXPECT_EQ(t.activeEstimator(), TriangulationEstimator::kRayWeightedMean);
  EXPECT_EQ(*t.estimate(), *t.rayWeightedMean());
  EXPECT_LT(bearingError(t.rays()[0], *t.estimate()), 0.01);
  const SyntheticView& w = sc.views.back();
  ASSERT_TRUE(t.addView(w.K, w.T_world_optical, w.mask, 1.0));
  EXPECT_EQ(t.activeEstimator(), TriangulationEstimator::kRobustRayIntersection);
  EXPECT_EQ(t.numInlierViews(), 2u);
}

// The robust spread is long along the line of sight (depth is what a short
// baseline leaves uncertain); the particle spread is a covariance too.
TEST(GoalTriangulator, SpreadIsLongAlongTheLineOfSight) {
  std::mt19937 rng(9);
  ScenarioParams sp;
  sp.baseline = 10.0;
  const Scenario sc = makeScenario(sp, rng);
  GoalTriangulator t;
  feed(t, sc);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(*t.spread());
  ASSERT_GT(eig.eigenvalues()(0), 0.0);
  const Eigen::Vector3d sight = (sc.object - sc.views[4].T_world_optical.translation()).normalized();
  EXPECT_GT(std::abs(eig.eigenvectors().col(2).dot(sight)), std::cos(10 * kDeg));
  EXPECT_GT(eig.eigenvalues()(2), 10 * eig.eigenvalues()(1));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> particle(*t.particleCovariance());
  EXPECT_GT(particle.eigenvalues()(0), 0.0);
}

TEST(GoalTriangulator, EstimatorNames) {
  EXPECT_EQ(estimatorFromString("paper"), TriangulationEstimator::kRayWeightedMean);
  EXPECT_EQ(estimatorFromString("robust"), TriangulationEstimator::kRobustRayIntersection);
  EXPECT_EQ(estimatorFromString(toString(TriangulationEstimator::kRobustRayIntersection)),
            TriangulationEstimator::kRobustRayIntersection);
  EXPECT_THROW(estimatorFromString("median"), std::invalid_argument);
}

TEST(GoalTriangulator, SetParamsRefusesWhatShapedTheStoredViewsAndKeepsThem) {
  std::mt19937 rng(5);
  const Scenario sc = makeScenario(ScenarioParams(), rng);
  GoalTriangulator t;
  feed(t, sc);
  const Eigen::Vector3d before = *t.estimate();
  GoalTriangulatorParams p = t.params();
  p.N_p = 500;
  EXPECT_THROW(t.setParams(p), std::invalid_argument);
  p = t.params();
  p.d_max = 50.0;
  EXPECT_THROW(t.setParams(p), std::invalid_argument);
  p = t.params();
  p.outlier_angle = -1.0;
  EXPECT_THROW(t.setParams(p), std::invalid_argument);
  EXPECT_EQ(t.params().N_p, GoalTriangulatorParams().N_p);
  EXPECT_EQ(t.numViews(), sc.views.size());
  EXPECT_EQ(*t.estimate(), before);
  p = t.params();
  p.outlier_angle = 0.1;  // the estimate's own business: accepted, views kept
  t.setParams(p);
  EXPECT_EQ(t.params().outlier_angle, 0.1);
  EXPECT_EQ(t.numViews(), sc.views.size());
}
