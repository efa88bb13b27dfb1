#include "wildos_sim/sensors/correlated_vision_errors.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_sim/sensors/camera_rig.h"
#include "wildos_sim/sensors/oracle_vision.h"

using namespace wildos_sim;

namespace {

// A front camera 160 x 90 on a robot at `robot`, looking out over flat ground of one class.
struct GroundView {
  PinholeCamera camera;
  Eigen::Isometry3d world_from_optical;
  CameraFrame frame;
};

GroundView groundView(const wildos::Pose2D& robot, GroundClass ground = GroundClass::kGrass) {
  CameraRigConfig config;
  config.width = 160;
  config.height = 90;
  const CameraRig rig(config);
  GroundView view;
  view.camera = rig.camera(1);
  view.world_from_optical = rig.opticalInWorld(1, robot);
  CameraFrame& f = view.frame;
  f.resize(160, 90);
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const size_t i = f.index(u, v);
      const Eigen::Vector3d ray = view.world_from_optical.linear() * view.camera.ray({u, v});
      const double along = ray.z() < -1e-6 ? -view.world_from_optical.translation().z() / ray.z() : -1.0;
      f.instance[i] = -1;
      f.object_mask[i] = 0;
      f.frontier[i] = 0;
      if (along > 0 && along < 1000.0) {
        // Optical z of the ground point: depth, as the renderer writes it.
        f.depth[i] = static_cast<float>(along * view.camera.ray({u, v}).z());
        f.label[i] = static_cast<uint8_t>(ground);
        f.traversability[i] = isTraversable(ground) ? 0.9f : 0.0f;
      } else {
        f.depth[i] = std::numeric_limits<float>::infinity();
        f.label[i] = kLabelSky;
        f.traversability[i] = 0.0f;
      }
    }
  }
  return view;
}

// The truth's safe labels and frontier everywhere on the ground, before any error.
VisionMapsImage cleanMaps(const CameraFrame& f) {
  VisionMapsImage m;
  m.width = f.width;
  m.height = f.height;
  m.traversability.resize(f.depth.size());
  m.frontiers.assign(f.depth.size(), 0.0f);
  m.object_mask.assign(f.depth.size(), 0);
  for (size_t i = 0; i < f.depth.size(); ++i) {
    m.traversability[i] = f.traversability[i] >= 0.5f ? 1.0f : 0.0f;
    if (std::isfinite(f.depth[i])) m.frontiers[i] = 1.0f;
  }
  return m;
}

Vec2 groundPoint(const GroundView& view, int u, int v) {
  const size_t i = view.frame.index(u, v);
  const Eigen::Vector3d p =
      view.world_from_optical * view.camera.backProject({u, v}, view.frame.depth[i]);
  return p.head<2>();
}

// Only the kind of error under test.
CorrelatedErrorParams nothing() {
  CorrelatedErrorParams p;
  p.blob_rate = 0.0;
  p.region_flip_rate = 0.0;
  p.frontier_range = 0.0;
  p.lookalike_rate = 0.0;
  return p;
}

}  // namespace

TEST(CorrelatedVisionErrors, BlobsLastTheirLifetimeAndThenMove) {
  CorrelatedErrorParams p;
  p.seed = 4;
  const CorrelatedVisionErrors errors(p);
  int covered = 0, kept_a_second_later = 0, kept_a_minute_later = 0, samples = 0;
  for (int k = 0; k < 2000; ++k, ++samples) {
    const Vec2 q(-150.0 + 0.37 * (k % 800), -40.0 + 0.053 * k);
    const auto now = errors.blobAt(q, 30.0);
    if (!now) continue;
    ++covered;
    const auto soon = errors.blobAt(q, 31.0), later = errors.blobAt(q, 90.0);
    kept_a_second_later += soon && (soon->center - now->center).norm() < 1e-12;
    kept_a_minute_later += later && (later->center - now->center).norm() < 1e-12;
  }
  // About blob_rate x (mean blob area / cell area) of the ground is covered at a time.
  EXPECT_GT(covered, samples / 50);
  EXPECT_LT(covered, samples / 4);
  // One second is an eighth of a lifetime: most blobs are still there.
  EXPECT_GT(kept_a_second_later, covered * 7 / 10);
  // A minute later every cell has drawn its blob anew.
  EXPECT_EQ(kept_a_minute_later, 0);
}

