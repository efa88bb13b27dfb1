#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "reference/reference_visual_cost_layer.h"
#include "scoring_scenes.h"
#include "wildos_core/grid/local_map.h"
#include "wildos_core/planning/planning_graph.h"
#include "wildos_core/planning/visual_cost_layer.h"

using namespace wildos;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A forward camera (scenes::forwardCamera) rolled about its optical axis.
PinholeCamera camera(int height, int width, const Eigen::Vector3d& position, double yaw,
                     double pitch, double hfov, double roll = 0.0) {
  const PinholeCamera c = scenes::forwardCamera(height, width, position, yaw, pitch, hfov);
  Eigen::Isometry3d T = c.pose();
  T.linear() = T.linear() * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return PinholeCamera(c.K(), T, height, width);
}

// T_vis of flat ground at z = ground_z as a function of the ground distance from
// below the camera; 0 (sky, untraversable for the vision model) above the horizon.
cv::Mat groundTruthTvis(const PinholeCamera& cam, double ground_z,
                        const std::function<float(double)>& t_of_range) {
  cv::Mat T(cam.height(), cam.width(), CV_32FC1, cv::Scalar(0.0f));
  const Eigen::Matrix3d M = cam.pose().linear() * cam.K().inverse();
  for (int r = 0; r < T.rows; ++r)
    for (int c = 0; c < T.cols; ++c) {
      const Eigen::Vector3d ray = M * Eigen::Vector3d(c, r, 1.0);
      if (ray.z() >= 0.0) continue;
      const double t = (cam.position().z() - ground_z) / -ray.z();
      T.at<float>(r, c) = t_of_range(t * ray.head<2>().norm());
    }
  return T;
}

// A river across the view 30-40 m away, traversable ground elsewhere.
float river(double range) { return range >= 30.0 && range <= 40.0 ? 0.1f : 0.9f; }
float dryGround(double) { return 0.9f; }

struct RiverScene {
  double ground_z = 0.2;
  double yaw = 0.3;
  PinholeCamera cam = camera(270, 480, {3.0, -2.0, 2.2}, 0.3, 0.12, 70.0 * kDeg);
  cv::Mat river_T = groundTruthTvis(cam, ground_z, river);
  cv::Mat dry_T = groundTruthTvis(cam, ground_z, dryGround);
  Eigen::Vector2d robot() const { return cam.position().head<2>(); }
  // Dry ground with a wall taller than the camera in image columns [c0, c1): from its
  // base `range` metres away up to the horizon, every pixel looks untraversable.
  cv::Mat wall(int c0, int c1, double range) const {
    cv::Mat T = dry_T.clone();
    const Eigen::Matrix3d M = cam.pose().linear() * cam.K().inverse();
    const double height = cam.position().z() - ground_z;
    for (int r = 0; r < T.rows; ++r)
      for (int c = c0; c < c1; ++c) {
        const Eigen::Vector3d ray = M * Eigen::Vector3d(c, r, 1.0);
        if (ray.z() >= 0.0 || height / -ray.z() * ray.head<2>().norm() >= range) T.at<float>(r, c) = 0.1f;
      }
    return T;
  }
  VisualFrameStats observe(VisualCostLayer& layer, const cv::Mat& T) const {
    return layer.integrate({{cam, &T}}, robot(), ground_z);
  }
  // Ground distance and bearing (from the camera's yaw) of a world point.
  double range(const Eigen::Vector2d& p) const { return (p - robot()).norm(); }
  double bearing(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - robot();
    return std::remainder(std::atan2(d.y(), d.x()) - yaw, 2.0 * M_PI);
  }
};

VisualCostLayerParams riverParams() {
  VisualCostLayerParams p;
  p.stride = 2;
  return p;
}

// Every cell's state, to check that a refused input changed nothing.
struct Snapshot {
  Eigen::Vector2d origin;
  std::vector<float> log_odds;
  std::vector<int> observations;
  bool operator==(const Snapshot& o) const {
    return origin == o.origin && log_odds == o.log_odds && observations == o.observations;
  }
};
Snapshot snapshot(const VisualCostLayer& layer) {
  Snapshot s{layer.windowOrigin(), {}, {}};
  for (int y = 0; y < layer.windowCells(); ++y)
    for (int x = 0; x < layer.windowCells(); ++x) {
      s.log_odds.push_back(layer.logOddsAt(x, y));
      s.observations.push_back(layer.observationsAt(x, y));
    }
  return s;
}

