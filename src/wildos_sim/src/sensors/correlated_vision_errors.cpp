#include "wildos_sim/sensors/correlated_vision_errors.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "wildos_sim/sensors/oracle_vision.h"

namespace wildos_sim {
namespace {

// Salts keep the hashed draws of different kinds of error independent.
enum Salt : uint64_t {
  kBlobPhase = 1, kBlobExists, kBlobX, kBlobY, kBlobRadius, kBlobKind,
  kRegionFlips, kRegionClass, kLookalikeConfused, kLookalikePhase, kLookalikeOn
};

uint64_t mix(uint64_t z) {  // splitmix64's finaliser
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A number in [0, 1) that depends on every argument and on nothing else.
double hashUnit(uint32_t seed, Salt salt, int64_t a, int64_t b = 0, int64_t c = 0) {
  uint64_t h = mix(static_cast<uint64_t>(seed) ^ (static_cast<uint64_t>(salt) << 40));
  h = mix(h ^ static_cast<uint64_t>(a));
  h = mix(h ^ static_cast<uint64_t>(b));
  h = mix(h ^ static_cast<uint64_t>(c));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// Which epoch of `lifetime` seconds `time` falls in, staggered by a phase per item so that
// items do not all change at once.
int64_t epochOf(double time, double lifetime, double phase_unit) {
  return static_cast<int64_t>(std::floor(time / lifetime + phase_unit));
}

bool isGroundLabel(uint8_t label) { return label < kLabelObstacleBase; }

}  // namespace

CorrelatedVisionErrors::CorrelatedVisionErrors(const CorrelatedErrorParams& p) : params_(p) {
  if (!(p.blob_cell > 0 && p.blob_lifetime > 0 && p.region_size > 0 && p.lookalike_lifetime > 0))
    throw std::invalid_argument("correlated vision errors: cell, region and lifetimes must be > 0");
  if (!(p.blob_radius_min >= 0 && p.blob_radius_min <= p.blob_radius_max &&
        p.blob_radius_max <= p.blob_cell))
    throw std::invalid_argument(
        "correlated vision errors: need 0 <= blob_radius_min <= blob_radius_max <= blob_cell");
  for (double rate : {p.blob_rate, p.region_flip_rate, p.lookalike_rate, p.lookalike_on})
    if (!(rate >= 0 && rate <= 1))
      throw std::invalid_argument("correlated vision errors: a rate outside [0, 1]");
  if (!(p.frontier_range >= 0))
    throw std::invalid_argument("correlated vision errors: negative frontier_range");
}

std::optional<CorrelatedVisionErrors::Blob> CorrelatedVisionErrors::cellBlob(int64_t cx, int64_t cy,
                                                                             double time) const {
  const uint32_t s = params_.seed;
  const int64_t epoch = epochOf(time, params_.blob_lifetime, hashUnit(s, kBlobPhase, cx, cy));
  if (hashUnit(s, kBlobExists, cx, cy, epoch) >= params_.blob_rate) return std::nullopt;
  Blob b;
  b.center = params_.blob_cell * Vec2(cx + hashUnit(s, kBlobX, cx, cy, epoch),
                                      cy + hashUnit(s, kBlobY, cx, cy, epoch));
  b.radius = params_.blob_radius_min +
             (params_.blob_radius_max - params_.blob_radius_min) * hashUnit(s, kBlobRadius, cx, cy, epoch);
  b.kind = static_cast<BlobKind>(static_cast<int>(4.0 * hashUnit(s, kBlobKind, cx, cy, epoch)));
  return b;
}

template <class CellBlob>
std::optional<CorrelatedVisionErrors::Blob> CorrelatedVisionErrors::coveringBlob(
    const Vec2& p, CellBlob&& cell_blob) const {
  // A blob no larger than its cell reaches at most into the neighbouring cells.
  const int64_t cx = static_cast<int64_t>(std::floor(p.x() / params_.blob_cell));
  const int64_t cy = static_cast<int64_t>(std::floor(p.y() / params_.blob_cell));
  for (int64_t dy = -1; dy <= 1; ++dy)
    for (int64_t dx = -1; dx <= 1; ++dx)
      if (const std::optional<Blob>& b = cell_blob(cx + dx, cy + dy))
        if ((b->center - p).squaredNorm() <= b->radius * b->radius) return b;
  return std::nullopt;
}

std::optional<CorrelatedVisionErrors::Blob> CorrelatedVisionErrors::blobAt(const Vec2& p,
                                                                           double time) const {
  return coveringBlob(p, [&](int64_t cx, int64_t cy) { return cellBlob(cx, cy, time); });
}

std::optional<GroundClass> CorrelatedVisionErrors::flippedClass(const Vec2& p) const {
  const int64_t rx = static_cast<int64_t>(std::floor(p.x() / params_.region_size));
  const int64_t ry = static_cast<int64_t>(std::floor(p.y() / params_.region_size));
  if (hashUnit(params_.seed, kRegionFlips, rx, ry) >= params_.region_flip_rate) return std::nullopt;
  const int classes = static_cast<int>(GroundClass::kCount);
  return static_cast<GroundClass>(
      static_cast<int>(classes * hashUnit(params_.seed, kRegionClass, rx, ry)));
}

bool CorrelatedVisionErrors::lookalikeMasked(int instance, double time) const {
  const uint32_t s = params_.seed;
  if (hashUnit(s, kLookalikeConfused, instance) >= params_.lookalike_rate) return false;
  const int64_t epoch =
      epochOf(time, params_.lookalike_lifetime, hashUnit(s, kLookalikePhase, instance));
  return hashUnit(s, kLookalikeOn, instance, epoch) < params_.lookalike_on;
}

void CorrelatedVisionErrors::apply(const CameraFrame& frame, const PinholeCamera& camera,
                                   const Eigen::Isometry3d& world_from_optical, double time,
                                   VisionMapsImage& maps) const {
  if (camera.width != frame.width || camera.height != frame.height ||
      maps.width != frame.width || maps.height != frame.height)
    throw std::invalid_argument("correlated vision errors: the camera, the frame and the maps "
                                "differ in size");
  const uint8_t object = obstacleLabel(ObstacleKind::kObject), car = obstacleLabel(ObstacleKind::kCar);
  // A frame sees a few hundred cells at most: draw each once, not once per pixel.
  std::unordered_map<uint64_t, std::optional<Blob>> cells;
  auto cached = [&](int64_t cx, int64_t cy) -> const std::optional<Blob>& {
    const uint64_t key = (static_cast<uint64_t>(cx) << 32) ^ static_cast<uint32_t>(cy);
    auto it = cells.find(key);
    if (it == cells.end()) it = cells.emplace(key, cellBlob(cx, cy, time)).first;
    return it->second;
  };
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const size_t i = frame.index(u, v);
      const float depth = frame.depth[i];
      const Eigen::Vector3d optical =
          std::isfinite(depth) ? camera.backProject(Eigen::Vector2d(u, v), depth) : Eigen::Vector3d::Zero();
      if (params_.frontier_range > 0 && (!std::isfinite(depth) || optical.norm() > params_.frontier_range))
        maps.frontiers[i] = 0.0f;
      const uint8_t label = frame.label[i];
      if ((label == object || label == car) && frame.instance[i] >= 0 && !frame.object_mask[i] &&
          lookalikeMasked(frame.instance[i], time))
        maps.object_mask[i] = 255;
      if (!std::isfinite(depth) || !isGroundLabel(label)) continue;
      const Eigen::Vector3d world = world_from_optical * optical;
      const Vec2 p(world.x(), world.y());
      if (const std::optional<GroundClass> flipped = flippedClass(p))
        if (static_cast<uint8_t>(*flipped) == label)
          maps.traversability[i] = 1.0f - maps.traversability[i];
      if (const std::optional<Blob> blob = coveringBlob(p, cached)) {
        switch (blob->kind) {
          case BlobKind::kFalseObstacle: maps.traversability[i] = 0.0f; break;
          case BlobKind::kFalseFree: maps.traversability[i] = 1.0f; break;
          case BlobKind::kFalseFrontier:
            if (!(params_.frontier_range > 0 && optical.norm() > params_.frontier_range))
              maps.frontiers[i] = 1.0f;
            break;
          case BlobKind::kMissedFrontier: maps.frontiers[i] = 0.0f; break;
        }
      }
    }
  }
}

}  // namespace wildos_sim