TEST(CorrelatedVisionErrors, TheSameSeedGivesTheSameErrorsAnotherSeedOthers) {
  CorrelatedErrorParams p;
  p.seed = 1;
  const CorrelatedVisionErrors a(p), b(p);
  p.seed = 2;
  const CorrelatedVisionErrors c(p);
  int differ = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec2 q(0.7 * k, 0.3 * k);
    const auto ba = a.blobAt(q, 5.0), bb = b.blobAt(q, 5.0), bc = c.blobAt(q, 5.0);
    ASSERT_EQ(ba.has_value(), bb.has_value());
    if (ba) {
      EXPECT_EQ(ba->center, bb->center);
    }
    EXPECT_EQ(a.flippedClass(q), b.flippedClass(q));
    differ += ba.has_value() != bc.has_value() || a.flippedClass(q) != c.flippedClass(q);
  }
  EXPECT_GT(differ, 20);
}

TEST(CorrelatedVisionErrors, AFalseObstacleBlobStaysOnItsGroundWhenTheRobotMoves) {
  CorrelatedErrorParams p = nothing();
  p.blob_rate = 1.0;  // a blob in every cell
  p.seed = 9;
  const CorrelatedVisionErrors errors(p);
  const GroundView near = groundView({0.0, 0.0, 0.0}), moved = groundView({2.0, 0.5, 0.15});
  VisionMapsImage a = cleanMaps(near.frame), b = cleanMaps(moved.frame);
  errors.apply(near.frame, near.camera, near.world_from_optical, 12.0, a);
  errors.apply(moved.frame, moved.camera, moved.world_from_optical, 12.0, b);
  int compared = 0, agree = 0, false_obstacles = 0;
  for (int v = 0; v < near.frame.height; ++v) {
    for (int u = 0; u < near.frame.width; ++u) {
      const size_t i = near.frame.index(u, v);
      if (!std::isfinite(near.frame.depth[i])) continue;
      const Vec2 q = groundPoint(near, u, v);
      const auto blob = errors.blobAt(q, 12.0);
      const bool obstacle = blob && blob->kind == CorrelatedVisionErrors::BlobKind::kFalseObstacle;
      EXPECT_EQ(a.traversability[i], obstacle ? 0.0f : 1.0f);  // grass: safe unless a false obstacle
      false_obstacles += obstacle;
      // The same ground point in the second view.
      Eigen::Vector2d pixel;
      const Eigen::Vector3d in_moved =
          moved.world_from_optical.inverse() * Eigen::Vector3d(q.x(), q.y(), 0.0);
      if (!moved.camera.project(in_moved, pixel) || !moved.camera.inImage(pixel)) continue;
      const int mu = static_cast<int>(std::lround(pixel.x())), mv = static_cast<int>(std::lround(pixel.y()));
      const size_t j = moved.frame.index(mu, mv);
      if (!std::isfinite(moved.frame.depth[j])) continue;
      ++compared;
      agree += a.traversability[i] == b.traversability[j];
    }
  }
  EXPECT_GT(false_obstacles, 50);
  ASSERT_GT(compared, 1000);
  // Pixels on a blob's rim may round to the other side of it.
  EXPECT_GT(agree, compared * 95 / 100);
}

TEST(CorrelatedVisionErrors, FarFrontiersAreMissing) {
  CorrelatedErrorParams p = nothing();
  p.frontier_range = 20.0;
  const CorrelatedVisionErrors errors(p);
  const GroundView view = groundView({0.0, 0.0, 0.0});
  VisionMapsImage maps = cleanMaps(view.frame);
  errors.apply(view.frame, view.camera, view.world_from_optical, 0.0, maps);
  int near = 0, far = 0;
  for (int v = 0; v < view.frame.height; ++v) {
    for (int u = 0; u < view.frame.width; ++u) {
      const size_t i = view.frame.index(u, v);
      if (!std::isfinite(view.frame.depth[i])) {
        EXPECT_EQ(maps.frontiers[i], 0.0f);
        continue;
      }
      const double range = view.camera.backProject({u, v}, view.frame.depth[i]).norm();
      EXPECT_EQ(maps.frontiers[i], range > 20.0 ? 0.0f : 1.0f) << "range " << range;
      (range > 20.0 ? far : near) += 1;
    }
  }
  EXPECT_GT(near, 100);
  EXPECT_GT(far, 100);
}