// `frames` frames of the same samples at every cell centre of a square.
void observeSquare(VisualCostLayer& layer, const Eigen::Vector2d& lo, int size, float t_vis,
                   int frames) {
  std::vector<GroundSample> samples;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      samples.push_back({lo + Eigen::Vector2d(x + 0.5, y + 0.5), t_vis});
  for (int k = 0; k < frames; ++k) layer.integrate(samples);
}

}  // namespace

TEST(VisualCostLayer, ProjectionAndFusionMatchTheReferenceOnRandomScenes) {
  VisualCostLayerParams params;
  params.window_size = 240.0;
  params.r_min = 3.0;
  params.r_max = 45.0;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> level(0, 3);
  const float levels[4] = {0.05f, 0.2f, 0.62f, 0.97f};  // no mean lands on tau
  size_t compared = 0, blocked = 0, cleared = 0;
  for (int stride : {1, 3}) {
    params.stride = stride;
    VisualCostLayer layer(params);
    reference::ReferenceVisualCostLayer ref(params);
    for (int frame = 0; frame < 3; ++frame) {
      const double ground_z = -0.4 + 0.1 * frame;
      const Eigen::Vector3d base(1.7 * frame, -0.6 * frame, ground_z);
      std::vector<cv::Mat> images;
      std::vector<TraversabilityView> views;
      const PinholeCamera cams[2] = {
          camera(90, 160, base + Eigen::Vector3d(0.2, 0.0, 1.6), 0.4 * frame, 0.2, 80.0 * kDeg),
          camera(90, 160, base + Eigen::Vector3d(0.0, 0.2, 1.4), 2.0 + 0.3 * frame, 0.15,
                 60.0 * kDeg, 0.1)};
      for (const PinholeCamera& cam : cams) {
        // Random 6 x 6 px patches: structures smaller and larger than a cell.
        cv::Mat T(cam.height(), cam.width(), CV_32FC1);
        cv::Mat patches(cam.height() / 6 + 1, cam.width() / 6 + 1, CV_32FC1);
        for (int r = 0; r < patches.rows; ++r)
          for (int c = 0; c < patches.cols; ++c) patches.at<float>(r, c) = levels[level(rng)];
        for (int r = 0; r < T.rows; ++r)
          for (int c = 0; c < T.cols; ++c) T.at<float>(r, c) = patches.at<float>(r / 6, c / 6);
        images.push_back(T);
      }
      for (int i = 0; i < 2; ++i) views.push_back({cams[i], &images[i]});
      layer.integrate(views, base.head<2>(), ground_z);
      ref.integrate(views, ground_z);
    }
    // Every reference cell lies inside the window, and every window cell agrees.
    const Eigen::Vector2d origin = layer.windowOrigin();
    for (const auto& [key, cell] : ref.cells()) {
      int ix, iy;
      ASSERT_TRUE(layer.worldToCell({(key.first + 0.5) * params.cell_size,
                                     (key.second + 0.5) * params.cell_size},
                                    ix, iy));
    }
    for (int iy = 0; iy < layer.windowCells(); ++iy)
      for (int ix = 0; ix < layer.windowCells(); ++ix) {
        const long long kx = std::llround(origin.x() / params.cell_size) + ix;
        const long long ky = std::llround(origin.y() / params.cell_size) + iy;
        const auto expected = ref.cell(kx, ky);
        ASSERT_EQ(layer.observationsAt(ix, iy), expected.observations)
            << "stride " << stride << " cell " << kx << "," << ky;
        ASSERT_NEAR(layer.logOddsAt(ix, iy), expected.log_odds, 1e-5)
            << "stride " << stride << " cell " << kx << "," << ky;
        compared += expected.observations > 0;
        blocked += layer.blockedAt(ix, iy);
        cleared += expected.log_odds < 0.0f;
      }
  }
  EXPECT_GT(compared, 2000u);
  EXPECT_GT(blocked, 20u);
  EXPECT_GT(cleared, 200u);
}

