#include "wildos_sim/world/procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>

#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kTrailPieceSegments = 8;
constexpr size_t kPolylinePieceSegments = 16;
constexpr double kItemSpacing = 0.3;  // between scattered items [m]

// std::mt19937's sequence is fixed by the standard; the distributions are not, so the mapping
// to numbers is ours and a seed gives the same world with every standard library.
class Rng {
 public:
  explicit Rng(uint32_t seed) : engine_(seed) {}
  // [0, 1) with 53 random bits.
  double uniform() {
    const uint64_t hi = engine_() >> 5, lo = engine_() >> 6;
    return (static_cast<double>(hi) * 67108864.0 + static_cast<double>(lo)) *
           (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double uniform(const Range& r) { return uniform(r.min, r.max); }
  // Inclusive.
  int integer(int lo, int hi) {
    return lo + std::min(hi - lo, static_cast<int>(uniform() * (hi - lo + 1)));
  }
  int integer(const Range& r) {
    return integer(static_cast<int>(std::lround(r.min)), static_cast<int>(std::lround(r.max)));
  }
  bool chance(double p) { return uniform() < p; }
  double angle() { return uniform(-kPi, kPi); }
  uint32_t seed() { return static_cast<uint32_t>(engine_()); }

 private:
  std::mt19937 engine_;
};

Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double polylineDistance(const Vec2& p, const std::vector<Vec2>& line) {
  if (line.size() == 1) return (p - line[0]).norm();
  double d = kInf;
  for (size_t i = 1; i < line.size(); ++i)
    d = std::min(d, pointSegmentDistance(p, line[i - 1], line[i]));
  return d;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double segmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                   pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

double polylinePolylineDistance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  if (p.size() == 1) return polylineDistance(p[0], q);
  if (q.size() == 1) return polylineDistance(q[0], p);
  double d = kInf;
  for (size_t i = 1; i < p.size(); ++i)
    for (size_t j = 1; j < q.size(); ++j)
      d = std::min(d, segmentSegmentDistance(p[i - 1], p[i], q[j - 1], q[j]));
  return d;
}

bool polygonContains(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                    poly[i].x())
      inside = !inside;
  }
  return inside;
}

// Distance between a closed polygon (as an area) and a polyline; 0 when they overlap.
double polygonPolylineDistance(std::vector<Vec2> polygon, const std::vector<Vec2>& line) {
  for (const Vec2& q : line)
    if (polygonContains(polygon, q)) return 0.0;
  polygon.push_back(polygon.front());
  return polylinePolylineDistance(polygon, line);
}

std::vector<Vec2> rectangleCorners(const Vec2& c, const Vec2& half, double yaw) {
  const Vec2 u = direction(yaw), v(-u.y(), u.x());
  return {c + half.x() * u + half.y() * v, c - half.x() * u + half.y() * v,
          c - half.x() * u - half.y() * v, c + half.x() * u - half.y() * v};
}

// Signed distance from p to an obstacle's footprint (negative inside cylinders and boxes).
double footprintDistance(const Obstacle& o, const Vec2& p) {
  switch (o.shape) {
    case Obstacle::Shape::kCylinder:
      return (p - o.center).norm() - o.radius;
    case Obstacle::Shape::kBox: {
      const Vec2 d = p - o.center, u = direction(o.yaw);
      const Vec2 q(std::abs(d.dot(u)) - o.half_size.x(), std::abs(cross(u, d)) - o.half_size.y());
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case Obstacle::Shape::kPolyline:
      return polylineDistance(p, o.points) - 0.5 * o.thickness;
  }
  return kInf;
}

double obstacleLineDistance(const Obstacle& o, const std::vector<Vec2>& line) {
  switch (o.shape) {
    case Obstacle::Shape::kCylinder:
      return polylineDistance(o.center, line) - o.radius;
    case Obstacle::Shape::kBox:
      return polygonPolylineDistance(rectangleCorners(o.center, o.half_size, o.yaw), line);
    case Obstacle::Shape::kPolyline:
      return polylinePolylineDistance(o.points, line) - 0.5 * o.thickness;
  }
  return kInf;
}

// A lower bound of the distance between a region and a polyline (exact except for ellipses).
double regionLineDistance(const GroundRegion& r, const std::vector<Vec2>& line) {
  switch (r.shape) {
    case GroundRegion::Shape::kCircle:
      return polylineDistance(r.center, line) - r.radii.x();
    case GroundRegion::Shape::kEllipse:
      return polylineDistance(r.center, line) - r.radii.maxCoeff();
    case GroundRegion::Shape::kRectangle:
      return polygonPolylineDistance(rectangleCorners(r.center, r.radii, r.yaw), line);
    case GroundRegion::Shape::kPolygon:
      return polygonPolylineDistance(r.points, line);
    case GroundRegion::Shape::kTrail:
      return polylinePolylineDistance(r.points, line) - 0.5 * r.width;
  }
  return kInf;
}

// Obstacle indices bucketed by footprint bounds, for the keep-clear tests of scattering.
class ObstacleBuckets {
 public:
  ObstacleBuckets(const Vec2& lo, const Vec2& hi, double cell) : lo_(lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
    buckets_.resize(static_cast<size_t>(nx_) * ny_);
  }
  void insert(int index, const Obstacle& o) {
    Vec2 lo, hi;
    o.bounds(lo, hi);
    forCells(lo, hi, [&](std::vector<int>& b) { b.push_back(index); });
  }
  template <class F>
  void forNear(const Vec2& lo, const Vec2& hi, F&& f) {
    forCells(lo, hi, [&](std::vector<int>& b) {
      for (int k : b) f(k);
    });
  }

 private:
  template <class F>
  void forCells(const Vec2& lo, const Vec2& hi, F&& f) {
    auto cellIndex = [&](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor(
                            std::clamp((v - origin) / cell_, -1.0, static_cast<double>(n)))),
                        0, n - 1);
    };
    const int x0 = cellIndex(lo.x(), lo_.x(), nx_), x1 = cellIndex(hi.x(), lo_.x(), nx_);
    const int y0 = cellIndex(lo.y(), lo_.y(), ny_), y1 = cellIndex(hi.y(), lo_.y(), ny_);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) f(buckets_[static_cast<size_t>(iy) * nx_ + ix]);
  }
  Vec2 lo_;
  double cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

Eigen::Vector3f jitter(Rng& rng, const Eigen::Vector3f& base, double amount) {
  Eigen::Vector3f c = base;
  for (int i = 0; i < 3; ++i)
    c[i] = std::clamp(c[i] + static_cast<float>(rng.uniform(-amount, amount)), 0.0f, 1.0f);
  return c;
}

bool insideBox(const Vec2& p, const Vec2& lo, const Vec2& hi, double margin) {
  return p.x() >= lo.x() + margin && p.y() >= lo.y() + margin && p.x() <= hi.x() - margin &&
         p.y() <= hi.y() - margin;
}

