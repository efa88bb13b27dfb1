// WorldRaster: a World rasterised once on a grid (0.1 m by default): ground class,
// obstacle height and obstacle index per cell, and the ground-truth
// traversability. It answers the per-cell questions of the local-map sensor,
// collision checking, the geodesic shortest path and the top-down picture.
#pragma once

#include <cstdint>
#include <vector>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

constexpr double kDefaultRasterResolution = 0.1;  // [m] the simulator's and the loader's
// The most cells a raster may have: 9 B a cell, so 3.6 GB; a 2 km square at 0.1 m. A world
// asking for more is refused with this limit named, before anything is allocated.
constexpr double kMaxRasterCells = 4e8;

// Throws std::invalid_argument, naming the limit, unless `resolution` > 0 and a raster of
// the extent [min, max] at it has at most kMaxRasterCells cells.
void checkRasterSize(const Vec2& min, const Vec2& max, double resolution);

// Ground-truth traversability of a class in [0, 1] (0 for water and bush).
float groundTraversability(GroundClass c);

class WorldRaster {
 public:
  WorldRaster() = default;
  // Throws std::invalid_argument when the raster would be too large (checkRasterSize).
  explicit WorldRaster(const World& world, double resolution = kDefaultRasterResolution);

  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }  // world position of cell (0, 0)'s corner
  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  bool cellOf(const Vec2& p, int& ix, int& iy) const;
  Vec2 cellCenter(int ix, int iy) const;
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * width_ + ix; }

  GroundClass ground(int ix, int iy) const { return ground_[index(ix, iy)]; }
  float obstacleHeight(int ix, int iy) const { return height_map_[index(ix, iy)]; }  // 0: none
  int obstacleIndex(int ix, int iy) const { return obstacle_[index(ix, iy)]; }       // -1: none
  // An obstacle or ground the robot must not enter (water, bush).
  bool blocked(int ix, int iy) const;
  // Ground truth in [0, 1]: 0 on obstacles and untraversable ground.
  float traversability(int ix, int iy) const;
  // Outside the raster counts as blocked.
  bool blockedAt(const Vec2& p) const;

 private:
  double resolution_ = 0.1;
  Vec2 origin_ = Vec2::Zero();
  int width_ = 0, height_ = 0;
  std::vector<GroundClass> ground_;
  std::vector<float> height_map_;
  std::vector<int32_t> obstacle_;
};

}  // namespace wildos_sim
