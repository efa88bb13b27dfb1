#include "wildos_core/planning/coarse_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wildos_core/planning/visual_cost_layer.h"

namespace wildos {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Values of blocked_: the search enters only kFree cells.
constexpr uint8_t kFree = 0, kExplored = 1, kGuard = 2, kVisual = 3;

}  // namespace

CoarseGrid::CoarseGrid(const CoarseGridParams& params) : params_(params) {
  if (!(params.cell_size > 0.0) || !std::isfinite(params.cell_size))
    throw std::invalid_argument("CoarseGrid: cell_size must be positive");
  if (!(params.margin >= 0.0) || !std::isfinite(params.margin))
    throw std::invalid_argument("CoarseGrid: margin must be >= 0");
  if (!(params.visual_goal_clearance >= 0.0) || !std::isfinite(params.visual_goal_clearance))
    throw std::invalid_argument("CoarseGrid: visual_goal_clearance must be >= 0");
  margin_ = std::max(params.margin, params.cell_size);
}

bool CoarseGrid::worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const {
  const double fx = std::floor((p.x() - origin_.x()) / params_.cell_size);
  const double fy = std::floor((p.y() - origin_.y()) / params_.cell_size);
  // Compare as doubles first: a far point would overflow the int conversion.
  if (!(fx >= 0.0 && fx < width_ && fy >= 0.0 && fy < height_)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

Eigen::Vector2d CoarseGrid::cellCenter(int ix, int iy) const {
  return origin_ + params_.cell_size * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void CoarseGrid::layOut(const PlanningGraph& graph) {
  // The graph keeps the box of its explored discs and frontier points as nodes are added
  // (the loop over every node this was is test_planning_graph's reference).
  Eigen::Vector2d lo = graph.extentLo(), hi = graph.extentHi();
  // A wall the cameras saw beyond the graph's extent must be inside the grid to
  // be walked round.
  Eigen::Vector2d visual_lo, visual_hi;
  if (visual_layer_ && visual_layer_->blockedBounds(visual_lo, visual_hi)) {
    lo = lo.cwiseMin(visual_lo);
    hi = hi.cwiseMax(visual_hi);
  }
  const double cs = params_.cell_size;
  origin_ = ((lo.array() - margin_) / cs).floor() * cs;
  const Eigen::Array2d cells = ((hi - origin_).array() + margin_) / cs;
  const double w = std::max(1.0, std::ceil(cells.x())), h = std::max(1.0, std::ceil(cells.y()));
  if ((w + 2.0) * (h + 2.0) > static_cast<double>(params_.max_cells))
    throw std::length_error("CoarseGrid: the graph spans " + std::to_string(w * cs) + " x " +
                            std::to_string(h * cs) + " m, more than max_cells allows");
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
}

void CoarseGrid::fill(const PlanningGraph& graph, const std::vector<NodeIndex>* nodes) {
  stride_ = ww_ + 2;
  rasteriseExplored(graph, nodes);
  if (visual_layer_) markVisuallyBlocked();
  dist_.assign(blocked_.size(), kInf);
}

void CoarseGrid::build(const PlanningGraph& graph) {
  has_distances_ = false;
  exact_radius_ = std::numeric_limits<double>::infinity();
  if (graph.numNodes() == 0) {
    width_ = height_ = ww_ = wh_ = wx0_ = wy0_ = 0;
    stride_ = 2;
    blocked_.assign(4, kGuard);
    dist_.assign(4, kInf);
    return;
  }
  layOut(graph);
  wx0_ = wy0_ = 0;
  ww_ = width_;
  wh_ = height_;
  fill(graph, nullptr);
}

void CoarseGrid::buildWindow(const PlanningGraph& graph, const Eigen::Vector2d& goal, double radius) {
  if (!goal.allFinite()) throw std::invalid_argument("CoarseGrid: goal is not finite");
  if (!(radius >= 0.0)) throw std::invalid_argument("CoarseGrid: window radius must be >= 0");
  if (graph.numNodes() == 0 || std::isinf(radius)) return build(graph);
  has_distances_ = false;
  layOut(graph);
  const double cs = params_.cell_size;
  // A grid path's float sum can fall a little short of the straight line: a margin of
  // two cells and 0.1 % keeps every cell a path within `radius` passes through.
  const double half = std::max(radius, cs) * 1.001 + 2.0 * cs;
  const Eigen::Vector2d g = (goal - origin_) / cs - Eigen::Vector2d::Constant(0.5);
  const double x0 = std::max(0.0, std::ceil(g.x() - half / cs));
  const double y0 = std::max(0.0, std::ceil(g.y() - half / cs));
  const double x1 = std::min(double(width_ - 1), std::floor(g.x() + half / cs));
  const double y1 = std::min(double(height_ - 1), std::floor(g.y() + half / cs));
  // Most of the grid anyway: the whole grid costs hardly more and resolves everything.
  if (2.0 * (x1 - x0 + 1.0) * (y1 - y0 + 1.0) >= double(width_) * double(height_)) return build(graph);
  exact_radius_ = radius;
  if (!(x0 <= x1 && y0 <= y1)) {  // nothing of the grid within reach: every distance is > radius
    wx0_ = wy0_ = ww_ = wh_ = 0;
    stride_ = 2;
    blocked_.assign(4, kGuard);
    dist_.assign(4, kInf);
    return;
  }
  wx0_ = static_cast<int>(x0);
  wy0_ = static_cast<int>(y0);
  ww_ = static_cast<int>(x1) - wx0_ + 1;
  wh_ = static_cast<int>(y1) - wy0_ + 1;
  // Only the discs that reach the window.
  const double reach = graph.maxExploredRadius() + cs;
  window_nodes_.clear();
  graph.nodesInBox(origin_ + cs * Eigen::Vector2d(wx0_, wy0_) - Eigen::Vector2d::Constant(reach),
                   origin_ + cs * Eigen::Vector2d(wx0_ + ww_, wy0_ + wh_) + Eigen::Vector2d::Constant(reach),
                   window_nodes_);
  fill(graph, &window_nodes_);
}

void CoarseGrid::markVisuallyBlocked() {
  // Only the part of the grid under the layer's window can be blocked; a cell
  // follows the layer at its centre (the same cell when both use one lattice).
  const VisualCostLayer& layer = *visual_layer_;
  const double cs = params_.cell_size;
  const Eigen::Vector2d lo = (layer.windowOrigin() - origin_) / cs;
  const double window = layer.windowCells() * layer.cellSize() / cs;
  const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(window);
  const int x0 = static_cast<int>(std::max(double(wx0_), std::floor(lo.x())));
  const int y0 = static_cast<int>(std::max(double(wy0_), std::floor(lo.y())));
  const int x1 = static_cast<int>(std::min(double(wx0_ + ww_), std::ceil(hi.x())));
  const int y1 = static_cast<int>(std::min(double(wy0_ + wh_), std::ceil(hi.y())));
  for (int iy = y0; iy < y1; ++iy) {
    for (int ix = x0; ix < x1; ++ix) {
      uint8_t& cell = blocked_[padded(ix, iy)];
      if (cell == kFree && layer.blocked(cellCenter(ix, iy))) cell = kVisual;
    }
  }
}

void CoarseGrid::openVisualGoalRegion(const Eigen::Vector2d& goal) {
  // The goal is an object, and T_vis often calls an object untraversable: without
  // this, a goal seen from afar would sit in a blocked blob no path can enter.
  visual_opened_.clear();
  const double cs = params_.cell_size, r = params_.visual_goal_clearance;
  const Eigen::Vector2d g = (goal - origin_) / cs;
  const int x0 = static_cast<int>(std::max(double(wx0_), std::floor(g.x() - r / cs)));
  const int y0 = static_cast<int>(std::max(double(wy0_), std::floor(g.y() - r / cs)));
  const int x1 = static_cast<int>(std::min(double(wx0_ + ww_ - 1), std::floor(g.x() + r / cs)));
  const int y1 = static_cast<int>(std::min(double(wy0_ + wh_ - 1), std::floor(g.y() + r / cs)));
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const size_t c = padded(ix, iy);
      if (blocked_[c] != kVisual || (cellCenter(ix, iy) - goal).norm() > r) continue;
      blocked_[c] = kFree;
      visual_opened_.push_back(static_cast<uint32_t>(c));
    }
}

void CoarseGrid::rasteriseExplored(const PlanningGraph& graph, const std::vector<NodeIndex>* nodes) {
  // Each disc adds +1 at the first and -1 past the last cell of its span in every
  // row it covers; a running sum along the row then counts the discs over each
  // cell. Cost: the rows the discs cover plus the cells, not the discs' area.
  // Only the window's rows and columns (the whole grid after build()).
  const int row = ww_ + 1;
  span_counts_.assign(size_t(row) * size_t(wh_), 0);
  const double cs = params_.cell_size;
  const auto disc = [&](const PlanningNode& v) {
    const double r = v.explored_radius;
    if (r <= 0.0) return;
    // Cell centres are at origin + (k + 0.5) cs; a centre c lies in the disc when
    // |c - p| <= r.
    const double gx = (v.position.x() - origin_.x()) / cs - 0.5;
    const double gy = (v.position.y() - origin_.y()) / cs - 0.5;
    const double rc = r / cs;
    const int y0 = std::max(wy0_, static_cast<int>(std::ceil(gy - rc)));
    const int y1 = std::min(wy0_ + wh_ - 1, static_cast<int>(std::floor(gy + rc)));
    for (int iy = y0; iy <= y1; ++iy) {
      const double dy = iy - gy;
      const double half = std::sqrt(std::max(0.0, rc * rc - dy * dy));
      const int x0 = std::max(wx0_, static_cast<int>(std::ceil(gx - half)));
      const int x1 = std::min(wx0_ + ww_ - 1, static_cast<int>(std::floor(gx + half)));
      if (x0 > x1) continue;
      int32_t* counts = span_counts_.data() + size_t(iy - wy0_) * size_t(row);
      ++counts[x0 - wx0_];
      --counts[x1 - wx0_ + 1];
    }
  };
  if (nodes) {
    for (NodeIndex i : *nodes) disc(graph.node(i));
  } else {
    for (NodeIndex i = 0; i < graph.numNodes(); ++i) disc(graph.node(i));
  }
  blocked_.assign(size_t(stride_) * size_t(wh_ + 2), kGuard);
  for (int iy = 0; iy < wh_; ++iy) {
    const int32_t* counts = span_counts_.data() + size_t(iy) * size_t(row);
    uint8_t* out = blocked_.data() + padded(wx0_, wy0_ + iy);
    int32_t running = 0;
    for (int ix = 0; ix < ww_; ++ix) {
      running += counts[ix];
      out[ix] = running > 0 ? kExplored : kFree;
    }
  }
}

void CoarseGrid::seed(size_t cell, double d) {
  const float df = static_cast<float>(d);
  if (df < dist_[cell]) {
    dist_[cell] = df;
    seeds_.push_back({df, static_cast<uint32_t>(cell)});
  }
}

void CoarseGrid::computeDistances(const Eigen::Vector2d& goal) {
  if (!goal.allFinite()) throw std::invalid_argument("CoarseGrid: goal is not finite");
  goal_ = goal;
  has_distances_ = true;
  std::fill(dist_.begin(), dist_.end(), kInf);
  seeds_.clear();
  if (width_ == 0 || height_ == 0 || ww_ == 0 || wh_ == 0) return;

  int gx, gy;
  if (worldToCell(goal, gx, gy)) {
    if (!inWindow(gx, gy)) return;  // (a window is laid round the goal: never)
    const size_t cell = padded(gx, gy);
    if (blocked_[cell] == kExplored) openGoalRegion(cell);
    if (visual_layer_) openVisualGoalRegion(goal);
    seed(cell, (cellCenter(gx, gy) - goal).norm());
  } else {
    const double x_end = origin_.x() + width_ * params_.cell_size;
    const double y_end = origin_.y() + height_ * params_.cell_size;
    auto seedBorder = [&](int ix, int iy) {
      const size_t c = padded(ix, iy);
      if (blocked_[c] == kFree) seed(c, (cellCenter(ix, iy) - goal).norm());
    };
    // The border cells inside the window (all of them after build()).
    const int wy1 = wy0_ + wh_, wx1 = wx0_ + ww_;
    if (goal.x() < origin_.x() && wx0_ == 0)
      for (int iy = wy0_; iy < wy1; ++iy) seedBorder(0, iy);
    if (goal.x() >= x_end && wx1 == width_)
      for (int iy = wy0_; iy < wy1; ++iy) seedBorder(width_ - 1, iy);
    if (goal.y() < origin_.y() && wy0_ == 0)
      for (int ix = wx0_; ix < wx1; ++ix) seedBorder(ix, 0);
    if (goal.y() >= y_end && wy1 == height_)
      for (int ix = wx0_; ix < wx1; ++ix) seedBorder(ix, height_ - 1);
  }
  if (!seeds_.empty()) {
    std::sort(seeds_.begin(), seeds_.end(), [](const Seed& a, const Seed& b) { return a.d < b.d; });
    search();
  }
  for (uint32_t c : opened_) blocked_[c] = kExplored;
  opened_.clear();
  for (uint32_t c : visual_opened_) blocked_[c] = kVisual;
  visual_opened_.clear();
}

void CoarseGrid::openGoalRegion(size_t goal_cell) {
  // Read literally, a goal inside explored space (an object the robot has seen
  // but no node reaches within goal_radius) would leave every frontier at +inf
  // and the planner without a plan. The explored cells side-connected to the
  // goal's cell are opened for this one search instead: the goal is then reached
  // through its own explored region, never through unrelated explored space.
  const ptrdiff_t s = stride_;
  const ptrdiff_t sides[4] = {1, -1, s, -s};
  opened_.clear();
  blocked_[goal_cell] = kFree;
  opened_.push_back(static_cast<uint32_t>(goal_cell));
  for (size_t k = 0; k < opened_.size(); ++k) {
    for (ptrdiff_t step : sides) {
      const size_t n = static_cast<size_t>(static_cast<ptrdiff_t>(opened_[k]) + step);
      if (blocked_[n] != kExplored) continue;
      blocked_[n] = kFree;
      opened_.push_back(static_cast<uint32_t>(n));
    }
  }
}

void CoarseGrid::search() {
  // Dijkstra with a bucket queue whose bucket width is the smallest step (one
  // cell): a cell in the lowest bucket cannot be improved through another cell
  // of that bucket, so the bucket is settled in any order and the result is
  // exact. A step adds less than two widths (sqrt 2), so three rotating buckets
  // hold the whole front; seeds join when the front reaches their bucket.
  // O(cells) with no heap: the front is a list the search appends to.
  const double inv_width = 1.0 / params_.cell_size;
  auto bucketOf = [inv_width](float d) { return static_cast<int64_t>(std::floor(d * inv_width)); };
  const float straight = static_cast<float>(params_.cell_size);
  const float diagonal = static_cast<float>(params_.cell_size * std::sqrt(2.0));
  const ptrdiff_t s = stride_;
  const ptrdiff_t straight_steps[4] = {1, -1, s, -s};
  // A diagonal step needs both cells it squeezes between to be free: otherwise
  // the path would slip through the corner of two explored cells.
  const ptrdiff_t diagonal_steps[4][3] = {
      {1 + s, 1, s}, {1 - s, 1, -s}, {-1 + s, -1, s}, {-1 - s, -1, -s}};
  settled_.assign(dist_.size(), 0);
  for (auto& b : buckets_) b.clear();
  float* dist = dist_.data();
  uint8_t* settled = settled_.data();
  const uint8_t* blocked = blocked_.data();

  size_t next_seed = 0;
  int64_t current = bucketOf(seeds_.front().d);
  while (true) {
    while (next_seed < seeds_.size() && bucketOf(seeds_[next_seed].d) <= current)
      buckets_[current % 3].push_back(seeds_[next_seed++].cell);
    std::vector<uint32_t>& bucket = buckets_[current % 3];
    if (bucket.empty()) {
      if (buckets_[(current + 1) % 3].empty() && buckets_[(current + 2) % 3].empty()) {
        if (next_seed == seeds_.size()) break;
        current = bucketOf(seeds_[next_seed].d);  // skip the gap to the next seed
      } else {
        ++current;
      }
      continue;
    }
    for (size_t k = 0; k < bucket.size(); ++k) {
      const ptrdiff_t c = bucket[k];
      if (settled[c]) continue;  // an older entry of a cell settled cheaper
      settled[c] = 1;
      const float d = dist[c];
      auto relax = [&](ptrdiff_t n, float step) {
        const float nd = d + step;
        if (nd < dist[n]) {
          dist[n] = nd;
          // Never the current bucket, even if rounding puts nd on its edge.
          const int64_t b = std::max(bucketOf(nd), current + 1);
          buckets_[b % 3].push_back(static_cast<uint32_t>(n));
        }
      };
      for (ptrdiff_t step : straight_steps)
        if (!blocked[c + step]) relax(c + step, straight);
      for (const auto& step : diagonal_steps)
        if (!blocked[c + step[0]] && !blocked[c + step[1]] && !blocked[c + step[2]])
          relax(c + step[0], diagonal);
    }
    bucket.clear();
    ++current;
  }
}

double CoarseGrid::pointDistance(const Eigen::Vector2d& p, double best, size_t* cell) const {
  int ix, iy;
  if (!worldToCell(p, ix, iy)) return std::numeric_limits<double>::infinity();
  const double euclidean = (p - goal_).norm();
  // d~(p) >= |p - goal|: a point that cannot beat `best` needs no grid look-up.
  if (euclidean >= best) return std::numeric_limits<double>::infinity();
  double d_min = std::numeric_limits<double>::infinity();
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = ix + dx, ny = iy + dy;
      if (!inWindow(nx, ny)) continue;  // (the window lies inside the grid)
      const double d_cell = dist_[padded(nx, ny)];
      if (d_cell >= std::min(d_min, best)) continue;  // the hop only adds to it
      const double d = d_cell + (p - cellCenter(nx, ny)).norm();
      if (d < d_min) {
        d_min = d;
        if (cell) *cell = padded(nx, ny);
      }
    }
  }
  return std::max(d_min, euclidean);
}