TEST(VisualCostLayer, ARiverAt30To40MetresBlocksItsCellsAndNothingElse) {
  const RiverScene scene;
  VisualCostLayer layer(riverParams());
  for (int k = 0; k < 3; ++k) scene.observe(layer, scene.river_T);
  const double half_diagonal = std::sqrt(0.5);
  int river_cells = 0, ground_cells = 0;
  for (int iy = 0; iy < layer.windowCells(); ++iy)
    for (int ix = 0; ix < layer.windowCells(); ++ix) {
      const Eigen::Vector2d c = layer.cellCenter(ix, iy);
      const double r = scene.range(c), b = std::abs(scene.bearing(c));
      // Nothing beyond r_max or short of r_min, nothing outside the field of view.
      if (r - half_diagonal > 80.0 || r + half_diagonal < 8.0 || b > 40.0 * kDeg) {
        ASSERT_EQ(layer.observationsAt(ix, iy), 0) << c.transpose();
        continue;
      }
      if (b > 30.0 * kDeg) continue;
      if (r >= 32.0 && r <= 38.0) {
        EXPECT_TRUE(layer.blockedAt(ix, iy)) << c.transpose() << " at " << r << " m";
        ++river_cells;
      } else if ((r >= 10.0 && r <= 26.0) || (r >= 46.0 && r <= 76.0)) {
        // Seen every frame, and seen traversable.
        EXPECT_EQ(layer.observationsAt(ix, iy), 3) << c.transpose() << " at " << r << " m";
        EXPECT_FALSE(layer.blockedAt(ix, iy)) << c.transpose() << " at " << r << " m";
        EXPECT_LT(layer.logOddsAt(ix, iy), 0.0f);
        ++ground_cells;
      }
    }
  EXPECT_GT(river_cells, 150);
  EXPECT_GT(ground_cells, 1500);
}

TEST(VisualCostLayer, WithOcclusionAnObstacleMarksItsBaseNotTheGroundBehindIt) {
  // A wall 20 m ahead, taller than the camera: in its columns every pixel from its base
  // up to the horizon looks untraversable. On flat ground those pixels would lie 20-80 m
  // away: a false wall behind it. A river (flat) still counts whole with occlusion.
  const RiverScene scene;
  const cv::Mat T = scene.wall(200, 280, 20.0);
  VisualCostLayerParams with = riverParams(), without = riverParams();
  with.occlusion = true;
  VisualCostLayer occluding(with), naive(without);
  for (int k = 0; k < 3; ++k) {
    occluding.integrate({{scene.cam, &T}}, scene.robot(), scene.ground_z);
    naive.integrate({{scene.cam, &T}}, scene.robot(), scene.ground_z);
  }
  // Straight along the tree's bearing (the image centre column is the camera's yaw).
  const Eigen::Vector2d ahead(std::cos(scene.yaw), std::sin(scene.yaw));
  const Eigen::Vector2d base = scene.robot() + 20.5 * ahead, behind = scene.robot() + 45.0 * ahead;
  EXPECT_TRUE(occluding.blocked(base)) << occluding.logOdds(base) << " " << occluding.observations(base);
  EXPECT_TRUE(naive.blocked(behind));          // the false wall
  EXPECT_FALSE(occluding.blocked(behind));     // hidden: no evidence at all
  EXPECT_EQ(occluding.observations(behind), 0);
  // Ground beside the tree is seen as before.
  const Eigen::Vector2d beside = scene.robot() + 45.0 * Eigen::Vector2d(std::cos(scene.yaw + 0.3),
                                                                      std::sin(scene.yaw + 0.3));
  EXPECT_EQ(occluding.observations(beside), 3);
  EXPECT_FALSE(occluding.blocked(beside));
  VisualCostLayer river(with);
  for (int k = 0; k < 3; ++k) scene.observe(river, scene.river_T);
  EXPECT_TRUE(river.blocked(scene.robot() + 35.0 * ahead));
}

