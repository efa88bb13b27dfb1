#include "wildos_core/synthetic/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace wildos {
namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

bool SyntheticScene::occupied(const Eigen::Vector2d& p) const {
  for (const Circle& c : circles)
    if ((p - c.center).squaredNorm() <= c.radius * c.radius) return true;
  for (const Wall& w : walls)
    if (segmentDistance(p, w.a, w.b) <= 0.5 * w.thickness) return true;
  return false;
}

float SyntheticScene::traversability(const Eigen::Vector2d& p) const {
  float t = 1.0f;
  for (const TerrainPatch& patch : patches)
    if ((p - patch.center).squaredNorm() <= patch.radius * patch.radius)
      t = std::min(t, patch.traversability);
  return t;
}

LocalMap SyntheticScene::sense(const Eigen::Vector2d& robot, const LocalMapSensor& sensor,
                               float obstacle_threshold) const {
  const double res = sensor.resolution;
  const int n = sensor.size;
  Pose2D origin;
  origin.x = std::floor(robot.x() / res - n / 2) * res;
  origin.y = std::floor(robot.y() / res - n / 2) * res;
  const Eigen::Vector2d lo(origin.x, origin.y);
  const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(n * res);

  // Rasterise only the obstacles that overlap the window.
  std::vector<uint8_t> solid(static_cast<size_t>(n) * n, 0);
  std::vector<float> ground(static_cast<size_t>(n) * n, 1.0f);
  auto cellCenter = [&](int ix, int iy) {
    return Eigen::Vector2d(origin.x + (ix + 0.5) * res, origin.y + (iy + 0.5) * res);
  };
  auto forBox = [&](Eigen::Vector2d a, Eigen::Vector2d b, auto&& f) {
    const int x0 = std::max(0, int(std::floor((a.x() - lo.x()) / res)));
    const int y0 = std::max(0, int(std::floor((a.y() - lo.y()) / res)));
    const int x1 = std::min(n - 1, int(std::floor((b.x() - lo.x()) / res)));
    const int y1 = std::min(n - 1, int(std::floor((b.y() - lo.y()) / res)));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) f(ix, iy);
  };
  for (const Circle& c : circles) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(c.radius);
    if ((c.center + r).x() < lo.x() || (c.center - r).x() > hi.x() ||
        (c.center + r).y() < lo.y() || (c.center - r).y() > hi.y())
      continue;
    forBox(c.center - r, c.center + r, [&](int ix, int iy) {
      if ((cellCenter(ix, iy) - c.center).squaredNorm() <= c.radius * c.radius)
        solid[iy * n + ix] = 1;
    });
  }
  for (const Wall& w : walls) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(0.5 * w.thickness);
    const Eigen::Vector2d a = w.a.cwiseMin(w.b) - r, b = w.a.cwiseMax(w.b) + r;
    if (b.x() < lo.x() || a.x() > hi.x() || b.y() < lo.y() || a.y() > hi.y()) continue;
    forBox(a, b, [&](int ix, int iy) {
      if (segmentDistance(cellCenter(ix, iy), w.a, w.b) <= 0.5 * w.thickness)
        solid[iy * n + ix] = 1;
    });
  }
  for (const TerrainPatch& p : patches) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(p.radius);
    forBox(p.center - r, p.center + r, [&](int ix, int iy) {
      if ((cellCenter(ix, iy) - p.center).squaredNorm() <= p.radius * p.radius)
        ground[iy * n + ix] = std::min(ground[iy * n + ix], p.traversability);
    });
  }

  // Cast rays densely enough that every cell within r_max is crossed, walking
  // each through every cell it crosses (Amanatides-Woo): a ray cannot slip past
  // the face of an obstacle at a grazing angle.
  std::vector<float> traversability(static_cast<size_t>(n) * n, LocalMap::kUnknown);
  const double max_cells = sensor.r_max / res;
  const int rays = static_cast<int>(std::ceil(2.0 * M_PI * max_cells * 2.0));
  const Eigen::Vector2d g0 = (robot - lo) / res;
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * M_PI * k / rays;
    const double dx = std::cos(a), dy = std::sin(a);
    int ix = int(std::floor(g0.x())), iy = int(std::floor(g0.y()));
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    const double delta_x = dx != 0 ? std::abs(1.0 / dx) : INFINITY;
    const double delta_y = dy != 0 ? std::abs(1.0 / dy) : INFINITY;
    double next_x = dx != 0 ? ((dx > 0 ? ix + 1 - g0.x() : g0.x() - ix) * delta_x) : INFINITY;
    double next_y = dy != 0 ? ((dy > 0 ? iy + 1 - g0.y() : g0.y() - iy) * delta_y) : INFINITY;
    double t = 0.0;
    while (t <= max_cells && ix >= 0 && iy >= 0 && ix < n && iy < n) {
      const size_t i = static_cast<size_t>(iy) * n + ix;
      if (solid[i]) {
        traversability[i] = 0.0f;
        break;
      }
      traversability[i] = ground[i];
      if (next_x < next_y) {
        t = next_x;
        next_x += delta_x;
        ix += step_x;
      } else {
        t = next_y;
        next_y += delta_y;
        iy += step_y;
      }
    }
  }
  return LocalMap(n, n, res, origin, std::move(traversability), obstacle_threshold);
}