double CoarseGrid::safeDistance(const std::vector<Eigen::Vector2f>& points) const {
  double best = std::numeric_limits<double>::infinity();
  if (!has_distances_) return best;
  for (const Eigen::Vector2f& p : points) {
    if (!p.allFinite()) continue;
    best = std::min(best, pointDistance(p.cast<double>(), best));
  }
  return best;
}

double CoarseGrid::safeDistance(const PlanningGraph& graph, NodeIndex index) const {
  const PlanningNode& v = graph.node(index);
  if (!v.frontier_points.empty()) return safeDistance(v.frontier_points);
  if (!has_distances_) return std::numeric_limits<double>::infinity();
  return pointDistance(v.position, std::numeric_limits<double>::infinity());
}

double CoarseGrid::bestCell(const std::vector<Eigen::Vector2f>& points, size_t& cell) const {
  double best = std::numeric_limits<double>::infinity();
  cell = 0;
  if (!has_distances_) return best;
  for (const Eigen::Vector2f& p : points) {
    if (!p.allFinite()) continue;
    size_t c = 0;
    const double d = pointDistance(p.cast<double>(), best, &c);
    if (d < best) {
      best = d;
      cell = c;
    }
  }
  return best;
}

std::optional<Eigen::Vector2d> CoarseGrid::routePoint(const std::vector<Eigen::Vector2f>& points,
                                                      double lookahead) const {
  size_t cell = 0;
  if (!std::isfinite(bestCell(points, cell))) return std::nullopt;
  return walk(cell, lookahead);
}

