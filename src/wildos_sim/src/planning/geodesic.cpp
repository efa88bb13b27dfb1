#include "wildos_sim/planning/geodesic.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

#include "wildos_core/grid/signed_distance_field.h"

namespace wildos_sim {
namespace {

// Rows per distance-transform strip: large enough that the overlap between
// strips is small, small enough that a 500 m world needs little memory at once.
constexpr int kStripRows = 512;

// First t in [0, 1] where a + t (b - a) enters the disc, or a negative value.
double discEntry(const Vec2& a, const Vec2& b, const Vec2& centre, double radius) {
  const Vec2 d = b - a, f = a - centre;
  const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d), qc = f.squaredNorm() - radius * radius;
  if (qc <= 0.0) return 0.0;
  if (qa <= 0.0) return -1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return -1.0;
  const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
  return t >= 0.0 && t <= 1.0 ? t : -1.0;
}

}  // namespace

GeodesicPlanner::GeodesicPlanner(const WorldRaster& raster, const GeodesicConfig& config)
    : raster_(raster), config_(config) {
  const double res = raster.resolution();
  const int w = raster.width(), h = raster.height();
  factor_ = 2 * static_cast<int>(std::round(std::max(0.0, config.cell_size / res - 1.0) / 2.0)) + 1;
  cell_size_ = factor_ * res;

  // A cell centre keeps the clearance when the nearest blocked cell's centre is
  // at least clearance plus half a cell away (the clearance to its edge).
  const double threshold = config.clearance + 0.5 * res;
  const int pad = static_cast<int>(std::ceil(threshold / res)) + 1;
  clear_.assign(static_cast<size_t>(w) * h, 0);
  wildos::SignedDistanceField sdf;
  std::vector<uint8_t> region;
  for (int y0 = 0; y0 < h; y0 += kStripRows) {
    const int y1 = std::min(h, y0 + kStripRows);
    // A strip sees every blocked cell within pad rows of its core, which is all
    // that decides the clearance test there.
    const int ys = std::max(0, y0 - pad), ye = std::min(h, y1 + pad);
    region.resize(static_cast<size_t>(w) * (ye - ys));
    for (int iy = ys; iy < ye; ++iy)
      for (int ix = 0; ix < w; ++ix)
        region[static_cast<size_t>(iy - ys) * w + ix] = raster.blocked(ix, iy) ? 1 : 0;
    sdf.compute(region, w, ye - ys, res, false);
    for (int iy = y0; iy < y1; ++iy) {
      const double edge_y = std::min(iy + 1, h - iy) * res;
      for (int ix = 0; ix < w; ++ix) {
        const double edge = std::min(edge_y, std::min(ix + 1, w - ix) * res);
        clear_[raster.index(ix, iy)] = sdf.at(ix, iy - ys) >= threshold && edge >= threshold;
      }
    }
  }

  const int half = factor_ / 2;
  coarse_width_ = std::max(0, (w - half + factor_ - 1) / factor_);
  coarse_height_ = std::max(0, (h - half + factor_ - 1) / factor_);
  passable_.assign(static_cast<size_t>(coarse_width_) * coarse_height_, 0);
  for (int cy = 0; cy < coarse_height_; ++cy)
    for (int cx = 0; cx < coarse_width_; ++cx)
      passable_[coarseIndex(cx, cy)] = fineClear(cx * factor_ + half, cy * factor_ + half);
}

Vec2 GeodesicPlanner::coarseCenter(int cx, int cy) const {
  const int half = factor_ / 2;
  return raster_.cellCenter(cx * factor_ + half, cy * factor_ + half);
}

bool GeodesicPlanner::clear(const Vec2& p) const {
  int ix, iy;
  return raster_.cellOf(p, ix, iy) && fineClear(ix, iy);
}

bool GeodesicPlanner::lineClear(const Vec2& a, const Vec2& b) const {
  // Amanatides & Woo's traversal: every raster cell the segment passes through.
  const Vec2 ga = (a - raster_.origin()) / raster_.resolution();
  const Vec2 gb = (b - raster_.origin()) / raster_.resolution();
  int ix = static_cast<int>(std::floor(ga.x())), iy = static_cast<int>(std::floor(ga.y()));
  const int ex = static_cast<int>(std::floor(gb.x())), ey = static_cast<int>(std::floor(gb.y()));
  if (!raster_.inside(ix, iy) || !raster_.inside(ex, ey) || !fineClear(ix, iy)) return false;
  const Vec2 d = gb - ga;
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = d.x() != 0.0 ? std::abs(1.0 / d.x()) : inf;
  const double delta_y = d.y() != 0.0 ? std::abs(1.0 / d.y()) : inf;
  double next_x = d.x() != 0.0 ? ((ix + (step_x > 0 ? 1 : 0)) - ga.x()) / d.x() : inf;
  double next_y = d.y() != 0.0 ? ((iy + (step_y > 0 ? 1 : 0)) - ga.y()) / d.y() : inf;
  for (int n = std::abs(ex - ix) + std::abs(ey - iy); n > 0; --n) {
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    if (!raster_.inside(ix, iy) || !fineClear(ix, iy)) return false;
  }
  return true;
}

std::vector<Vec2> GeodesicPlanner::shortcut(const std::vector<Vec2>& path) const {
  // Keep a point only where the straight line from the last kept point to the
  // next one loses the clearance.
  std::vector<Vec2> out{path.front()};
  for (size_t k = 1; k < path.size(); ++k) {
    if (k + 1 < path.size() && lineClear(out.back(), path[k + 1])) continue;
    out.push_back(path[k]);
  }
  return out;
}

