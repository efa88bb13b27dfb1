// CoarseGrid: the safe distance approximation d~(v_i, p_goal) of the paper
// (Sec. IV-F "Safe Distance Approximation", used by Algorithm 9): a coarse
// occupancy grid around the graph whose cells inside any node's explored radius
// are blocked, and one 8-connected Dijkstra from the goal through the unexplored
// cells that gives every cell its collision-free distance to the goal at once.
// An optional VisualCostLayer also blocks the unexplored cells the cameras have
// seen untraversable (a river, a fence line) long before the robot gets there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/planning/planning_graph.h"

namespace wildos {

struct CoarseGridParams {
  double cell_size = 1.0;  // [m] side of a coarse cell (authors' value)
  // [m] unexplored ring around the graph's extent (authors' value). At least one
  // cell is always kept: border cells then are never explored, so the straight
  // line from a border cell to a goal beyond that border never crosses explored
  // space and may seed the search.
  double margin = 10.0;
  // Cells (including a one-cell guard ring) beyond which build() refuses to
  // allocate: 16 M cells is a 4 km x 4 km extent at 1 m, about 130 MB of scratch.
  size_t max_cells = 16000000;
  // [m] with a visual layer: its blocked cells this close to the goal stay open
  // for the search, as the goal itself (an object) often looks untraversable.
  double visual_goal_clearance = 3.0;
};

class VisualCostLayer;

class CoarseGrid {
 public:
  // Throws std::invalid_argument on a non-positive cell size or a negative margin
  // or visual_goal_clearance.
  explicit CoarseGrid(const CoarseGridParams& params = CoarseGridParams());

  // The layer build() reads from now on (not owned; it must outlive the builds and
  // not change between build() and the queries). nullptr, the default: none.
  void setVisualCostLayer(const VisualCostLayer* layer) { visual_layer_ = layer; }
  const VisualCostLayer* visualCostLayer() const { return visual_layer_; }

  // Lays the grid over the bounding box of every node's explored disc and every
  // frontier point, plus the margin (origin snapped to the cell lattice, so the
  // grid does not shift as the graph grows), and marks a cell explored when its
  // centre lies within a node's explored radius. With a visual layer the grid
  // also covers the layer's blocked cells (plus the margin), and an unexplored
  // cell whose centre the layer calls blocked is never entered by the search.
  // Forgets earlier distances.
  // Throws std::length_error when the grid would exceed max_cells.
  void build(const PlanningGraph& graph);
  // The same grid (origin, width, height: the lattice build() lays), but only its cells
  // whose centres lie within `radius` (Chebyshev) of `goal` are rasterised and searched:
  // a distance or d~ up to exactRadius() is then exactly build()'s (every grid path that
  // short stays within the window), and a larger one only says that build()'s is larger
  // too. Why: a plan needs d~ only of the frontiers that can still win, and a full grid
  // costs the length of the whole graph (docs/BENCHMARKS.md). A window that covers the
  // grid, or half of it, is build() itself (exactRadius() +inf). Throws as build() does.
  void buildWindow(const PlanningGraph& graph, const Eigen::Vector2d& goal, double radius);
  // +inf after build(); after buildWindow, distances <= this are exact.
  double exactRadius() const { return exact_radius_; }
  // Cells rasterised and searched (the window's, or the whole grid's).
  size_t windowCells() const { return size_t(ww_) * size_t(wh_); }

  // One Dijkstra from the goal (8-connected, steps of 1 and sqrt(2) cells, no
  // corner cutting past an explored cell). A goal inside the grid seeds its own
  // cell; a goal outside seeds the unexplored border cells on the sides that
  // face it with their Euclidean distance to it (every other border cell is
  // reached through the grid, which never under-estimates). A goal in an
  // explored cell is reached through the explored cells side-connected to it,
  // and through no other explored cell; visually blocked cells within
  // visual_goal_clearance of a goal inside the grid are open. Throws
  // std::invalid_argument on a non-finite goal.
  void computeDistances(const Eigen::Vector2d& goal);

  // d~ of a set of points: min over the points p of the shortest grid path from
  // a cell of p's 3x3 neighbourhood (plus the hop from p to that cell's centre),
  // and never less than |p - goal|. Frontier points sit on the edge of explored
  // space, often in an explored cell: the neighbourhood finds the unexplored cell
  // beside them. +inf when no point reaches the goal (or before computeDistances).
  double safeDistance(const std::vector<Eigen::Vector2f>& points) const;
  // d~ of a node: over its frontier points, or over its position if it has none.
  double safeDistance(const PlanningGraph& graph, NodeIndex index) const;