TEST(VisualCostLayer, AFarTallObstacleLeavesNoStreakBehindIt) {
  // A wall 50 m ahead: its base block straddles rows whose upper edge meets the ground
  // far behind it (or never). Its evidence stays within a cell of its base.
  const RiverScene scene;
  const cv::Mat T = scene.wall(160, 320, 50.0);
  VisualCostLayerParams p;  // stride 4: coarse blocks near the horizon
  p.occlusion = true;
  VisualCostLayer layer(p);
  for (int k = 0; k < 3; ++k) layer.integrate({{scene.cam, &T}}, scene.robot(), scene.ground_z);
  const Eigen::Vector2d ahead(std::cos(scene.yaw), std::sin(scene.yaw));
  for (double d : {53.0, 60.0, 70.0, 78.0}) EXPECT_FALSE(layer.blocked(scene.robot() + d * ahead)) << d;
  // Its base is where it is, within a cell, though one 4 px block spans 40-70 m there.
  EXPECT_TRUE(layer.blocked(scene.robot() + 49.5 * ahead));
  EXPECT_FALSE(layer.blocked(scene.robot() + 47.5 * ahead));
  EXPECT_FALSE(layer.blocked(scene.robot() + 30.0 * ahead));
}

TEST(VisualCostLayer, TheSkyAboveTheHorizonAddsNoEvidence) {
  // T_vis = 0 above the horizon, traversable ground below, and a range limit far
  // beyond any ground ray: only the ground may be seen, and it is free.
  const RiverScene scene;
  VisualCostLayerParams params = riverParams();
  params.r_max = 1000.0;
  VisualCostLayer layer(params);
  for (int k = 0; k < 5; ++k) scene.observe(layer, scene.dry_T);
  EXPECT_EQ(layer.numBlocked(), 0u);
  for (int iy = 0; iy < layer.windowCells(); ++iy)
    for (int ix = 0; ix < layer.windowCells(); ++ix)
      ASSERT_LE(layer.logOddsAt(ix, iy), 0.0f);
  // An image of sky only sees nothing at all.
  const cv::Mat sky(scene.cam.height(), scene.cam.width(), CV_32FC1, cv::Scalar(0.0f));
  const PinholeCamera up = camera(270, 480, {0.0, 0.0, 2.0}, 0.0, -0.5, 60.0 * kDeg);
  const VisualFrameStats stats = layer.integrate({{up, &sky}}, scene.robot(), scene.ground_z);
  EXPECT_EQ(stats.samples, 0u);
  EXPECT_EQ(stats.cells_updated, 0u);
}

TEST(VisualCostLayer, FarGroundIsCoveredWithoutHoles) {
  // At 60-80 m a block spans metres of ground: every cell in the field of view
  // between r_min and r_max is observed, even with a coarse stride.
  const RiverScene scene;
  VisualCostLayerParams params;
  params.stride = 8;
  VisualCostLayer layer(params);
  layer.integrate({{scene.cam, &scene.dry_T}}, scene.robot(), scene.ground_z);
  int inside = 0;
  for (int iy = 0; iy < layer.windowCells(); ++iy)
    for (int ix = 0; ix < layer.windowCells(); ++ix) {
      const Eigen::Vector2d c = layer.cellCenter(ix, iy);
      const double r = scene.range(c);
      if (r < 12.0 || r > 78.0 || std::abs(scene.bearing(c)) > 30.0 * kDeg) continue;
      EXPECT_EQ(layer.observationsAt(ix, iy), 1) << c.transpose() << " at " << r << " m";
      ++inside;
    }
  EXPECT_GT(inside, 2500);
}

TEST(VisualCostLayer, OneNoisyFrameDoesNotBlockRepeatedFramesDo) {
  const RiverScene scene;
  VisualCostLayer layer(riverParams());
  const Eigen::Vector2d in_river =
      scene.robot() + 35.0 * Eigen::Vector2d(std::cos(scene.yaw), std::sin(scene.yaw));
  auto frame = [&](const cv::Mat& T) { scene.observe(layer, T); };
  frame(scene.river_T);  // a river that is not there: one frame, then dry ground
  EXPECT_FALSE(layer.blocked(in_river));
  EXPECT_GT(layer.probability(in_river), 0.5);
  frame(scene.dry_T);
  frame(scene.dry_T);
  EXPECT_FALSE(layer.blocked(in_river));
  EXPECT_LT(layer.logOdds(in_river), 0.5f);
  EXPECT_EQ(layer.numBlocked(), 0u);
  // A river seen in frame after frame.
  for (int k = 0; k < 4; ++k) frame(scene.river_T);
  EXPECT_TRUE(layer.blocked(in_river));
  EXPECT_GT(layer.probability(in_river), 0.85);
  // The clamp lets the opposite evidence win back in a bounded number of frames.
  for (int k = 0; k < 30; ++k) frame(scene.river_T);
  for (int k = 0; k < 6; ++k) frame(scene.dry_T);
  EXPECT_FALSE(layer.blocked(in_river));
}