TEST(CorrelatedVisionErrors, ARegionFlipsOneGroundClassForTheWholeMission) {
  CorrelatedErrorParams p = nothing();
  p.region_flip_rate = 0.3;
  const CorrelatedVisionErrors errors(p);
  int flipped = 0, regions = 0;
  for (int rx = -20; rx < 20; ++rx) {
    for (int ry = -20; ry < 20; ++ry, ++regions) {
      const Vec2 q = p.region_size * Vec2(rx + 0.5, ry + 0.5);
      const auto c = errors.flippedClass(q);
      flipped += c.has_value();
      // The whole square, not a point.
      EXPECT_EQ(c, errors.flippedClass(q + Vec2(0.45, -0.45) * p.region_size));
    }
  }
  EXPECT_NEAR(static_cast<double>(flipped) / regions, 0.3, 0.05);

  // A region whose grass is flipped: grass reads untraversable there, at any time.
  p.region_flip_rate = 1.0;
  for (p.seed = 0;; ++p.seed) {
    if (CorrelatedVisionErrors(p).flippedClass(Vec2(10, 0)) == GroundClass::kGrass &&
        CorrelatedVisionErrors(p).flippedClass(Vec2(p.region_size - 1, 0)) == GroundClass::kGrass)
      break;
    ASSERT_LT(p.seed, 10000u);
  }
  const CorrelatedVisionErrors grass_flipped(p);
  const GroundView view = groundView({1.0, 5.0, 0.0});
  for (double time : {0.0, 100.0}) {
    VisionMapsImage maps = cleanMaps(view.frame);
    grass_flipped.apply(view.frame, view.camera, view.world_from_optical, time, maps);
    const int u = 80, v = 70;  // ground a few metres ahead, inside the region
    const Vec2 q = groundPoint(view, u, v);
    ASSERT_EQ(grass_flipped.flippedClass(q), GroundClass::kGrass) << q.transpose();
    EXPECT_EQ(maps.traversability[view.frame.index(u, v)], 0.0f);
  }
}

TEST(CorrelatedVisionErrors, LookAlikesAreMaskedForWholeEpochs) {
  CorrelatedErrorParams p = nothing();
  p.lookalike_rate = 1.0;
  p.lookalike_on = 0.5;
  p.lookalike_lifetime = 6.0;
  const CorrelatedVisionErrors errors(p);
  int masked = 0, samples = 0;
  for (int instance = 0; instance < 200; ++instance) {
    int changes = 0;
    bool before = errors.lookalikeMasked(instance, 0.0);
    for (double t = 0.1; t < 5.9; t += 0.1) {  // less than one lifetime: at most one change
      const bool now = errors.lookalikeMasked(instance, t);
      changes += now != before;
      before = now;
      masked += now;
      ++samples;
    }
    EXPECT_LE(changes, 1) << "instance " << instance;
  }
  EXPECT_NEAR(static_cast<double>(masked) / samples, 0.5, 0.12);

  // In a frame: the pixels of a confused car are masked, the ground never.
  GroundView view = groundView({0.0, 0.0, 0.0});
  int instance = 0;
  while (!errors.lookalikeMasked(instance, 3.0)) ++instance;
  for (int v = 30; v < 50; ++v)
    for (int u = 70; u < 90; ++u) {
      const size_t i = view.frame.index(u, v);
      view.frame.label[i] = obstacleLabel(ObstacleKind::kCar);
      view.frame.instance[i] = instance;
      view.frame.depth[i] = 15.0f;
    }
  VisionMapsImage maps = cleanMaps(view.frame);
  errors.apply(view.frame, view.camera, view.world_from_optical, 3.0, maps);
  for (int v = 0; v < view.frame.height; ++v)
    for (int u = 0; u < view.frame.width; ++u) {
      const bool car = v >= 30 && v < 50 && u >= 70 && u < 90;
      EXPECT_EQ(maps.object_mask[view.frame.index(u, v)], car ? 255 : 0);
    }
  // Nobody is confused at rate 0.
  EXPECT_FALSE(CorrelatedVisionErrors(nothing()).lookalikeMasked(instance, 3.0));
}

TEST(CorrelatedVisionErrors, RejectsBadParameters) {
  CorrelatedErrorParams p;
  p.blob_rate = 1.5;
  EXPECT_THROW(CorrelatedVisionErrors{p}, std::invalid_argument);
  p = CorrelatedErrorParams();
  p.blob_radius_max = 2.0 * p.blob_cell;
  EXPECT_THROW(CorrelatedVisionErrors{p}, std::invalid_argument);
  p = CorrelatedErrorParams();
  p.blob_lifetime = 0.0;
  EXPECT_THROW(CorrelatedVisionErrors{p}, std::invalid_argument);
  p = CorrelatedErrorParams();
  const CorrelatedVisionErrors errors(p);
  const GroundView view = groundView({0.0, 0.0, 0.0});
  VisionMapsImage maps = cleanMaps(view.frame);
  PinholeCamera other = view.camera.resized(80, 45);
  EXPECT_THROW(errors.apply(view.frame, other, view.world_from_optical, 0.0, maps),
               std::invalid_argument);
}
