#include "wildos_sim/sensors/obstacle_index.h"

#include <algorithm>
#include <cmath>

namespace wildos_sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Hits closer than this to the origin are the surface the ray starts on.
constexpr double kMinDistance = 1e-9;
constexpr double kParallel = 1e-12;

// Narrows [t_lo, t_hi] to the slab lo <= o + t d <= hi. `entered` tells whether the
// slab's entry face became the new t_lo (so its normal is the hit normal).
bool clipSlab(double o, double d, double lo, double hi, double& t_lo, double& t_hi,
              bool& entered, bool& enter_low_face) {
  entered = false;
  if (std::abs(d) < kParallel) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  const bool low_first = a <= b;
  if (!low_first) std::swap(a, b);
  if (a > t_lo) {
    t_lo = a;
    entered = true;
    enter_low_face = low_first;
  }
  t_hi = std::min(t_hi, b);
  return t_lo <= t_hi;
}

}  // namespace

void ObstacleIndex::prismsOf(const Obstacle& o, int32_t index, std::vector<Prism>& out) {
  Prism p{};
  p.height = o.height;
  p.obstacle = index;
  switch (o.shape) {
    case Obstacle::Shape::kCylinder:
      p.cx = o.center.x();
      p.cy = o.center.y();
      p.ax = 1.0;
      p.ay = 0.0;
      p.hx = p.hy = o.radius;
      p.circle = true;
      out.push_back(p);
      return;
    case Obstacle::Shape::kBox:
      p.cx = o.center.x();
      p.cy = o.center.y();
      p.ax = std::cos(o.yaw);
      p.ay = std::sin(o.yaw);
      p.hx = o.half_size.x();
      p.hy = o.half_size.y();
      p.circle = false;
      out.push_back(p);
      return;
    case Obstacle::Shape::kPolyline: {
      const double half = 0.5 * o.thickness;
      p.circle = false;
      p.hy = half;
      if (o.points.size() == 1) {
        p.cx = o.points[0].x();
        p.cy = o.points[0].y();
        p.ax = 1.0;
        p.ay = 0.0;
        p.hx = half;
        out.push_back(p);
        return;
      }
      for (size_t i = 1; i < o.points.size(); ++i) {
        const Vec2 a = o.points[i - 1], b = o.points[i];
        const Vec2 ab = b - a;
        const double len = ab.norm();
        const Vec2 c = 0.5 * (a + b);
        p.cx = c.x();
        p.cy = c.y();
        p.ax = len > 0 ? ab.x() / len : 1.0;
        p.ay = len > 0 ? ab.y() / len : 0.0;
        p.hx = 0.5 * len + half;
        out.push_back(p);
      }
      return;
    }
  }
}

bool ObstacleIndex::intersectPrism(const Prism& p, const Eigen::Vector3d& o,
                                   const Eigen::Vector3d& d, double max_range, double& distance,
                                   Eigen::Vector3d& normal) {
  double t_lo = -kInf, t_hi = kInf;
  bool entered = false, low_face = false;
  // Which constraint defines the entry point: 0 none, 1 z slab, 2 circle, 3 local x, 4 local y.
  int entry = 0;
  bool entry_low = false;
  if (!clipSlab(o.z(), d.z(), 0.0, p.height, t_lo, t_hi, entered, low_face)) return false;
  if (entered) entry = 1, entry_low = low_face;
  const double rx = o.x() - p.cx, ry = o.y() - p.cy;
  if (p.circle) {
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = rx * d.x() + ry * d.y();
    const double c = rx * rx + ry * ry - p.hx * p.hx;
    if (a < kParallel) {
      if (c > 0) return false;
    } else {
      const double disc = b * b - a * c;
      if (disc < 0) return false;
      const double s = std::sqrt(disc);
      const double t1 = (-b - s) / a, t2 = (-b + s) / a;
      if (t1 > t_lo) t_lo = t1, entry = 2;
      t_hi = std::min(t_hi, t2);
      if (t_lo > t_hi) return false;
    }
  } else {
    const double lx = rx * p.ax + ry * p.ay, ly = -rx * p.ay + ry * p.ax;
    const double ldx = d.x() * p.ax + d.y() * p.ay, ldy = -d.x() * p.ay + d.y() * p.ax;
    if (!clipSlab(lx, ldx, -p.hx, p.hx, t_lo, t_hi, entered, low_face)) return false;
    if (entered) entry = 3, entry_low = low_face;
    if (!clipSlab(ly, ldy, -p.hy, p.hy, t_lo, t_hi, entered, low_face)) return false;
    if (entered) entry = 4, entry_low = low_face;
  }
  if (t_lo < kMinDistance || t_lo > max_range || entry == 0) return false;
  distance = t_lo;
  switch (entry) {
    case 1: normal = Eigen::Vector3d(0, 0, entry_low ? -1.0 : 1.0); break;
    case 2:
      normal = Eigen::Vector3d((rx + t_lo * d.x()) / p.hx, (ry + t_lo * d.y()) / p.hx, 0.0);
      break;
    case 3: {
      const double s = entry_low ? -1.0 : 1.0;
      normal = Eigen::Vector3d(s * p.ax, s * p.ay, 0.0);
      break;
    }
    default: {
      const double s = entry_low ? -1.0 : 1.0;
      normal = Eigen::Vector3d(-s * p.ay, s * p.ax, 0.0);
      break;
    }
  }
  return true;
}