TEST(VisualCostLayer, ACellIsUpdatedOncePerFrameFromTheMeanOfItsSamples) {
  VisualCostLayer layer;
  const VisualCostLayerParams& p = layer.params();
  const Eigen::Vector2d a(5.2, 5.3), b(-7.5, 2.5), c(12.5, -3.5);
  // Ten samples in one cell of one frame are one update.
  std::vector<GroundSample> samples(10, GroundSample{a, 0.1f});
  // Mean 0.4 < tau: evidence for; mean 0.63: evidence against.
  samples.push_back({b, 0.1f}), samples.push_back({b, 0.2f}), samples.push_back({b, 0.9f});
  samples.push_back({c, 0.1f}), samples.push_back({c, 0.9f}), samples.push_back({c, 0.9f});
  const VisualFrameStats stats = layer.integrate(samples);
  EXPECT_EQ(stats.samples, 16u);
  EXPECT_EQ(stats.cells_updated, 3u);
  EXPECT_FLOAT_EQ(layer.logOdds(a), p.hit_log_odds);
  EXPECT_EQ(layer.observations(a), 1);
  EXPECT_FLOAT_EQ(layer.logOdds(b), p.hit_log_odds);
  EXPECT_FLOAT_EQ(layer.logOdds(c), p.miss_log_odds);
  // Blocked once the threshold and the observation count are both met.
  for (int k = 1; k < p.min_observations; ++k) {
    EXPECT_FALSE(layer.blocked(a));
    layer.integrate({GroundSample{a, 0.0f}});
  }
  EXPECT_TRUE(layer.blocked(a));
  for (int k = 0; k < 20; ++k) layer.integrate({GroundSample{a, 0.0f}});
  EXPECT_FLOAT_EQ(layer.logOdds(a), p.max_log_odds);
  EXPECT_EQ(layer.observations(a), 20 + p.min_observations);
}

TEST(VisualCostLayer, GeometryContradictingVisionDecaysItTowardFree) {
  VisualCostLayer layer;
  const VisualCostLayerParams& p = layer.params();
  observeSquare(layer, {20.0, 0.0}, 10, 0.05f, 8);  // cells x 20..29, y 0..9
  ASSERT_EQ(layer.numBlocked(), 100u);
  ASSERT_FLOAT_EQ(layer.logOdds({24.5, 4.5}), p.max_log_odds);
  // Two overlapping discs over the west half: one decay per call, not per disc.
  const std::vector<TraversableDisc> discs = {{{22.0, 2.0}, 3.0}, {{22.0, 4.0}, 3.0}};
  layer.contradict(discs);
  EXPECT_FLOAT_EQ(layer.logOdds({22.5, 2.5}), p.max_log_odds - p.contradict_log_odds);
  EXPECT_FLOAT_EQ(layer.logOdds({28.5, 2.5}), p.max_log_odds);  // outside both
  layer.contradict(discs);
  EXPECT_FALSE(layer.blocked({22.5, 2.5}));
  EXPECT_TRUE(layer.blocked({28.5, 2.5}));
  for (int k = 0; k < 10; ++k) layer.contradict(discs);
  EXPECT_FLOAT_EQ(layer.logOdds({22.5, 2.5}), p.min_log_odds);
  // From a graph: the nodes' explored discs.
  PlanningGraph graph;
  graph.addNode(1, {27.5, 5.5}, 2.0f, false);
  for (int k = 0; k < 3; ++k) layer.contradict(graph);
  EXPECT_FALSE(layer.blocked({27.5, 5.5}));
  EXPECT_TRUE(layer.blocked({28.5, 9.5}));
}

namespace {

// A 20 x 20 m local map at 0.1 m whose lower-left corner is at `corner`, rotated by
// `yaw`: t(x, y) in the map's own metres gives each cell's traversability (< 0:
// unknown).
LocalMap localMap(const Eigen::Vector2d& corner, double yaw,
                  const std::function<float(double, double)>& t) {
  const int n = 200;
  std::vector<float> traversability(size_t(n) * n);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) traversability[size_t(iy) * n + ix] = t(0.1 * ix + 0.05, 0.1 * iy + 0.05);
  return LocalMap(n, n, 0.1, Pose2D{corner.x(), corner.y(), yaw}, traversability, 0.5f);
}

}  // namespace

