// GeodesicPlanner: the shortest path a robot of a given half-width could take on
// the true world (the reference length l of SPL): A* over 8-connected coarse
// cells whose centres keep the clearance from every blocked raster cell, then
// shortcut by line of sight.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct GeodesicConfig {
  // [m] search cell, rounded to an odd multiple of the raster resolution so
  // that each search cell's centre is a raster cell's centre.
  double cell_size = 0.3;
  // [m] the robot's half-width: the distance its centre keeps from blocked cells.
  double clearance = 0.25;
};

struct GeodesicPath {
  bool reachable = false;
  // [m] from the start to where the path first enters the goal disc, after the
  // line-of-sight shortcut; infinity when unreachable.
  double length = std::numeric_limits<double>::infinity();
  // [m] the 8-connected grid path's length before the shortcut.
  double grid_length = std::numeric_limits<double>::infinity();
  std::vector<Vec2> points;  // the shortcut path, start first
};

class GeodesicPlanner {
 public:
  // Prepares the clearance mask once per world: a distance transform of the
  // blocked raster cells, computed in strips to bound memory. Outside the
  // raster counts as blocked. The raster must outlive the planner.
  explicit GeodesicPlanner(const WorldRaster& raster, const GeodesicConfig& config = {});

  // Shortest path from start to within goal_radius of goal. The start cell is
  // left even when it lacks clearance (the robot stands there).
  GeodesicPath shortestPath(const Vec2& start, const Vec2& goal, double goal_radius) const;

  // May the robot's centre stand at p? (The raster cell containing p keeps the
  // clearance.)
  bool clear(const Vec2& p) const;
  double cellSize() const { return cell_size_; }

 private:
  int coarseIndex(int cx, int cy) const { return cy * coarse_width_ + cx; }
  Vec2 coarseCenter(int cx, int cy) const;
  bool fineClear(int ix, int iy) const { return clear_[raster_.index(ix, iy)] != 0; }
  // Every raster cell the segment passes through keeps the clearance.
  bool lineClear(const Vec2& a, const Vec2& b) const;
  // Drops the points a straight clear line can skip.
  std::vector<Vec2> shortcut(const std::vector<Vec2>& path) const;
  // Slides interior points toward their neighbours' chord; true if any moved.
  bool tighten(std::vector<Vec2>& path) const;
  // Ends the path where it first enters the goal disc.
  std::vector<Vec2> endAtDisc(const std::vector<Vec2>& path, const Vec2& goal, double radius) const;

  const WorldRaster& raster_;
  GeodesicConfig config_;
  int factor_ = 1;           // raster cells per search cell along each axis (odd)
  double cell_size_ = 0.0;   // [m]
  int coarse_width_ = 0, coarse_height_ = 0;
  std::vector<uint8_t> clear_;     // per raster cell: the clearance holds
  std::vector<uint8_t> passable_;  // per search cell: its centre is clear
};

}  // namespace wildos_sim