SyntheticScene SyntheticScene::forest(uint32_t seed, const Eigen::Vector2d& lo,
                                      const Eigen::Vector2d& hi, double spacing,
                                      double tree_radius,
                                      const std::vector<Eigen::Vector2d>& route,
                                      double route_clearance) {
  SyntheticScene scene;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  // Jittered grid: even cover, no clumps that would wall off the route.
  for (double x = lo.x(); x < hi.x(); x += spacing) {
    for (double y = lo.y(); y < hi.y(); y += spacing) {
      const Eigen::Vector2d c(x + spacing * (0.5 + 0.8 * jitter(rng)),
                              y + spacing * (0.5 + 0.8 * jitter(rng)));
      if (distanceToRoute(c, route) < route_clearance + tree_radius) continue;
      scene.circles.push_back({c, tree_radius * (1.0 + 0.6 * jitter(rng))});
    }
  }
  return scene;
}

std::vector<Eigen::Vector2d> meanderingRoute(double length, double amplitude,
                                             double wavelength) {
  std::vector<Eigen::Vector2d> route{{0.0, 0.0}};
  double travelled = 0.0;
  for (double x = 0.5; travelled < length; x += 0.5) {
    const Eigen::Vector2d p(x, amplitude * std::sin(2.0 * M_PI * x / wavelength));
    travelled += (p - route.back()).norm();
    route.push_back(p);
  }
  return route;
}

std::vector<Eigen::Vector2d> resampleRoute(const std::vector<Eigen::Vector2d>& route,
                                           double step) {
  std::vector<Eigen::Vector2d> out;
  if (route.empty()) return out;
  out.push_back(route.front());
  double carry = 0.0;
  for (size_t i = 1; i < route.size(); ++i) {
    const Eigen::Vector2d a = route[i - 1], b = route[i];
    const double len = (b - a).norm();
    double t = step - carry;
    for (; t <= len; t += step) out.push_back(a + (b - a) * (t / len));
    carry = len - (t - step);
  }
  return out;
}

double distanceToRoute(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& route) {
  double best = route.empty() ? INFINITY : (p - route.front()).norm();
  for (size_t i = 1; i < route.size(); ++i)
    best = std::min(best, segmentDistance(p, route[i - 1], route[i]));
  return best;
}

std::vector<int8_t> toOccupancy(const LocalMap& map) {
  std::vector<int8_t> out(map.states().size());
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width(); ++ix) {
      const int i = map.index(ix, iy);
      out[i] = map.state(i) == CellState::kUnknown
                   ? int8_t(-1)
                   : int8_t(std::lround(100.0f * (1.0f - map.traversability(ix, iy))));
    }
  }
  return out;
}

}  // namespace wildos