TEST(VisualCostLayer, ALocalMapObstacleClosesItsCellHoweverThin) {
  VisualCostLayer layer;
  // Free ground with a fence one map cell (0.1 m) thick along x in [5.0, 5.1).
  const LocalMap map = localMap({0.0, 0.0}, 0.0, [](double x, double) { return x >= 5.0 && x < 5.1 ? 0.0f : 1.0f; });
  for (int k = 0; k < layer.params().min_observations; ++k) {
    EXPECT_EQ(layer.numBlocked(), 0u) << "blocked after " << k << " frames";
    const VisualFrameStats stats = layer.integrate(map);
    EXPECT_EQ(stats.samples, 200u * 200u);
    EXPECT_EQ(stats.cells_updated, 400u);  // every 1 m cell of the 20 x 20 m map, once
  }
  // The fence's cells x in [5, 6) are blocked however little of them it fills;
  // their neighbours, seen free as often, are not.
  for (double y = 0.5; y < 20.0; y += 1.0) {
    EXPECT_TRUE(layer.blocked({5.5, y})) << y;
    EXPECT_FALSE(layer.blocked({4.5, y})) << y;
    EXPECT_FALSE(layer.blocked({6.5, y})) << y;
    EXPECT_LT(layer.logOdds({6.5, y}), 0.0f) << y;
  }
  EXPECT_EQ(layer.numBlocked(), 20u);
}

TEST(VisualCostLayer, ALocalMapMatchesTheReferenceCellRuleOnARotatedRandomMap) {
  // A brute-force reading of the rule, cell by cell of the window, on a map rotated
  // by 30 degrees (its cells straddle the layer's) with unknown and obstacle cells.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<float> values(200 * 200);
  for (float& v : values) {
    const double r = u(rng);
    v = r < 0.3 ? -1.0f : (r < 0.33 ? 0.1f : 0.9f);
  }
  const LocalMap map(200, 200, 0.1, Pose2D{3.0, -4.0, 30.0 * kDeg}, values, 0.5f);
  VisualCostLayer layer;
  layer.recenter({0.0, 0.0});
  const VisualFrameStats stats = layer.integrate(map);
  const VisualCostLayerParams& p = layer.params();
  size_t updated = 0;
  for (int cy = 0; cy < layer.windowCells(); ++cy)
    for (int cx = 0; cx < layer.windowCells(); ++cx) {
      int known = 0, obstacles = 0;
      const Eigen::Vector2d lo = layer.windowOrigin() + p.cell_size * Eigen::Vector2d(cx, cy);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(p.cell_size);
      // Cells beyond the map's bounds hold no map cell: none may have been touched.
      if ((hi.array() < map.boundsMin().array()).any() || (lo.array() > map.boundsMax().array()).any()) {
        ASSERT_EQ(layer.observationsAt(cx, cy), 0) << cx << ", " << cy;
        continue;
      }
      for (int iy = 0; iy < map.height(); ++iy)
        for (int ix = 0; ix < map.width(); ++ix) {
          const Eigen::Vector2d c = map.cellCenter(ix, iy);
          if (map.state(ix, iy) == CellState::kUnknown || (c.array() < lo.array()).any() ||
              (c.array() >= hi.array()).any())
            continue;
          ++known;
          obstacles += map.state(ix, iy) == CellState::kObstacle;
        }
      const float expected = obstacles > 0 ? p.hit_log_odds : (known >= 50 ? p.miss_log_odds : 0.0f);
      updated += obstacles > 0 || known >= 50;
      ASSERT_FLOAT_EQ(layer.logOddsAt(cx, cy), expected) << cx << ", " << cy;
      ASSERT_EQ(layer.observationsAt(cx, cy), obstacles > 0 || known >= 50 ? 1 : 0);
    }
  EXPECT_EQ(stats.cells_updated, updated);
  EXPECT_GT(updated, 300u);
}