CoarseGrid::Way CoarseGrid::way(const std::vector<Eigen::Vector2f>& points, double lookahead) const {
  Way out;
  size_t cell = 0;
  out.distance = bestCell(points, cell);
  if (lookahead > 0.0 && std::isfinite(out.distance)) out.route_point = walk(cell, lookahead);
  return out;
}

Eigen::Vector2d CoarseGrid::walk(size_t cell, double lookahead) const {
  const auto centre = [&](size_t c) {
    const int s = stride_;
    return cellCenter(static_cast<int>(c % s) - 1 + wx0_, static_cast<int>(c / s) - 1 + wy0_);
  };
  // Downhill through the 8 neighbours; the guard ring is never downhill (+inf).
  const long s = stride_;
  const long steps[8] = {-1, 1, -s, s, -s - 1, -s + 1, s - 1, s + 1};
  double walked = 0.0;
  while (walked < lookahead) {
    size_t next = cell;
    for (long step : steps) {
      const size_t n = static_cast<size_t>(static_cast<long>(cell) + step);
      if (dist_[n] < dist_[next]) next = n;
    }
    // No lower neighbour: a seed (the goal's cell, or a border cell facing the goal),
    // from which the way runs straight to the goal.
    if (next == cell) {
      const Eigen::Vector2d from = centre(cell);
      const double left = lookahead - walked, to_goal = (goal_ - from).norm();
      return to_goal <= left ? goal_ : Eigen::Vector2d(from + (goal_ - from) * (left / to_goal));
    }
    walked += (centre(next) - centre(cell)).norm();
    cell = next;
  }
  return centre(cell);
}

}  // namespace wildos