bool GeodesicPlanner::tighten(std::vector<Vec2>& path) const {
  // Each corner slides toward the chord of its neighbours as far as both of
  // its segments stay clear: the length only shrinks, and the corners end on
  // the obstacles' clearance boundary instead of on search-cell centres.
  bool moved = false;
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k + 1], v = path[k];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((v - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 toward = a + t * ab - v;
    if (toward.norm() < 0.5 * raster_.resolution()) continue;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 10; ++i) {
      const double mid = 0.5 * (lo + hi);
      const Vec2 c = v + mid * toward;
      if (lineClear(a, c) && lineClear(c, b)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    if (lo * toward.norm() < 0.25 * raster_.resolution()) continue;
    path[k] = v + lo * toward;
    moved = true;
  }
  return moved;
}

std::vector<Vec2> GeodesicPlanner::endAtDisc(const std::vector<Vec2>& path, const Vec2& goal,
                                             double radius) const {
  // The shortest way into the disc from a point heads for its centre.
  auto aimed = [&](const Vec2& from) {
    return Vec2(from + (goal - from) * (1.0 - radius / (goal - from).norm()));
  };
  std::vector<Vec2> out{path.front()};
  for (size_t k = 1; k < path.size(); ++k) {
    const double t = discEntry(out.back(), path[k], goal, radius);
    if (t < 0.0) {
      out.push_back(path[k]);
      continue;
    }
    const Vec2 from = out.back();
    out.push_back(lineClear(from, aimed(from)) ? aimed(from) : Vec2(from + t * (path[k] - from)));
    return out;
  }
  // The last search cell lies just outside a small disc, with a clear line in.
  out.push_back(aimed(out.back()));
  return out;
}

GeodesicPath GeodesicPlanner::shortestPath(const Vec2& start, const Vec2& goal,
                                           double goal_radius) const {
  GeodesicPath result;
  if ((start - goal).norm() <= goal_radius) {
    result.reachable = true;
    result.length = result.grid_length = 0.0;
    result.points = {start};
    return result;
  }
  const Vec2 rel = (start - raster_.origin()) / cell_size_;
  const int sx = static_cast<int>(std::floor(rel.x())), sy = static_cast<int>(std::floor(rel.y()));
  if (sx < 0 || sy < 0 || sx >= coarse_width_ || sy >= coarse_height_) return result;

  // A search cell ends the search when its centre is in the goal disc, or near
  // enough (the disc may be smaller than a cell) with a clear line into it.
  const double reach = goal_radius + 0.5 * std::sqrt(2.0) * cell_size_;
  auto ends = [&](int i, int cx, int cy) {
    if (!passable_[i]) return false;
    const Vec2 c = coarseCenter(cx, cy);
    const double d = (c - goal).norm();
    return d <= goal_radius ||
           (d <= reach && lineClear(c, c + (goal - c) * (1.0 - goal_radius / d)));
  };
  // A* with the straight-line distance to the cells that end it: admissible
  // and consistent, so each cell is settled once.
  const size_t n = passable_.size();
  std::vector<float> g(n, std::numeric_limits<float>::infinity());
  std::vector<int32_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Entry = std::pair<float, int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto heuristic = [&](int cx, int cy) {
    return static_cast<float>(std::max(0.0, (coarseCenter(cx, cy) - goal).norm() - reach));
  };
  const int s = coarseIndex(sx, sy);
  g[s] = 0.0f;
  open.push({heuristic(sx, sy), s});
  const float step = static_cast<float>(cell_size_);
  const float diagonal = static_cast<float>(cell_size_ * std::sqrt(2.0));
  int reached = -1;
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    const int cx = i % coarse_width_, cy = i / coarse_width_;
    if (ends(i, cx, cy)) {
      reached = i;
      break;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= coarse_width_ || ny >= coarse_height_) continue;
        const int j = coarseIndex(nx, ny);
        if (closed[j] || !passable_[j]) continue;
        // A diagonal step must not cut the corner of a cell without clearance.
        if (dx != 0 && dy != 0 &&
            (!passable_[coarseIndex(cx + dx, cy)] || !passable_[coarseIndex(cx, cy + dy)]))
          continue;
        const float cost = g[i] + (dx != 0 && dy != 0 ? diagonal : step);
        if (cost < g[j]) {
          g[j] = cost;
          parent[j] = i;
          open.push({cost + heuristic(nx, ny), j});
        }
      }
    }
  }
  if (reached < 0) return result;

  std::vector<Vec2> grid{start};
  {
    std::vector<Vec2> back;
    for (int i = reached; i >= 0; i = parent[i])
      back.push_back(coarseCenter(i % coarse_width_, i / coarse_width_));
    grid.insert(grid.end(), back.rbegin(), back.rend());
  }
  result.grid_length = 0.0;
  for (size_t k = 1; k < grid.size(); ++k) result.grid_length += (grid[k] - grid[k - 1]).norm();

  std::vector<Vec2> taut = shortcut(grid);
  for (int pass = 0; pass < 4; ++pass)
    if (!tighten(taut)) break;
  taut = shortcut(taut);
  result.points = endAtDisc(taut, goal, goal_radius);
  result.length = 0.0;
  for (size_t k = 1; k < result.points.size(); ++k)
    result.length += (result.points[k] - result.points[k - 1]).norm();
  result.reachable = true;
  return result;
}

}  // namespace wildos_sim