TEST(VisualCostLayer, ALocalMapSeeingFreeGroundOverturnsVision) {
  VisualCostLayer layer;
  observeSquare(layer, {2.0, 2.0}, 4, 0.05f, 8);  // a false blob, cells x, y 2..5
  ASSERT_TRUE(layer.blocked({3.5, 3.5}));
  const LocalMap free_ground = localMap({0.0, 0.0}, 0.0, [](double, double) { return 1.0f; });
  for (int k = 0; k < 20 && layer.blocked({3.5, 3.5}); ++k) layer.integrate(free_ground);
  EXPECT_EQ(layer.numBlocked(), 0u);
  // Unknown map cells say nothing: a blob under an unknown map stays.
  observeSquare(layer, {2.0, 2.0}, 4, 0.05f, 8);
  const LocalMap unknown = localMap({0.0, 0.0}, 0.0, [](double, double) { return -1.0f; });
  EXPECT_EQ(layer.integrate(unknown).cells_updated, 0u);
  EXPECT_EQ(layer.numBlocked(), 16u);
  EXPECT_THROW(layer.integrate(LocalMap()), std::invalid_argument);
  EXPECT_EQ(layer.numBlocked(), 16u);
}

TEST(VisualCostLayer, TheRollingWindowKeepsTheCellsThatStayInside) {
  VisualCostLayerParams params;
  params.window_size = 100.0;
  VisualCostLayer layer(params);
  EXPECT_EQ(layer.windowCells(), 100);
  observeSquare(layer, {10.0, 10.0}, 2, 0.0f, 3);
  const Eigen::Vector2d wall(10.5, 11.5);
  ASSERT_TRUE(layer.blocked(wall));
  // 40 m east and 20 m south: the cell is still in the window, at another index.
  int ix0, iy0, ix1, iy1;
  ASSERT_TRUE(layer.worldToCell(wall, ix0, iy0));
  layer.recenter({40.3, -20.7});
  ASSERT_TRUE(layer.worldToCell(wall, ix1, iy1));
  EXPECT_EQ(ix1, ix0 - 40);
  EXPECT_EQ(iy1, iy0 + 21);
  EXPECT_TRUE(layer.blocked(wall));
  EXPECT_EQ(layer.observations(wall), 3);
  EXPECT_EQ(layer.numBlocked(), 4u);
  EXPECT_NEAR(std::remainder(layer.windowOrigin().x(), params.cell_size), 0.0, 1e-9);
  // Far enough that it leaves the window: forgotten, also after coming back.
  layer.recenter({-60.0, 10.0});
  EXPECT_FALSE(layer.blocked(wall));
  EXPECT_EQ(layer.numBlocked(), 0u);
  layer.recenter({0.0, 0.0});
  EXPECT_EQ(layer.observations(wall), 0);
  // Evidence outside the window is dropped, not wrapped.
  const VisualFrameStats stats = layer.integrate({GroundSample{{75.0, 0.0}, 0.0f}});
  EXPECT_EQ(stats.samples, 0u);
  EXPECT_EQ(layer.observations({75.0, 0.0}), 0);
  EXPECT_EQ(layer.observations({-25.0, 0.0}), 0);
}

