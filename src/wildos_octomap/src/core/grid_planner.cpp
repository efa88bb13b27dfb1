#include "wildos_octomap/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace wildos_octomap {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Entry {
  float key;
  int cell;
  bool operator>(const Entry& o) const { return key > o.key; }
};
using MinQueue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

}  // namespace

GridPlanner::GridPlanner(const ProjectedGrid2D& grid, const Eigen::Vector2d& robot,
                         const GridPlannerParams& params)
    : grid_(grid), params_(params), traversable_(grid.size(), 0) {
  const int w = grid.width(), h = grid.height();
  for (size_t i = 0; i < grid.size(); ++i) traversable_[i] = grid.at(i) == Cell::kFree;
  // Clearance: a disc around every occupied cell is closed.
  const int r = static_cast<int>(std::ceil(params_.clearance / grid.resolution()));
  const double r2 = std::pow(params_.clearance / grid.resolution(), 2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (grid.at(x, y) != Cell::kOccupied) continue;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (dx * dx + dy * dy <= r2 && grid.contains(x + dx, y + dy))
            traversable_[grid.index(x + dx, y + dy)] = 0;
    }
  int sx, sy;
  if (!grid.cellOf(robot, sx, sy)) return;
  start_ = static_cast<int>(grid.index(sx, sy));
  const int s = static_cast<int>(std::ceil(params_.start_radius / grid.resolution()));
  const double s2 = std::pow(params_.start_radius / grid.resolution(), 2);
  for (int dy = -s; dy <= s; ++dy)
    for (int dx = -s; dx <= s; ++dx)
      if (dx * dx + dy * dy <= s2 && grid.contains(sx + dx, sy + dy) &&
          grid.at(sx + dx, sy + dy) == Cell::kUnknown)
        traversable_[grid.index(sx + dx, sy + dy)] = 1;
  traversable_[start_] = 1;  // wherever it is, the robot can leave its own cell
}

DistanceField GridPlanner::distancesFrom() const {
  DistanceField f;
  f.distance.assign(grid_.size(), kInf);
  f.parent.assign(grid_.size(), -1);
  f.start = start_;
  if (start_ < 0) return f;
  const int w = grid_.width();
  const float res = static_cast<float>(grid_.resolution());
  MinQueue queue;
  f.distance[start_] = 0.0f;
  queue.push({0.0f, start_});
  while (!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    if (e.key > f.distance[e.cell]) continue;  // a stale entry
    const int x = e.cell % w, y = e.cell / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!grid_.contains(nx, ny)) continue;
      const int n = static_cast<int>(grid_.index(nx, ny));
      if (!traversable_[n]) continue;
      const float d = e.key + (k < 4 ? res : res * static_cast<float>(M_SQRT2));
      if (d < f.distance[n]) {
        f.distance[n] = d;
        f.parent[n] = e.cell;
        queue.push({d, n});
      }
    }
  }
  return f;
}

std::vector<Eigen::Vector2d> GridPlanner::pathTo(const DistanceField& field, size_t goal_cell) const {
  std::vector<Eigen::Vector2d> path;
  if (goal_cell >= field.distance.size() || !field.reachable(goal_cell)) return path;
  const int w = grid_.width();
  for (int c = static_cast<int>(goal_cell); c >= 0; c = field.parent[c]) path.push_back(grid_.centre(c % w, c / w));
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Eigen::Vector2d> GridPlanner::astar(size_t goal_cell, double& length) const {
  length = kInf;
  std::vector<Eigen::Vector2d> path;
  if (start_ < 0 || goal_cell >= grid_.size() || !traversable_[goal_cell]) return path;
  const int w = grid_.width();
  const int gx = static_cast<int>(goal_cell) % w, gy = static_cast<int>(goal_cell) / w;
  const float res = static_cast<float>(grid_.resolution());
  auto h = [&](int c) {  // octile distance: exact on an empty 8-connected grid
    const int dx = std::abs(c % w - gx), dy = std::abs(c / w - gy);
    return res * (static_cast<float>(std::max(dx, dy) - std::min(dx, dy)) +
                  static_cast<float>(M_SQRT2) * static_cast<float>(std::min(dx, dy)));
  };
  std::vector<float> g(grid_.size(), kInf);
  std::vector<int> parent(grid_.size(), -1);
  std::vector<uint8_t> closed(grid_.size(), 0);
  MinQueue queue;
  g[start_] = 0.0f;
  queue.push({h(start_), start_});
  while (!queue.empty()) {
    const int c = queue.top().cell;
    queue.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    if (c == static_cast<int>(goal_cell)) break;
    const int x = c % w, y = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!grid_.contains(nx, ny)) continue;
      const int n = static_cast<int>(grid_.index(nx, ny));
      if (!traversable_[n] || closed[n]) continue;
      const float d = g[c] + (k < 4 ? res : res * static_cast<float>(M_SQRT2));
      if (d < g[n]) {
        g[n] = d;
        parent[n] = c;
        queue.push({d + h(n), n});
      }
    }
  }
  if (!std::isfinite(g[goal_cell])) return path;
  length = g[goal_cell];
  for (int c = static_cast<int>(goal_cell); c >= 0; c = parent[c]) path.push_back(grid_.centre(c % w, c / w));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace wildos_octomap