// ---------------------------------------------------------------- reachability

// The check's conservative stand-in for the world: obstacles and untraversable ground grow by
// `margin`, so anything that touches a cell covers its centre; the goal object is left out.
World inflatedForCheck(const World& world, double margin) {
  World out;
  out.min = world.min;
  out.max = world.max;
  out.default_ground = world.default_ground;
  out.mission = world.mission;
  const TargetObject* goal = world.object(world.mission.goal_object);
  for (size_t k = 0; k < world.obstacles.size(); ++k) {
    if (goal && static_cast<int>(k) == goal->obstacle) continue;
    Obstacle o = world.obstacles[k];
    o.radius += margin;
    o.half_size += Vec2::Constant(margin);
    o.thickness += 2.0 * margin;
    out.obstacles.push_back(std::move(o));
  }
  for (const GroundRegion& r : world.ground) {
    out.ground.push_back(r);
    if (isTraversable(r.ground)) continue;
    GroundRegion& g = out.ground.back();
    switch (r.shape) {
      case GroundRegion::Shape::kCircle:
      case GroundRegion::Shape::kRectangle:
        g.radii += Vec2::Constant(margin);
        break;
      case GroundRegion::Shape::kEllipse:
        // Scaling by 1 + margin / minor axis contains the ellipse grown by `margin`.
        g.radii *= 1.0 + margin / std::max(1e-9, r.radii.minCoeff());
        break;
      case GroundRegion::Shape::kTrail:
        g.width += 2.0 * margin;
        break;
      case GroundRegion::Shape::kPolygon: {
        // A polygon grown by a disc is the polygon plus a band along its boundary.
        GroundRegion band;
        band.ground = r.ground;
        band.shape = GroundRegion::Shape::kTrail;
        band.points = r.points;
        band.points.push_back(r.points.front());
        band.width = 2.0 * margin;
        out.ground.push_back(std::move(band));
        break;
      }
    }
  }
  return out;
}