TEST(VisualCostLayer, BadInputIsRefusedWithoutLosingState) {
  const RiverScene scene;
  VisualCostLayer layer(riverParams());
  for (int k = 0; k < 3; ++k) scene.observe(layer, scene.river_T);
  ASSERT_GT(layer.numBlocked(), 100u);
  const Snapshot before = snapshot(layer);
  const Eigen::Vector2d far_away(150.0, 150.0);  // would move the window
  cv::Mat nan_T = scene.river_T.clone();
  nan_T.at<float>(200, 17) = std::numeric_limits<float>::quiet_NaN();
  cv::Mat big_T = scene.river_T.clone();
  big_T.at<float>(3, 3) = 1.5f;
  const cv::Mat small_T(100, 100, CV_32FC1, cv::Scalar(0.5f));
  cv::Mat double_T;
  scene.river_T.convertTo(double_T, CV_64F);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A good view listed before the bad one must not be applied either.
  EXPECT_THROW(layer.integrate({{scene.cam, &scene.river_T}, {scene.cam, &nan_T}}, far_away, 0.2),
               std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, &big_T}}, far_away, 0.2), std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, &small_T}}, far_away, 0.2), std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, &double_T}}, far_away, 0.2), std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, nullptr}}, far_away, 0.2), std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, &scene.river_T}}, {nan, 0.0}, 0.2),
               std::invalid_argument);
  EXPECT_THROW(layer.integrate({{scene.cam, &scene.river_T}}, far_away, nan),
               std::invalid_argument);
  EXPECT_THROW(layer.integrate({GroundSample{{1.0, 1.0}, 0.1f}, GroundSample{{nan, 1.0}, 0.1f}}),
               std::invalid_argument);
  EXPECT_THROW(layer.integrate({GroundSample{{1.0, 1.0}, -0.1f}}), std::invalid_argument);
  EXPECT_THROW(layer.contradict({{{0.0, 0.0}, 5.0}, {{0.0, nan}, 5.0}}), std::invalid_argument);
  EXPECT_THROW(layer.contradict({{{0.0, 0.0}, -1.0}}), std::invalid_argument);
  EXPECT_THROW(layer.recenter({std::numeric_limits<double>::infinity(), 0.0}),
               std::invalid_argument);
  EXPECT_TRUE(snapshot(layer) == before);
  // A camera pose that is not finite cannot even be built.
  Eigen::Isometry3d bad = scene.cam.pose();
  bad.translation().x() = nan;
  EXPECT_THROW(PinholeCamera(scene.cam.K(), bad, 270, 480), std::invalid_argument);
  // And the layer goes on working.
  scene.observe(layer, scene.river_T);
  EXPECT_GT(layer.numBlocked(), 100u);
}

// Discs far outside the window, yet finite (a graph node at 1e12 m from a corrupt
// message): they touch no cell. Their cell range once went through an int cast that
// wrapped to INT_MIN and wrote outside the grid (the fuzzer's segfault in the planner).
TEST(VisualCostLayer, FarDiscsTouchNoCellAndNothingOutsideTheGrid) {
  const RiverScene scene;
  VisualCostLayer layer(riverParams());
  for (int k = 0; k < 3; ++k) scene.observe(layer, scene.river_T);
  const Snapshot before = snapshot(layer);
  for (double far : {1e12, -1e12, 3e9, -3e9, 1e300}) {
    SCOPED_TRACE(::testing::Message() << "at " << far << " m");
    layer.contradict({{{far, 0.0}, 3.0}});
    layer.contradict({{{0.0, far}, 3.0}});
    layer.contradict({{{far, far}, 3.0}});
    EXPECT_TRUE(snapshot(layer) == before);
  }
  layer.contradict({{{0.0, 0.0}, 1e12}});  // a disc over the whole window contradicts all of it
  EXPECT_EQ(layer.numBlocked(), 0u);
}

TEST(VisualCostLayer, RejectsParametersOutsideTheirDomain) {
  EXPECT_NO_THROW(VisualCostLayer());
  auto rejects = [](const std::function<void(VisualCostLayerParams&)>& edit) {
    VisualCostLayerParams p;
    edit(p);
    EXPECT_THROW(VisualCostLayer{p}, std::invalid_argument);
  };
  rejects([](auto& p) { p.cell_size = 0.0; });
  rejects([](auto& p) { p.cell_size = std::nan(""); });
  rejects([](auto& p) { p.window_size = 0.5; });
  rejects([](auto& p) { p.window_size = 1e6; });
  rejects([](auto& p) { p.r_min = 90.0; });
  rejects([](auto& p) { p.r_min = -1.0; });
  rejects([](auto& p) { p.r_max = std::numeric_limits<double>::infinity(); });
  rejects([](auto& p) { p.stride = 0; });
  rejects([](auto& p) { p.tau_block = 1.0; });
  rejects([](auto& p) { p.hit_log_odds = 0.0f; });
  rejects([](auto& p) { p.miss_log_odds = 0.1f; });
  rejects([](auto& p) { p.min_log_odds = 0.0f; });
  rejects([](auto& p) { p.blocked_log_odds = 4.0f; });
  rejects([](auto& p) { p.blocked_log_odds = 0.0f; });
  rejects([](auto& p) { p.min_observations = 0; });
  rejects([](auto& p) { p.contradict_log_odds = 0.0f; });
  try {
    VisualCostLayerParams p;
    p.stride = 0;
    VisualCostLayer layer(p);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stride"), std::string::npos);
  }
}