  // Where the shortest grid way of safeDistance(points) is `lookahead` metres on from
  // the cell it starts in (the goal when the way is shorter): the direction in which a
  // frontier's way to the goal leaves it, round what blocks the straight line. Found by
  // steepest descent of the distance field. None when no point reaches the goal.
  std::optional<Eigen::Vector2d> routePoint(const std::vector<Eigen::Vector2f>& points,
                                            double lookahead) const;

  // safeDistance(points) and, when lookahead > 0, routePoint(points, lookahead) in one
  // pass over the points: the planner needs both for every frontier node, and both
  // search the same 3x3 neighbourhoods for the same best cell. Bit-identical to the
  // two calls (test_coarse_grid checks it on random layouts).
  struct Way {
    double distance = std::numeric_limits<double>::infinity();
    std::optional<Eigen::Vector2d> route_point;  // none when lookahead <= 0 or no way
  };
  Way way(const std::vector<Eigen::Vector2f>& points, double lookahead) const;

  const CoarseGridParams& params() const { return params_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double cellSize() const { return params_.cell_size; }
  const Eigen::Vector2d& origin() const { return origin_; }  // lower corner of cell (0, 0)
  bool worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  // Cells outside the window read as unexplored and unreached.
  bool explored(int ix, int iy) const { return inWindow(ix, iy) && blocked_[padded(ix, iy)] == 1; }
  // Unexplored but blocked by the visual layer.
  bool visuallyBlocked(int ix, int iy) const { return inWindow(ix, iy) && blocked_[padded(ix, iy)] == 3; }
  // Grid-path distance from the cell centre to the goal; +inf when unreachable.
  float distance(int ix, int iy) const {
    return inWindow(ix, iy) ? dist_[padded(ix, iy)] : std::numeric_limits<float>::infinity();
  }
  bool hasDistances() const { return has_distances_; }
  const Eigen::Vector2d& goal() const { return goal_; }

 private:
  // The arrays carry a one-cell blocked guard ring so that the search needs no
  // bounds checks: cell (ix, iy) is at (iy + 1) * stride + ix + 1.
  // With a window, (ix, iy) are still the grid's cells: the arrays cover the window.
  size_t padded(int ix, int iy) const {
    return size_t(iy - wy0_ + 1) * size_t(stride_) + size_t(ix - wx0_ + 1);
  }
  bool inWindow(int ix, int iy) const { return ix >= wx0_ && iy >= wy0_ && ix < wx0_ + ww_ && iy < wy0_ + wh_; }
  void layOut(const PlanningGraph& graph);
  void fill(const PlanningGraph& graph, const std::vector<NodeIndex>* nodes);
  // d~ of one point (+inf when it cannot beat `best`); `cell`, when given, gets the
  // padded index of the cell its way starts in.
  double pointDistance(const Eigen::Vector2d& p, double best, size_t* cell = nullptr) const;
  // The best point's d~ and the padded index of the cell its way starts in.
  double bestCell(const std::vector<Eigen::Vector2f>& points, size_t& cell) const;
  // The steepest-descent walk of routePoint from `cell`.
  Eigen::Vector2d walk(size_t cell, double lookahead) const;
  void rasteriseExplored(const PlanningGraph& graph, const std::vector<NodeIndex>* nodes);
  void markVisuallyBlocked();
  void openVisualGoalRegion(const Eigen::Vector2d& goal);
  void seed(size_t cell, double d);
  void search();
  void openGoalRegion(size_t goal_cell);

  struct Seed {
    float d;
    uint32_t cell;
  };
  CoarseGridParams params_;
  double margin_;  // effective margin: at least one cell
  int width_ = 0, height_ = 0, stride_ = 2;
  int wx0_ = 0, wy0_ = 0, ww_ = 0, wh_ = 0;  // the window, in grid cells
  double exact_radius_ = std::numeric_limits<double>::infinity();
  std::vector<NodeIndex> window_nodes_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  bool has_distances_ = false;
  const VisualCostLayer* visual_layer_ = nullptr;
  std::vector<uint8_t> blocked_;      // 0 free, 1 explored, 2 guard ring, 3 visually blocked
  std::vector<float> dist_;           // padded layout
  std::vector<int32_t> span_counts_;  // per-row difference array of the disc spans
  std::vector<uint8_t> settled_;      // padded layout, scratch of the search
  std::vector<Seed> seeds_;
  std::vector<uint32_t> opened_;      // explored cells opened for the current search
  std::vector<uint32_t> visual_opened_;  // visually blocked cells opened for it
  std::vector<uint32_t> buckets_[3];  // the search front, by floor(d / cell_size) mod 3
};

}  // namespace wildos
