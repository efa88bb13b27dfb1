#include "wildos_sim/world/world_raster.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wildos_sim {

void checkRasterSize(const Vec2& min, const Vec2& max, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("the raster resolution must be a number > 0");
  // In doubles: the cell counts of a far extent overflow any integer.
  const Vec2 size = max - min;
  const double cells = std::ceil(size.x() / resolution) * std::ceil(size.y() / resolution);
  if (!(cells <= kMaxRasterCells)) {
    char what[256];
    std::snprintf(what, sizeof what,
                  "the world's extent, %.0f x %.0f m, needs %.3g cells of %.2f m, more than the limit of %.0e "
                  "(kMaxRasterCells: 9 B a cell, e.g. a 2 km square at 0.1 m)",
                  size.x(), size.y(), cells, resolution, kMaxRasterCells);
    throw std::invalid_argument(what);
  }
}

float groundTraversability(GroundClass c) {
  switch (c) {
    case GroundClass::kAsphalt:
    case GroundClass::kConcrete: return 1.0f;
    case GroundClass::kGrass:
    case GroundClass::kDirt: return 0.9f;
    case GroundClass::kGravel:
    case GroundClass::kMulch: return 0.85f;
    case GroundClass::kSand: return 0.75f;
    default: return 0.0f;
  }
}

WorldRaster::WorldRaster(const World& world, double resolution)
    : resolution_(resolution), origin_(world.min) {
  checkRasterSize(world.min, world.max, resolution);
  width_ = std::max(1, static_cast<int>(std::ceil((world.max.x() - world.min.x()) / resolution)));
  height_ = std::max(1, static_cast<int>(std::ceil((world.max.y() - world.min.y()) / resolution)));
  const size_t n = static_cast<size_t>(width_) * height_;
  ground_.assign(n, world.default_ground);
  height_map_.assign(n, 0.0f);
  obstacle_.assign(n, -1);

  // Each region and obstacle touches only the cells of its bounding box.
  auto forCellsIn = [&](Vec2 lo, Vec2 hi, auto&& f) {
    // Clamp in floating point first: casting a far-away bound to int is undefined.
    auto cell = [&](double v, double o, int n) {
      return static_cast<int>(std::clamp(std::floor((v - o) / resolution_), -1.0, double(n)));
    };
    const int x0 = std::max(0, cell(lo.x(), origin_.x(), width_));
    const int y0 = std::max(0, cell(lo.y(), origin_.y(), height_));
    const int x1 = std::min(width_ - 1, cell(hi.x(), origin_.x(), width_));
    const int y1 = std::min(height_ - 1, cell(hi.y(), origin_.y(), height_));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) f(ix, iy, cellCenter(ix, iy));
  };
  for (const GroundRegion& r : world.ground) {
    Vec2 lo = world.min, hi = world.max;
    if (r.shape == GroundRegion::Shape::kPolygon || r.shape == GroundRegion::Shape::kTrail) {
      lo = Vec2::Constant(1e18);
      hi = Vec2::Constant(-1e18);
      for (const Vec2& p : r.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      lo -= Vec2::Constant(0.5 * r.width);
      hi += Vec2::Constant(0.5 * r.width);
    } else {
      const double reach = r.radii.norm();
      lo = r.center - Vec2::Constant(reach);
      hi = r.center + Vec2::Constant(reach);
    }
    forCellsIn(lo, hi, [&](int ix, int iy, const Vec2& c) {
      if (r.contains(c)) ground_[index(ix, iy)] = r.ground;
    });
  }
  for (size_t k = 0; k < world.obstacles.size(); ++k) {
    Obstacle o = world.obstacles[k];
    // A fence thinner than a cell would fall between cell centres and leak: every
    // cell the line passes through has its centre within half a diagonal of it.
    if (o.shape == Obstacle::Shape::kPolyline)
      o.thickness = std::max(o.thickness, resolution_ * std::sqrt(2.0));
    Vec2 lo, hi;
    o.bounds(lo, hi);
    forCellsIn(lo, hi, [&](int ix, int iy, const Vec2& c) {
      if (!o.footprintContains(c)) return;
      const size_t i = index(ix, iy);
      if (o.height >= height_map_[i]) {
        height_map_[i] = static_cast<float>(o.height);
        obstacle_[i] = static_cast<int32_t>(k);
      }
    });
  }
}

bool WorldRaster::cellOf(const Vec2& p, int& ix, int& iy) const {
  ix = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  iy = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  return inside(ix, iy);
}

Vec2 WorldRaster::cellCenter(int ix, int iy) const {
  return origin_ + Vec2((ix + 0.5) * resolution_, (iy + 0.5) * resolution_);
}

bool WorldRaster::blocked(int ix, int iy) const {
  const size_t i = index(ix, iy);
  return obstacle_[i] >= 0 || !isTraversable(ground_[i]);
}

float WorldRaster::traversability(int ix, int iy) const {
  return obstacle_[index(ix, iy)] >= 0 ? 0.0f : groundTraversability(ground(ix, iy));
}

bool WorldRaster::blockedAt(const Vec2& p) const {
  int ix, iy;
  return !cellOf(p, ix, iy) || blocked(ix, iy);
}

}  // namespace wildos_sim