// Squared distance transform of one row or column in place: the lower envelope of the
// parabolas rooted at every cell (Felzenszwalb and Huttenlocher).
void distanceTransform1d(float* f, int n, int stride, std::vector<int>& v, std::vector<double>& z,
                         std::vector<float>& out) {
  auto value = [&](int q) { return static_cast<double>(f[static_cast<size_t>(q) * stride]); };
  auto meet = [&](int q, int p) {
    return ((value(q) + double(q) * q) - (value(p) + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double d = q - v[k];
    out[q] = static_cast<float>(d * d + value(v[k]));
  }
  for (int q = 0; q < n; ++q) f[static_cast<size_t>(q) * stride] = out[q];
}

struct ReachGrid {
  int width = 0, height = 0;
  double resolution = 0.25;
  Vec2 origin = Vec2::Zero();
  std::vector<uint8_t> free, target;
  int start = -1;
  Vec2 goal = Vec2::Zero();
  double goal_reach = 0.0;  // bound of the target's distance from `goal`
  Vec2 center(int i) const { return origin + resolution * Vec2(i % width + 0.5, i / width + 0.5); }
};

ReachGrid buildReachGrid(const World& world, double clearance, double resolution) {
  if (!(resolution > 0) || !(clearance >= 0))
    throw std::invalid_argument("reachability: resolution must be > 0 and clearance >= 0");
  const double half_diagonal = resolution * std::sqrt(0.5);
  const WorldRaster raster(inflatedForCheck(world, half_diagonal), resolution);
  ReachGrid g;
  g.width = raster.width();
  g.height = raster.height();
  g.resolution = resolution;
  g.origin = raster.origin();

  // Squared distance [cells²] to the nearest blocked cell; the extent's edge is a blocked
  // border one cell wide.
  const int pw = g.width + 2, ph = g.height + 2;
  std::vector<float> d2(static_cast<size_t>(pw) * ph, 0.0f);
  constexpr float kFar = 1e20f;
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      if (!raster.blocked(ix, iy)) d2[static_cast<size_t>(iy + 1) * pw + ix + 1] = kFar;
  const int n = std::max(pw, ph);
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  std::vector<float> out(n);
  for (int x = 0; x < pw; ++x) distanceTransform1d(&d2[x], ph, pw, v, z, out);
  for (int y = 0; y < ph; ++y)
    distanceTransform1d(&d2[static_cast<size_t>(y) * pw], pw, 1, v, z, out);

  // Every real obstacle point is within half a diagonal h of a marked centre, so a free
  // centre at grid distance T keeps T - h. A step between two such centres is at most 2h
  // long, and its worst point keeps sqrt((T - h)² - h²): that must be the clearance.
  const double need =
      (half_diagonal + std::sqrt(clearance * clearance + half_diagonal * half_diagonal)) /
      resolution;
  const size_t cells = static_cast<size_t>(g.width) * g.height;
  g.free.assign(cells, 0);
  g.target.assign(cells, 0);
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      g.free[static_cast<size_t>(iy) * g.width + ix] =
          d2[static_cast<size_t>(iy + 1) * pw + ix + 1] >= need * need;

  const double d_reach = world.mission.d_reach;
  const TargetObject* object = world.object(world.mission.goal_object);
  const Obstacle* footprint =
      object && object->obstacle >= 0 && object->obstacle < static_cast<int>(world.obstacles.size())
          ? &world.obstacles[object->obstacle]
          : nullptr;
  g.goal = world.goalPosition();
  Vec2 lo = g.goal - Vec2::Constant(d_reach), hi = g.goal + Vec2::Constant(d_reach);
  if (footprint) {
    footprint->bounds(lo, hi);
    lo -= Vec2::Constant(d_reach);
    hi += Vec2::Constant(d_reach);
  }
  g.goal_reach = std::max((hi - g.goal).norm(), (lo - g.goal).norm());
  int x0, y0, x1, y1;
  raster.cellOf(lo, x0, y0);
  raster.cellOf(hi, x1, y1);
  for (int iy = std::max(0, y0); iy <= std::min(g.height - 1, y1); ++iy)
    for (int ix = std::max(0, x0); ix <= std::min(g.width - 1, x1); ++ix) {
      const Vec2 c = raster.cellCenter(ix, iy);
      const double d = footprint ? footprintDistance(*footprint, c) : (c - g.goal).norm();
      const size_t i = static_cast<size_t>(iy) * g.width + ix;
      g.target[i] = d <= d_reach && g.free[i];
    }

  int sx, sy;
  if (raster.cellOf(world.mission.start, sx, sy) && g.free[static_cast<size_t>(sy) * g.width + sx])
    g.start = sy * g.width + sx;
  return g;
}

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Neighbours of cell i that the robot can step to; diagonal steps need both side cells free
// so that the path never cuts a blocked corner.
template <class F>
void forSteps(const ReachGrid& g, int i, F&& f) {
  const int x = i % g.width, y = i / g.width;
  for (int k = 0; k < 8; ++k) {
    const int nx = x + kDx[k], ny = y + kDy[k];
    if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) continue;
    const int j = ny * g.width + nx;
    if (!g.free[j]) continue;
    if (k >= 4 && (!g.free[y * g.width + nx] || !g.free[ny * g.width + x])) continue;
    f(j, k >= 4 ? std::sqrt(2.0) : 1.0);
  }
}

// ---------------------------------------------------------------- world editing

// Drops obstacles (never target objects) and untraversable regions within `half_width` of
// the polyline, keeping object <-> obstacle links valid.
void clearAlong(World& world, const std::vector<Vec2>& line, double half_width) {
  std::vector<Obstacle> kept;
  for (const Obstacle& o : world.obstacles) {
    if (o.object < 0 && obstacleLineDistance(o, line) < half_width) continue;
    if (o.object >= 0) world.objects[o.object].obstacle = static_cast<int>(kept.size());
    kept.push_back(o);
  }
  world.obstacles = std::move(kept);
  world.ground.erase(std::remove_if(world.ground.begin(), world.ground.end(),
                                    [&](const GroundRegion& r) {
                                      return !isTraversable(r.ground) &&
                                             regionLineDistance(r, line) < half_width;
                                    }),
                     world.ground.end());
}

// g0 `error` from the goal in a direction drawn from rng: the first draw whose point lies
// inside the extent, on traversable ground and outside every obstacle (a g0 inside a building
// or a pond would be a prior no operator gives). Redrawing keeps the direction uniform over
// the free ones; a sweep of whole degrees settles the rare case where draws keep missing.
Vec2 placePriorFrom(const World& world, const Vec2& goal, double error, Rng& rng) {
  if (error <= 0) return goal;
  auto fits = [&](const Vec2& g0) {
    return insideBox(g0, world.min, world.max, 0.0) && isTraversable(world.groundAt(g0)) &&
           std::none_of(world.obstacles.begin(), world.obstacles.end(),
                        [&](const Obstacle& o) { return o.footprintContains(g0); });
  };
  const double a0 = rng.angle();
  if (fits(goal + error * direction(a0))) return goal + error * direction(a0);
  for (int k = 0; k < 256; ++k) {
    const Vec2 g0 = goal + error * direction(rng.angle());
    if (fits(g0)) return g0;
  }
  for (int k = 1; k < 360; ++k) {
    const Vec2 g0 = goal + error * direction(a0 + k * kPi / 180.0);
    if (fits(g0)) return g0;
  }
  char what[160];
  std::snprintf(what, sizeof(what), "no prior goal %.1f m from (%.1f, %.1f) lies inside the extent, "
                "on traversable ground and outside every obstacle", error, goal.x(), goal.y());
  throw std::invalid_argument(what);
}

GroundRegion ellipseRegion(GroundClass ground, const Vec2& c, const Vec2& radii, double yaw) {
  GroundRegion r;
  r.ground = ground;
  r.shape = GroundRegion::Shape::kEllipse;
  r.center = c;
  r.radii = radii;
  r.yaw = yaw;
  return r;
}

GroundRegion boxPolygon(GroundClass ground, const Vec2& lo, const Vec2& hi) {
  GroundRegion r;
  r.ground = ground;
  r.shape = GroundRegion::Shape::kPolygon;
  r.points = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  return r;
}

Obstacle box(ObstacleKind kind, const Vec2& c, const Vec2& size, double yaw, double height,
             const Eigen::Vector3f& colour) {
  Obstacle o;
  o.kind = kind;
  o.shape = Obstacle::Shape::kBox;
  o.center = c;
  o.half_size = 0.5 * size;
  o.yaw = yaw;
  o.height = height;
  o.colour = colour;
  return o;
}

// ---------------------------------------------------------------- off-road

// Catmull-Rom through the control points, sampled about every `step` metres.
std::vector<Vec2> smoothCurve(const std::vector<Vec2>& c, double step) {
  std::vector<Vec2> out{c.front()};
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const Vec2& p0 = c[i == 0 ? 0 : i - 1];
    const Vec2& p1 = c[i];
    const Vec2& p2 = c[i + 1];
    const Vec2& p3 = c[std::min(i + 2, c.size() - 1)];
    const int n = std::max(1, static_cast<int>(std::ceil((p2 - p1).norm() / step)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * (2.0 * p1 + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                           (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3));
    }
  }
  return out;
}

std::vector<Vec2> windingTrail(Rng& rng, const Vec2& from, const Vec2& to, const World& world) {
  const Vec2 d = to - from;
  const double length = d.norm();
  const Vec2 normal = Vec2(-d.y(), d.x()) / length;
  const int k = std::max(2, static_cast<int>(std::ceil(length / 20.0)));
  const double amplitude = std::min(0.12 * length, 20.0);
  std::vector<Vec2> control{from};
  double offset = 0.0;
  for (int i = 1; i < k; ++i) {
    offset = 0.6 * offset + amplitude * rng.uniform(-1.0, 1.0);
    // Offsets fade out near both ends so the trail starts and ends on the mission points.
    const double t = static_cast<double>(i) / k;
    const double fade = std::min(1.0, 4.0 * std::min(t, 1.0 - t));
    Vec2 p = from + t * d + fade * offset * normal;
    p = p.cwiseMax(world.min + Vec2::Constant(3.0)).cwiseMin(world.max - Vec2::Constant(3.0));
    control.push_back(p);
  }
  control.push_back(to);
  return smoothCurve(control, 3.0);
}

std::vector<Vec2> sideTrail(Rng& rng, const Vec2& from, double heading, double length,
                            const World& world) {
  std::vector<Vec2> control{from};
  Vec2 p = from;
  for (double s = 0.0; s < length; s += 15.0) {
    heading += rng.uniform(-0.5, 0.5);
    p += 15.0 * direction(heading);
    if (!insideBox(p, world.min, world.max, 3.0)) break;
    control.push_back(p);
  }
  return control.size() < 2 ? std::vector<Vec2>{} : smoothCurve(control, 3.0);
}

std::pair<Vec2, Vec2> placeStartGoal(Rng& rng, const ProceduralSpec& spec, const World& world,
                                     double margin) {
  const Vec2 lo = world.min + Vec2::Constant(margin), hi = world.max - Vec2::Constant(margin);
  // Many tries: in a long strip only starts near an end, heading along it, fit a long goal.
  for (int attempt = 0; attempt < 1024; ++attempt) {
    const Vec2 start(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    const double a0 = rng.angle();
    for (int k = 0; k < 32; ++k) {
      const Vec2 goal = start + spec.goal_distance * direction(a0 + k * (2.0 * kPi / 32.0));
      if (insideBox(goal, world.min, world.max, margin)) return {start, goal};
    }
  }
  throw std::invalid_argument("generateWorld: goal_distance does not fit in the extent");
}

World generateOffRoad(const ProceduralSpec& spec, Rng& rng, std::vector<Vec2>& route,
                      double& route_half_width) {
  World w;
  w.name = "off_road_" + std::to_string(spec.seed);
  w.min = -0.5 * spec.size;
  w.max = 0.5 * spec.size;
  w.default_ground = GroundClass::kGrass;
  const double area = spec.size.prod();
  const auto [start, goal] =
      placeStartGoal(rng, spec, w, std::min(15.0, 0.1 * spec.size.minCoeff()));
  w.mission.start = start;

  const int patches = static_cast<int>(std::lround(area / 6000.0));
  for (int i = 0; i < patches; ++i) {
    const double pick = rng.uniform();
    const GroundClass g = pick < 0.7    ? GroundClass::kDirt
                          : pick < 0.85 ? GroundClass::kSand
                          : pick < 0.95 ? GroundClass::kGravel
                                        : GroundClass::kMulch;
    const Vec2 c(rng.uniform(w.min.x(), w.max.x()), rng.uniform(w.min.y(), w.max.y()));
    const double a = rng.uniform(3.0, 12.0);
    w.ground.push_back(ellipseRegion(g, c, Vec2(a, a * rng.uniform(0.4, 1.0)), rng.angle()));
  }

  route = windingTrail(rng, start, goal, w);
  w.mission.start_yaw = std::atan2(route[1].y() - route[0].y(), route[1].x() - route[0].x());
  const double trail_width = rng.uniform(2.0, 3.0);
  route_half_width = 0.5 * trail_width;
  addTrail(w, GroundClass::kDirt, route, trail_width);
  const int branches = 1 + static_cast<int>(area / 50000.0);
  for (int i = 0; i < branches; ++i) {
    const size_t at = static_cast<size_t>(rng.integer(1, static_cast<int>(route.size()) - 2));
    const Vec2 along = route[at + 1] - route[at - 1];
    const double side = rng.chance(0.5) ? 1.0 : -1.0;
    const double heading = std::atan2(along.y(), along.x()) + side * rng.uniform(0.7, 1.7);
    const double length =
        rng.uniform(20.0, std::max(25.0, std::min(120.0, 0.3 * spec.size.minCoeff())));
    const std::vector<Vec2> branch = sideTrail(rng, route[at], heading, length, w);
    if (!branch.empty()) addTrail(w, GroundClass::kDirt, branch, rng.uniform(1.5, 2.5));
  }

  // Ponds may flood trails (a dead end worth exploring) but not the mission's end points.
  const int ponds = static_cast<int>(std::lround(spec.density * area / 30000.0));
  for (int i = 0; i < ponds; ++i) {
    const Vec2 c(rng.uniform(w.min.x(), w.max.x()), rng.uniform(w.min.y(), w.max.y()));
    const double a = rng.uniform(4.0, 18.0), b = a * rng.uniform(0.5, 1.0);
    const double yaw = rng.angle();
    if ((c - start).norm() < a + 8.0 || (c - goal).norm() < a + 8.0) continue;
    w.ground.push_back(ellipseRegion(GroundClass::kWater, c, Vec2(a, b), yaw));
  }

  TargetSpec target = targetPreset(spec.goal_object);
  target.position = goal;
  target.yaw = rng.angle();
  addTargetObject(w, target);
  w.mission.goal_object = target.name;

  ClutterSpec clutter;
  clutter.seed = rng.seed();
  clutter.tree_clusters = static_cast<int>(std::lround(spec.density * area / 1000.0));
  clutter.trees_per_cluster = {1, 12};
  clutter.cluster_radius = {3, 10};
  clutter.bushes = static_cast<int>(std::lround(spec.density * area / 1500.0));
  clutter.bush_radius = {0.8, 3.5};
  clutter.rocks = static_cast<int>(std::lround(spec.density * area / 2000.0));
  clutter.rock_radius = {0.2, 0.8};
  clutter.rock_height = {0.2, 1.2};
  clutter.clear_trails = 1.0;
  clutter.clear_start = 4.0;
  clutter.clear_goal = 4.0;
  scatterClutter(clutter, w);
  return w;
}

// ---------------------------------------------------------------- urban

struct Road {
  bool vertical = false;  // runs along y at x = c, else along x at y = c
  double c = 0.0;
  double half_width = 4.0;
  double pavement = 3.0;
  double outer() const { return half_width + pavement; }
};

Vec2 onRoad(const Road& r, double along, double offset = 0.0) {
  return r.vertical ? Vec2(r.c + offset, along) : Vec2(along, r.c + offset);
}

std::vector<double> roadPositions(Rng& rng, double lo, double hi) {
  std::vector<double> out;
  for (double p = lo + rng.uniform(20.0, 45.0); p < hi - 20.0; p += rng.uniform(45.0, 85.0))
    out.push_back(p);
  if (out.size() < 2) out = {lo + (hi - lo) / 3.0, lo + 2.0 * (hi - lo) / 3.0};
  return out;
}

// The intervals between roads (and the extent's edges) along one axis.
std::vector<std::pair<double, double>> blockSpans(const std::vector<Road>& roads, double lo,
                                                  double hi) {
  std::vector<std::pair<double, double>> spans;
  double from = lo;
  for (const Road& r : roads) {
    spans.emplace_back(from, r.c - r.outer());
    from = r.c + r.outer();
  }
  spans.emplace_back(from, hi);
  return spans;
}

const Eigen::Vector3f kCarColours[] = {{0.75f, 0.1f, 0.1f},   {0.1f, 0.2f, 0.6f},
                                       {0.85f, 0.85f, 0.85f}, {0.1f, 0.1f, 0.1f},
                                       {0.6f, 0.6f, 0.62f},   {0.2f, 0.45f, 0.25f}};

Obstacle car(Rng& rng, const Vec2& c, double yaw) {
  return box(ObstacleKind::kCar, c, Vec2(4.5, 1.8), yaw, 1.5, kCarColours[rng.integer(0, 5)]);
}

void addBuildings(Rng& rng, World& w, const Vec2& lo, const Vec2& hi) {
  const Vec2 size = hi - lo;
  const int axis = size.x() >= size.y() ? 0 : 1;
  const int max_parcels = std::clamp(static_cast<int>(size[axis] / 22.0), 1, 3);
  const int parcels = rng.integer(1, max_parcels);
  for (int k = 0; k < parcels; ++k) {
    Vec2 plo = lo, phi = hi;
    plo[axis] = lo[axis] + size[axis] * k / parcels;
    phi[axis] = lo[axis] + size[axis] * (k + 1) / parcels;
    Vec2 blo = plo + Vec2(rng.uniform(1.0, 4.0), rng.uniform(1.0, 4.0));
    Vec2 bhi = phi - Vec2(rng.uniform(1.0, 4.0), rng.uniform(1.0, 4.0));
    if ((bhi - blo).minCoeff() < 4.0) continue;
    const Eigen::Vector3f colour = jitter(rng,
                                          rng.chance(0.5) ? Eigen::Vector3f(0.76f, 0.70f, 0.60f)
                                                          : Eigen::Vector3f(0.62f, 0.62f, 0.64f),
                                          0.08);
    w.obstacles.push_back(box(ObstacleKind::kBuilding, 0.5 * (blo + bhi), bhi - blo, 0.0,
                              rng.uniform(6.0, 25.0), colour));
  }
}

void addParkingLot(Rng& rng, World& w, const Vec2& lo, const Vec2& hi) {
  w.ground.push_back(boxPolygon(GroundClass::kAsphalt, lo, hi));
  const bool along_x = (hi - lo).x() >= (hi - lo).y();
  const int a = along_x ? 0 : 1, b = 1 - a;
  // Rows of cars parked side by side, 2.6 m apart, with a 6 m aisle between rows.
  for (double row = lo[b] + 3.0; row + 2.5 <= hi[b]; row += 11.0)
    for (double s = lo[a] + 2.0; s + 1.0 <= hi[a]; s += 2.6) {
      if (!rng.chance(0.7)) continue;
      Vec2 c;
      c[a] = s;
      c[b] = row;
      w.obstacles.push_back(car(rng, c, along_x ? 0.5 * kPi : 0.0));
    }
}

void addBlockWall(Rng& rng, World& w, const Vec2& lo, const Vec2& hi) {
  const Vec2 a = lo + Vec2::Constant(0.5), b = hi - Vec2::Constant(0.5);
  const std::vector<Vec2> ring{a, Vec2(b.x(), a.y()), b, Vec2(a.x(), b.y())};
  // The gate (4 m) sits on a random side; the wall runs round from one gate post to the other.
  const int side = rng.integer(0, 3);
  const Vec2 p = ring[side], q = ring[(side + 1) % 4];
  const double len = (q - p).norm();
  if (len < 8.0) return;
  const double at = rng.uniform(2.0, len - 6.0);
  const Vec2 u = (q - p) / len;
  std::vector<Vec2> wall{p + (at + 4.0) * u};
  for (int k = 1; k <= 4; ++k) wall.push_back(ring[(side + k) % 4]);
  wall.push_back(p + at * u);
  Obstacle proto;
  proto.kind = ObstacleKind::kWall;
  proto.thickness = 0.3;
  proto.height = 2.0;
  proto.colour = Eigen::Vector3f(0.6f, 0.58f, 0.55f);
  addPolylineObstacle(w, proto, wall);
}

World generateUrban(const ProceduralSpec& spec, Rng& rng, std::vector<Vec2>& route,
                    double& route_half_width) {
  World w;
  w.name = "urban_" + std::to_string(spec.seed);
  w.min = -0.5 * spec.size;
  w.max = 0.5 * spec.size;
  w.default_ground = GroundClass::kGrass;
  std::vector<Road> columns, rows;
  for (double x : roadPositions(rng, w.min.x(), w.max.x()))
    columns.push_back({true, x, rng.uniform(3.5, 5.0), rng.uniform(2.5, 3.5)});
  for (double y : roadPositions(rng, w.min.y(), w.max.y()))
    rows.push_back({false, y, rng.uniform(3.5, 5.0), rng.uniform(2.5, 3.5)});
  std::vector<Road> roads = columns;
  roads.insert(roads.end(), rows.begin(), rows.end());
  auto span = [&](const Road& r, double offset_lo, double offset_hi) {
    return r.vertical
               ? std::make_pair(Vec2(r.c + offset_lo, w.min.y()), Vec2(r.c + offset_hi, w.max.y()))
               : std::make_pair(Vec2(w.min.x(), r.c + offset_lo), Vec2(w.max.x(), r.c + offset_hi));
  };
  // Pavements first, then all roads, so that crossings are asphalt.
  for (const Road& r : roads) {
    const auto [lo, hi] = span(r, -r.outer(), r.outer());
    w.ground.push_back(boxPolygon(GroundClass::kConcrete, lo, hi));
  }
  for (const Road& r : roads) {
    const auto [lo, hi] = span(r, -r.half_width, r.half_width);
    w.ground.push_back(boxPolygon(GroundClass::kAsphalt, lo, hi));
  }
  auto crossings = [&](const Road& r) -> const std::vector<Road>& {
    return r.vertical ? rows : columns;
  };
  auto nearCrossing = [&](const Road& r, double along, double margin) {
    for (const Road& x : crossings(r))
      if (std::abs(along - x.c) < x.outer() + margin) return true;
    return false;
  };

  // Start on a road's centre line, goal on a pavement exactly goal_distance away; a start
  // with no such pavement point is drawn again.
  struct Candidate {
    size_t road;
    Vec2 p;
  };
  size_t start_road = 0;
  Vec2 start = Vec2::Zero();
  std::vector<Candidate> candidates;
  for (int attempt = 0; attempt < 64 && candidates.empty(); ++attempt) {
    start_road = static_cast<size_t>(rng.integer(0, static_cast<int>(roads.size()) - 1));
    const Road& r0 = roads[start_road];
    const double lo = r0.vertical ? w.min.y() : w.min.x(), hi = r0.vertical ? w.max.y() : w.max.x();
    start = onRoad(r0, rng.uniform(lo + 12.0, hi - 12.0));
    for (size_t i = 0; i < roads.size(); ++i) {
      const Road& r = roads[i];
      for (double side : {-1.0, 1.0}) {
        const double offset = side * (r.half_width + 0.5 * r.pavement);
        const double across = r.vertical ? r.c + offset - start.x() : r.c + offset - start.y();
        if (std::abs(across) > spec.goal_distance) continue;
        const double reach = std::sqrt(spec.goal_distance * spec.goal_distance - across * across);
        for (double sign : {-1.0, 1.0}) {
          const double along = (r.vertical ? start.y() : start.x()) + sign * reach;
          const Vec2 p = onRoad(r, along, offset);
          if (insideBox(p, w.min, w.max, 10.0) && !nearCrossing(r, along, 3.0))
            candidates.push_back({i, p});
        }
      }
    }
  }
  if (candidates.empty())
    throw std::invalid_argument("generateWorld: no pavement point at goal_distance from a start");
  const Road& rs = roads[start_road];
  const Candidate goal = candidates[rng.integer(0, static_cast<int>(candidates.size()) - 1)];
  const Road& rg = roads[goal.road];
  w.mission.start = start;
  const Vec2 ahead =
      rs.vertical ? Vec2(0, goal.p.y() - start.y()) : Vec2(goal.p.x() - start.x(), 0);
  w.mission.start_yaw = std::atan2(ahead.y(), ahead.x());

  // The route the generator vouches for: along the start's road, across, and onto the goal.
  const Vec2 goal_on_centre = onRoad(rg, rg.vertical ? goal.p.y() : goal.p.x());
  route = {start};
  if (rs.vertical != rg.vertical) {
    route.push_back(rs.vertical ? Vec2(rs.c, rg.c) : Vec2(rg.c, rs.c));
  } else if (goal.road != start_road) {
    const double along = rs.vertical ? start.y() : start.x();
    const Road* via = &crossings(rs).front();
    for (const Road& x : crossings(rs))
      if (std::abs(x.c - along) < std::abs(via->c - along)) via = &x;
    route.push_back(onRoad(rs, via->c));
    route.push_back(onRoad(rg, via->c));
  }
  route.push_back(goal_on_centre);
  route.push_back(goal.p);
  route_half_width = 0.5;

  const double keep = 8.0;
  auto nearMission = [&](const Vec2& p, double margin) {
    return (p - start).norm() < margin || (p - goal.p).norm() < margin;
  };

  // Blocks between the roads: buildings, parking lots, parks, some walled.
  const auto xs = blockSpans(columns, w.min.x(), w.max.x());
  const auto ys = blockSpans(rows, w.min.y(), w.max.y());
  for (const auto& [x0, x1] : xs)
    for (const auto& [y0, y1] : ys) {
      const Vec2 lo(x0, y0), hi(x1, y1);
      if ((hi - lo).minCoeff() < 10.0) continue;
      const double use = rng.uniform();
      if (use < 0.12) {
        ClutterSpec park;
        park.seed = rng.seed();
        park.area_min = lo + Vec2::Constant(1.0);
        park.area_max = hi - Vec2::Constant(1.0);
        park.on = {GroundClass::kGrass};
        park.tree_clusters = static_cast<int>(std::lround((hi - lo).prod() / 600.0));
        park.trees_per_cluster = {1, 4};
        park.clear_obstacles = 1.0;
        scatterClutter(park, w);
      } else if (use < 0.25) {
        addParkingLot(rng, w, lo + Vec2::Constant(1.0), hi - Vec2::Constant(1.0));
      } else {
        if (rng.chance(0.2)) addBlockWall(rng, w, lo, hi);
        addBuildings(rng, w, lo + Vec2::Constant(1.0), hi - Vec2::Constant(1.0));
      }
    }

  for (const Road& r : roads) {
    const double lo = r.vertical ? w.min.y() : w.min.x(), hi = r.vertical ? w.max.y() : w.max.x();
    const double yaw = r.vertical ? 0.5 * kPi : 0.0;
    // Cars parked at both kerbs leave the middle of the road open.
    for (double side : {-1.0, 1.0})
      for (double a = lo + 5.0; a < hi - 5.0; a += rng.uniform(6.5, 12.0)) {
        const Vec2 c = onRoad(r, a, side * (r.half_width - 1.3));
        if (nearCrossing(r, a, 6.0) || nearMission(c, keep) || !rng.chance(0.45 * spec.density))
          continue;
        w.obstacles.push_back(car(rng, c, yaw));
      }
    // Street trees in the outer part of the pavements.
    for (double side : {-1.0, 1.0})
      for (double a = lo + 5.0; a < hi - 5.0; a += rng.uniform(10.0, 18.0)) {
        const Vec2 c = onRoad(r, a, side * (r.half_width + 0.75 * r.pavement));
        if (nearCrossing(r, a, 2.0) || nearMission(c, keep) || !rng.chance(0.6)) continue;
        Obstacle t;
        t.kind = ObstacleKind::kTree;
        t.center = c;
        t.radius = rng.uniform(0.25, 0.35);
        t.height = rng.uniform(6.0, 10.0);
        t.colour = jitter(rng, Eigen::Vector3f(0.2f, 0.38f, 0.15f), 0.05);
        w.obstacles.push_back(t);
      }
    // Now and then a fence closes a stretch between two crossings: dead ends to recover from.
    std::vector<double> stops{lo};
    for (const Road& x : crossings(r)) stops.push_back(x.c);
    stops.push_back(hi);
    for (size_t k = 1; k < stops.size(); ++k) {
      const double a0 = stops[k - 1], a1 = stops[k];
      if (!rng.chance(0.08 * spec.density)) continue;
      const double mid = 0.5 * (a0 + a1);
      const double s = r.vertical ? start.y() : start.x(), g = r.vertical ? goal.p.y() : goal.p.x();
      const bool holds_mission = (&r == &rs && s > a0 && s < a1) || (&r == &rg && g > a0 && g < a1);
      if (holds_mission || a1 - a0 < 20.0) continue;
      Obstacle fence;
      fence.kind = ObstacleKind::kFence;
      fence.thickness = 0.2;
      fence.height = 1.2;
      fence.colour = Eigen::Vector3f(0.85f, 0.45f, 0.1f);
      addPolylineObstacle(w, fence, {onRoad(r, mid, -r.outer()), onRoad(r, mid, r.outer())});
    }
  }

  TargetSpec target = targetPreset(spec.goal_object);
  target.position = goal.p;
  target.yaw = rg.vertical ? 0.5 * kPi : 0.0;
  addTargetObject(w, target);
  w.mission.goal_object = target.name;
  return w;
}

}  // namespace

// ---------------------------------------------------------------- public

TargetSpec targetPreset(const std::string& name) {
  TargetSpec s;
  s.name = name;
  if (name == "water tank") {
    s.shape = TargetSpec::Shape::kCylinder;
    s.radius = 1.2;
    s.height = 2.5;
    s.colour = {0.85f, 0.87f, 0.9f};
  } else if (name == "orange flag") {
    s.shape = TargetSpec::Shape::kCylinder;
    s.radius = 0.3;
    s.height = 2.0;
    s.colour = {1.0f, 0.5f, 0.0f};
  } else if (name == "garbage container") {
    s.shape = TargetSpec::Shape::kBox;
    s.size = Vec2(2.0, 1.2);
    s.height = 1.4;
    s.colour = {0.15f, 0.4f, 0.2f};
  } else if (name == "golf cart") {
    s.shape = TargetSpec::Shape::kBox;
    s.size = Vec2(2.4, 1.3);
    s.height = 1.8;
    s.colour = {0.95f, 0.95f, 0.92f};
  } else if (name == "sign") {
    s.shape = TargetSpec::Shape::kSign;
    s.size = Vec2(1.2, 0.1);
    s.height = 2.2;
    s.colour = {0.8f, 0.1f, 0.1f};
  } else {
    s.shape = TargetSpec::Shape::kBox;
    s.size = Vec2(1.0, 1.0);
    s.height = 1.0;
    s.colour = {0.5f, 0.5f, 0.5f};
  }
  return s;
}

int addTargetObject(World& world, const TargetSpec& spec) {
  Obstacle o;
  o.kind = ObstacleKind::kObject;
  o.center = spec.position;
  o.height = spec.height;
  o.colour = spec.colour;
  if (spec.shape == TargetSpec::Shape::kCylinder) {
    o.shape = Obstacle::Shape::kCylinder;
    o.radius = spec.radius;
  } else {
    o.shape = Obstacle::Shape::kBox;
    o.half_size = 0.5 * spec.size;
    o.yaw = spec.yaw;
  }
  const int index = static_cast<int>(world.objects.size());
  o.object = index;
  TargetObject t;
  t.name = spec.name;
  t.obstacle = static_cast<int>(world.obstacles.size());
  t.position = spec.position;
  t.height = spec.height;
  world.obstacles.push_back(o);
  world.objects.push_back(t);
  return index;
}

void addTrail(World& world, GroundClass ground, const std::vector<Vec2>& points, double width) {
  for (size_t first = 0; first + 1 < points.size(); first += kTrailPieceSegments) {
    GroundRegion r;
    r.ground = ground;
    r.shape = GroundRegion::Shape::kTrail;
    r.width = width;
    const size_t last = std::min(points.size() - 1, first + kTrailPieceSegments);
    r.points.assign(points.begin() + first, points.begin() + last + 1);
    world.ground.push_back(std::move(r));
  }
}

std::vector<Vec2> sampleEllipseArc(const Vec2& c, const Vec2& radii, double yaw, double a0, double a1,
                                   double spacing) {
  int n = std::max(1, static_cast<int>(std::ceil((a1 - a0) * radii.maxCoeff() / spacing)));
  while (true) {
    std::vector<Vec2> pts;
    double longest = 0.0;
    for (int k = 0; k <= n; ++k) {
      // Polar form about the centre, so that gap angles mean the same for circles and ellipses.
      const double theta = a0 + (a1 - a0) * k / n, phi = theta - yaw;
      const double r = radii.x() * radii.y() / std::hypot(radii.y() * std::cos(phi), radii.x() * std::sin(phi));
      pts.push_back(c + r * Vec2(std::cos(theta), std::sin(theta)));
      if (k > 0) longest = std::max(longest, (pts[k] - pts[k - 1]).norm());
    }
    if (longest <= spacing) return pts;
    n = static_cast<int>(std::ceil(n * longest / spacing)) + 1;
  }
}

void addPolylineObstacle(World& world, const Obstacle& prototype, const std::vector<Vec2>& points) {
  for (size_t first = 0; first + 1 < points.size(); first += kPolylinePieceSegments) {
    Obstacle o = prototype;
    o.shape = Obstacle::Shape::kPolyline;
    o.object = -1;
    const size_t last = std::min(points.size() - 1, first + kPolylinePieceSegments);
    o.points.assign(points.begin() + first, points.begin() + last + 1);
    world.obstacles.push_back(std::move(o));
  }
}

std::vector<Vec2> addDistractorFences(World& world, int count, uint32_t seed) {
  Rng rng(seed);
  const Vec2 goal = world.goalPosition();
  std::vector<Vec2> all;
  // Fewer in a world too small to keep them clear of the goal.
  for (int k = 0, tries = 0; k < count && tries < 1000 * count; ++tries) {
    const Vec2 c(rng.uniform(world.min.x(), world.max.x()), rng.uniform(world.min.y(), world.max.y()));
    const double r = rng.uniform(6.0, 22.0);
    if ((goal - c).norm() < r + 4.0) continue;  // the goal neither enclosed nor touched
    const Vec2 radii(r, r * rng.uniform(0.6, 1.0));
    const double a0 = rng.uniform(0.0, 2.0 * kPi), span = rng.chance(0.5) ? 2.0 * kPi : rng.uniform(1.5, 5.0);
    Obstacle fence;
    fence.kind = ObstacleKind::kFence;
    fence.thickness = 0.15;
    fence.height = rng.uniform(1.2, 1.8);
    const float grey = static_cast<float>(rng.uniform(0.45, 0.8));
    fence.colour = Eigen::Vector3f(grey, grey, grey + 0.03f);
    const std::vector<Vec2> points = sampleEllipseArc(c, radii, rng.uniform(0.0, kPi), a0, a0 + span, 0.5);
    addPolylineObstacle(world, fence, points);
    all.insert(all.end(), points.begin(), points.end());
    ++k;
  }
  return all;
}

void scatterClutter(const ClutterSpec& spec, World& world) {
  Rng rng(spec.seed);
  Vec2 lo = world.min, hi = world.max;
  if (spec.area_min != spec.area_max) {
    lo = lo.cwiseMax(spec.area_min);
    hi = hi.cwiseMin(spec.area_max);
  }
  if ((hi - lo).minCoeff() <= 0) return;

  const size_t authored = world.obstacles.size();
  ObstacleBuckets buckets(world.min, world.max, 8.0);
  for (size_t k = 0; k < authored; ++k) buckets.insert(static_cast<int>(k), world.obstacles[k]);
  struct Band {
    std::vector<Vec2> points;
    double half_width;
    Vec2 lo, hi;
  };
  std::vector<Band> bands;
  auto addBand = [&](const std::vector<Vec2>& points, double half_width) {
    if (points.empty()) return;
    Band b{points, half_width, points.front(), points.front()};
    for (const Vec2& p : points) b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p);
    bands.push_back(std::move(b));
  };
  for (const GroundRegion& r : world.ground)
    if (r.shape == GroundRegion::Shape::kTrail && isTraversable(r.ground))
      addBand(r.points, 0.5 * r.width + spec.clear_trails);
  for (const Corridor& c : spec.corridors) addBand(c.points, 0.5 * c.width);
  const Vec2 start = world.mission.start, goal = world.goalPosition();
  const double reach = std::max(spec.clear_obstacles, kItemSpacing);

  auto allowedGround = [&](const Vec2& p) {
    return std::find(spec.on.begin(), spec.on.end(), world.groundAt(p)) != spec.on.end();
  };
  auto clearOf = [&](const Vec2& p, double r) {
    if (!insideBox(p, lo, hi, r)) return false;
    if ((p - start).norm() < spec.clear_start + r || (p - goal).norm() < spec.clear_goal + r)
      return false;
    for (const Band& b : bands) {
      const double m = b.half_width + r;
      if (p.x() < b.lo.x() - m || p.y() < b.lo.y() - m || p.x() > b.hi.x() + m ||
          p.y() > b.hi.y() + m)
        continue;
      if (polylineDistance(p, b.points) < m) return false;
    }
    bool ok = true;
    buckets.forNear(p - Vec2::Constant(r + reach), p + Vec2::Constant(r + reach), [&](int k) {
      const double margin = static_cast<size_t>(k) < authored ? spec.clear_obstacles : kItemSpacing;
      if (ok && footprintDistance(world.obstacles[k], p) < r + margin) ok = false;
    });
    return ok;
  };
  auto addCylinder = [&](ObstacleKind kind, const Vec2& p, double r, double height,
                         const Eigen::Vector3f& colour) {
    Obstacle o;
    o.kind = kind;
    o.center = p;
    o.radius = r;
    o.height = height;
    o.colour = colour;
    buckets.insert(static_cast<int>(world.obstacles.size()), o);
    world.obstacles.push_back(o);
  };

  for (int i = 0; i < spec.bushes; ++i) {
    const Vec2 c(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    const double r = rng.uniform(spec.bush_radius);
    if (!clearOf(c, r) || !allowedGround(c)) continue;
    bool on_allowed = true;
    for (int k = 0; k < 8 && on_allowed; ++k)
      on_allowed = allowedGround(c + r * direction(k * kPi / 4.0));
    if (!on_allowed) continue;
    GroundRegion g;
    g.ground = GroundClass::kBush;
    g.shape = GroundRegion::Shape::kCircle;
    g.center = c;
    g.radii = Vec2(r, r);
    world.ground.push_back(g);
  }
  for (int i = 0; i < spec.tree_clusters; ++i) {
    const Vec2 c(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    const double cluster_r = rng.uniform(spec.cluster_radius);
    const int n = rng.integer(spec.trees_per_cluster);
    for (int t = 0; t < n; ++t)
      for (int attempt = 0; attempt < 3; ++attempt) {
        const Vec2 p = c + cluster_r * std::sqrt(rng.uniform()) * direction(rng.angle());
        const double r = rng.uniform(spec.tree_radius), h = rng.uniform(spec.tree_height);
        const Eigen::Vector3f colour = jitter(rng, Eigen::Vector3f(0.2f, 0.36f, 0.14f), 0.06);
        if (!clearOf(p, r) || !allowedGround(p)) continue;
        addCylinder(ObstacleKind::kTree, p, r, h, colour);
        break;
      }
  }
  for (int i = 0; i < spec.rocks; ++i) {
    const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    const double r = rng.uniform(spec.rock_radius), h = rng.uniform(spec.rock_height);
    const Eigen::Vector3f colour = jitter(rng, Eigen::Vector3f(0.47f, 0.45f, 0.42f), 0.05);
    if (clearOf(p, r) && allowedGround(p)) addCylinder(ObstacleKind::kRock, p, r, h, colour);
  }
}

bool goalReachable(const World& world, double clearance, double resolution) {
  const ReachGrid g = buildReachGrid(world, clearance, resolution);
  if (g.start < 0) return false;
  std::vector<uint8_t> seen(g.free.size(), 0);
  std::vector<int> queue{g.start};
  seen[g.start] = 1;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    if (g.target[i]) return true;
    forSteps(g, i, [&](int j, double) {
      if (!seen[j]) seen[j] = 1, queue.push_back(j);
    });
  }
  return false;
}

double shortestPathLength(const World& world, double clearance, double resolution) {
  const ReachGrid g = buildReachGrid(world, clearance, resolution);
  if (g.start < 0) return kInf;
  // A*: the straight-line distance to the goal's neighbourhood never overestimates.
  auto heuristic = [&](int i) {
    return std::max(0.0, (g.center(i) - g.goal).norm() - g.goal_reach - g.resolution) /
           g.resolution;
  };
  std::vector<double> cost(g.free.size(), kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[g.start] = 0.0;
  open.push({heuristic(g.start), g.start});
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (f > cost[i] + heuristic(i) + 1e-9) continue;
    if (g.target[i]) return cost[i] * g.resolution;
    forSteps(g, i, [&](int j, double step) {
      const double c = cost[i] + step;
      if (c < cost[j]) {
        cost[j] = c;
        open.push({c + heuristic(j), j});
      }
    });
  }
  return kInf;
}

World generateWorld(const ProceduralSpec& spec) {
  if (!(spec.size.minCoeff() > 0) || !(spec.goal_distance > 0) || !(spec.prior_goal_error >= 0) ||
      !(spec.density >= 0) || !(spec.clearance >= 0) || !(spec.check_resolution > 0) ||
      !(spec.d_reach > 0) || !(spec.time_limit > 0))
    throw std::invalid_argument("generateWorld: sizes, distances and limits must be positive");
  try {
    checkRasterSize(-0.5 * spec.size, 0.5 * spec.size, kDefaultRasterResolution);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("generateWorld: ") + e.what());
  }
  Rng rng(spec.seed);
  std::vector<Vec2> route;
  double route_half_width = 0.0;
  World w = spec.kind == ProceduralSpec::Kind::kOffRoad
                ? generateOffRoad(spec, rng, route, route_half_width)
                : generateUrban(spec, rng, route, route_half_width);
  w.mission.d_reach = spec.d_reach;
  w.mission.time_limit = spec.time_limit;
  w.mission.prior_goal = placePriorFrom(w, w.goalPosition(), spec.prior_goal_error, rng);

  // The generator's own route is kept free first; the straight line is the last resort.
  const double margin = spec.clearance + 2.0 * spec.check_resolution + 0.5;
  if (!goalReachable(w, spec.clearance, spec.check_resolution)) {
    clearAlong(w, route, route_half_width + margin);
    if (!goalReachable(w, spec.clearance, spec.check_resolution)) {
      clearAlong(w, {w.mission.start, w.goalPosition()}, margin);
      if (!goalReachable(w, spec.clearance, spec.check_resolution))
        throw std::logic_error("generateWorld: could not connect the start to the goal");
    }
  }
  return w;
}

Vec2 placePrior(const World& world, const Vec2& goal, double error, uint32_t seed) {
  // mt19937's first draws of neighbouring seeds lie close together (seeds 1 and 2 gave
  // directions 7 degrees apart): spread the seed first (splitmix64's finaliser).
  uint64_t z = seed + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  Rng rng(static_cast<uint32_t>(z ^ (z >> 31)));
  return placePriorFrom(world, goal, error, rng);
}

void setGoalObject(World& world, const std::string& goal_object, uint32_t seed) {
  if (goal_object == world.mission.goal_object) return;
  const TargetObject* target = world.object(goal_object);
  if (!target) {
    std::string names;
    for (const TargetObject& o : world.objects) names += (names.empty() ? "'" : ", '") + o.name + "'";
    throw std::invalid_argument("goal object '" + goal_object + "' names no object of world '" +
                                world.name + "' (objects: " + (names.empty() ? "none" : names) + ")");
  }
  const double error = (world.mission.prior_goal - world.goalPosition()).norm();
  const Vec2 goal = target->position;
  world.mission.prior_goal = placePrior(world, goal, error, seed);
  world.mission.goal_object = goal_object;
  world.mission.goal_point.reset();
}

}  // namespace wildos_sim