bool intersectObstacle(const Obstacle& obstacle, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction, double max_range, double& distance,
                       Eigen::Vector3d& normal) {
  std::vector<ObstacleIndex::Prism> prisms;
  ObstacleIndex::prismsOf(obstacle, 0, prisms);
  bool found = false;
  double best = max_range;
  for (const ObstacleIndex::Prism& p : prisms) {
    double t;
    Eigen::Vector3d n;
    if (ObstacleIndex::intersectPrism(p, origin, direction, best, t, n)) {
      best = t;
      distance = t;
      normal = n;
      found = true;
    }
  }
  return found;
}

ObstacleIndex::ObstacleIndex(const World& world, double cell_size) : cell_size_(cell_size) {
  for (size_t k = 0; k < world.obstacles.size(); ++k)
    prismsOf(world.obstacles[k], static_cast<int32_t>(k), prisms_);

  // The grid spans the world and every obstacle, even one placed outside the extent.
  std::vector<Vec2> lo(prisms_.size()), hi(prisms_.size());
  Vec2 all_lo = world.min, all_hi = world.max;
  for (size_t i = 0; i < prisms_.size(); ++i) {
    const Prism& p = prisms_[i];
    // Half extents of the rotated rectangle (or the circle) along x and y.
    const double ex = p.circle ? p.hx : std::abs(p.ax) * p.hx + std::abs(p.ay) * p.hy;
    const double ey = p.circle ? p.hx : std::abs(p.ay) * p.hx + std::abs(p.ax) * p.hy;
    lo[i] = Vec2(p.cx - ex, p.cy - ey);
    hi[i] = Vec2(p.cx + ex, p.cy + ey);
    all_lo = all_lo.cwiseMin(lo[i]);
    all_hi = all_hi.cwiseMax(hi[i]);
    max_height_ = std::max(max_height_, p.height);
  }
  grid_origin_ = all_lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((all_hi.x() - all_lo.x()) / cell_size_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((all_hi.y() - all_lo.y()) / cell_size_)));
  const size_t cells = static_cast<size_t>(nx_) * ny_;

  auto cellOf = [&](double v, double lo_v, int count) {
    return std::clamp(static_cast<int>(std::floor((v - lo_v) / cell_size_)), 0, count - 1);
  };
  auto cellRange = [&](size_t i, int& x0, int& y0, int& x1, int& y1) {
    x0 = cellOf(lo[i].x(), all_lo.x(), nx_);
    y0 = cellOf(lo[i].y(), all_lo.y(), ny_);
    x1 = cellOf(hi[i].x(), all_lo.x(), nx_);
    y1 = cellOf(hi[i].y(), all_lo.y(), ny_);
  };
  // Two passes (count, fill) build the compressed rows without per-cell vectors.
  std::vector<uint32_t> count(cells + 1, 0);
  cell_max_height_.assign(cells, 0.0f);
  for (size_t i = 0; i < prisms_.size(); ++i) {
    int x0, y0, x1, y1;
    cellRange(i, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t c = static_cast<size_t>(y) * nx_ + x;
        ++count[c + 1];
        cell_max_height_[c] = std::max(cell_max_height_[c], static_cast<float>(prisms_[i].height));
      }
  }
  for (size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_start_ = count;
  cell_items_.resize(cell_start_.back());
  for (size_t i = 0; i < prisms_.size(); ++i) {
    int x0, y0, x1, y1;
    cellRange(i, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        cell_items_[count[static_cast<size_t>(y) * nx_ + x]++] = static_cast<uint32_t>(i);
  }
}

std::vector<int> ObstacleIndex::obstaclesInCell(int cx, int cy) const {
  std::vector<int> out;
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return out;
  const size_t c = static_cast<size_t>(cy) * nx_ + cx;
  for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
    out.push_back(prisms_[cell_items_[k]].obstacle);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool ObstacleIndex::heightWindow(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                 double max_range, double& t_min, double& t_max) const {
  t_min = 0.0;
  t_max = max_range;
  if (prisms_.empty()) return false;
  // Above every obstacle, a ray can only hit one after descending to max_height_.
  if (d.z() > kParallel) {
    if (o.z() >= max_height_) return false;
    t_max = std::min(t_max, (max_height_ - o.z()) / d.z());
  } else if (d.z() < -kParallel) {
    if (o.z() > max_height_) t_min = (max_height_ - o.z()) / d.z();
    if (o.z() <= 0) return false;
    t_max = std::min(t_max, -o.z() / d.z());  // nothing lies below the ground
  } else if (o.z() > max_height_ || o.z() < 0) {
    return false;
  }
  return t_min <= t_max;
}

template <class Visit>
void ObstacleIndex::walk(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                         double t_max, Visit&& visit) const {
  const double s = cell_size_;
  const double gx0 = grid_origin_.x(), gy0 = grid_origin_.y();
  const double gx1 = gx0 + nx_ * s, gy1 = gy0 + ny_ * s;
  // Clip the ray's ground projection to the grid.
  double t0 = t_min, t1 = t_max;
  bool unused_entered, unused_low;
  if (!clipSlab(o.x(), d.x(), gx0, gx1, t0, t1, unused_entered, unused_low)) return;
  if (!clipSlab(o.y(), d.y(), gy0, gy1, t0, t1, unused_entered, unused_low)) return;
  const double px = o.x() + t0 * d.x(), py = o.y() + t0 * d.y();
  int cx = std::clamp(static_cast<int>(std::floor((px - gx0) / s)), 0, nx_ - 1);
  int cy = std::clamp(static_cast<int>(std::floor((py - gy0) / s)), 0, ny_ - 1);
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const bool move_x = std::abs(d.x()) >= kParallel, move_y = std::abs(d.y()) >= kParallel;
  const double dt_x = move_x ? s / std::abs(d.x()) : kInf;
  const double dt_y = move_y ? s / std::abs(d.y()) : kInf;
  double next_x = move_x ? (gx0 + (cx + (step_x > 0 ? 1 : 0)) * s - o.x()) / d.x() : kInf;
  double next_y = move_y ? (gy0 + (cy + (step_y > 0 ? 1 : 0)) * s - o.y()) / d.y() : kInf;
  double t_enter = t0;
  while (true) {
    const double t_exit = std::min({next_x, next_y, t1});
    if (!visit(static_cast<size_t>(cy) * nx_ + cx, t_enter, t_exit)) return;
    if (t_exit >= t1) return;
    t_enter = t_exit;
    if (next_x <= next_y) {
      cx += step_x;
      next_x += dt_x;
      if (cx < 0 || cx >= nx_) return;
    } else {
      cy += step_y;
      next_y += dt_y;
      if (cy < 0 || cy >= ny_) return;
    }
  }
}

bool ObstacleIndex::castObstacles(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double max_range, double& distance, int& obstacle,
                                  Eigen::Vector3d& normal) const {
  double t_min, t_max;
  if (!heightWindow(origin, direction, max_range, t_min, t_max)) return false;
  double best = max_range;
  int best_prism = -1;
  Eigen::Vector3d best_normal;
  const double oz = origin.z(), dz = direction.z();
  walk(origin, direction, t_min, t_max, [&](size_t c, double t_enter, double t_exit) {
    // The ray's lowest point inside the cell; above the cell's tallest prism it misses all.
    const double z_low = oz + dz * (dz < 0 ? t_exit : t_enter);
    if (z_low <= cell_max_height_[c]) {
      for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        double t;
        Eigen::Vector3d n;
        const uint32_t id = cell_items_[k];
        if (intersectPrism(prisms_[id], origin, direction, best, t, n) &&
            (t < best || best_prism < 0 || id < static_cast<uint32_t>(best_prism))) {
          best = t;
          best_prism = static_cast<int>(id);
          best_normal = n;
        }
      }
    }
    // A hit inside this cell cannot be beaten by a later cell.
    return !(best_prism >= 0 && best <= t_exit);
  });
  if (best_prism < 0) return false;
  distance = best;
  obstacle = prisms_[best_prism].obstacle;
  normal = best_normal;
  return true;
}

bool ObstacleIndex::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double max_range) const {
  double t_min, t_max;
  if (!heightWindow(origin, direction, max_range, t_min, t_max)) return false;
  bool found = false;
  const double oz = origin.z(), dz = direction.z();
  walk(origin, direction, t_min, t_max, [&](size_t c, double t_enter, double t_exit) {
    const double z_low = oz + dz * (dz < 0 ? t_exit : t_enter);
    if (z_low > cell_max_height_[c]) return true;
    for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      double t;
      Eigen::Vector3d n;
      if (intersectPrism(prisms_[cell_items_[k]], origin, direction, max_range, t, n)) {
        found = true;
        return false;
      }
    }
    return true;
  });
  return found;
}

RayHit ObstacleIndex::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           double max_range, bool ground) const {
  RayHit hit;
  double range = max_range;
  if (ground && direction.z() < -kParallel && origin.z() > 0) {
    const double t_ground = -origin.z() / direction.z();
    if (t_ground <= max_range) {
      range = t_ground;
      hit.surface = RayHit::Surface::kGround;
      hit.distance = t_ground;
      hit.normal = Eigen::Vector3d::UnitZ();
    }
  }
  double t;
  int obstacle;
  Eigen::Vector3d n;
  if (castObstacles(origin, direction, range, t, obstacle, n)) {
    hit.surface = RayHit::Surface::kObstacle;
    hit.distance = t;
    hit.obstacle = obstacle;
    hit.normal = n;
  }
  if (hit.hit()) {
    hit.point = origin + hit.distance * direction;
    if (hit.surface == RayHit::Surface::kGround) hit.point.z() = 0.0;
  }
  return hit;
}

}  // namespace wildos_sim
