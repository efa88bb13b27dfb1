// CorrelatedVisionErrors: errors of the oracle vision maps that look like a learned model's
// rather than like pixel noise. They stick to places in the world and last, so the next
// frame and the next camera see the same mistake, as they would with a model that misreads
// a patch of ground:
//  - blobs on the ground, a few metres across, seeded per cell of a world grid and per time
//    epoch (epochs staggered from cell to cell): for blob_lifetime seconds a blob is a false
//    obstacle or false free ground in T_vis, or a false or missed frontier in F_vis;
//  - regions (squares of region_size) in which one ground class's traversability is flipped
//    for the whole mission (the grass of a field read as untraversable, a river as a path);
//  - F_vis empty beyond frontier_range (far frontiers a small model does not resolve);
//  - S_vis false positives on look-alikes (other target objects, cars): a confused one is
//    masked for whole epochs of lookalike_lifetime seconds.
// Everything is a function of the seed, the world point and the time: no state, so the
// same view at the same time always gets the same errors.
#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "wildos_sim/sensors/camera_renderer.h"
#include "wildos_sim/world/world.h"

namespace wildos_sim {

struct VisionMapsImage;  // oracle_vision.h

struct CorrelatedErrorParams {
  double blob_cell = 12.0;        // [m] side of the world grid; a cell holds at most one blob
  double blob_rate = 0.25;        // probability that a cell holds a blob in an epoch
  double blob_radius_min = 1.5;   // [m]
  double blob_radius_max = 4.0;   // [m], at most blob_cell
  double blob_lifetime = 8.0;     // [s] one epoch
  double region_size = 40.0;      // [m]
  double region_flip_rate = 0.25; // probability that a region flips one ground class
  double frontier_range = 40.0;   // [m] from the camera; F_vis is zero beyond. 0: no cut
  double lookalike_rate = 0.5;    // share of the look-alikes the model confuses with the goal
  double lookalike_on = 0.5;      // probability that a confused look-alike is masked in an epoch
  double lookalike_lifetime = 6.0;  // [s] one epoch
  uint32_t seed = 0;
};

class CorrelatedVisionErrors {
 public:
  enum class BlobKind { kFalseObstacle, kFalseFree, kFalseFrontier, kMissedFrontier };
  struct Blob {
    Vec2 center = Vec2::Zero();
    double radius = 0.0;
    BlobKind kind = BlobKind::kFalseObstacle;
  };

  // Throws std::invalid_argument for non-positive sizes or lifetimes, a rate outside [0, 1]
  // or blobs larger than their cell.
  explicit CorrelatedVisionErrors(const CorrelatedErrorParams& params = CorrelatedErrorParams());

  // Degrades `maps`, made from `frame` (same size), seen by `camera` (the frame's size) at
  // world_from_optical at simulated time `time` [s].
  void apply(const CameraFrame& frame, const PinholeCamera& camera,
             const Eigen::Isometry3d& world_from_optical, double time, VisionMapsImage& maps) const;

  // The blob that covers the ground point p at `time`, if any.
  std::optional<Blob> blobAt(const Vec2& p, double time) const;
  // The ground class whose traversability is flipped in the region holding p, if any.
  std::optional<GroundClass> flippedClass(const Vec2& p) const;
  // Is the look-alike obstacle `instance` (an index into World::obstacles) masked at `time`?
  bool lookalikeMasked(int instance, double time) const;

  const CorrelatedErrorParams& params() const { return params_; }

 private:
  std::optional<Blob> cellBlob(int64_t cx, int64_t cy, double time) const;
  // The blob covering p among those that `cell_blob(cx, cy)` gives for the cells around it.
  template <class CellBlob>
  std::optional<Blob> coveringBlob(const Vec2& p, CellBlob&& cell_blob) const;

  CorrelatedErrorParams params_;
};

}  // namespace wildos_sim
