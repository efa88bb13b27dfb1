#include "wildos_sim/world/world.h"

#include <algorithm>
#include <cmath>

namespace wildos_sim {
namespace {

constexpr std::array<const char*, static_cast<size_t>(GroundClass::kCount)> kGroundNames{
    "grass", "dirt", "gravel", "asphalt", "concrete", "sand", "mulch", "water", "bush"};
constexpr std::array<const char*, static_cast<size_t>(ObstacleKind::kCount)> kObstacleNames{
    "tree", "rock", "building", "wall", "fence", "car", "object"};

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// p in the frame of a shape centred at c and turned by yaw.
Vec2 toLocal(const Vec2& p, const Vec2& c, double yaw) {
  const Vec2 d = p - c;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  return {cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y()};
}

bool polygonContains(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

template <class Enum, size_t N>
bool parseName(const std::array<const char*, N>& names, const std::string& name, Enum& out) {
  for (size_t i = 0; i < N; ++i) {
    if (name == names[i]) {
      out = static_cast<Enum>(i);
      return true;
    }
  }
  return false;
}

}  // namespace

bool isTraversable(GroundClass c) { return c != GroundClass::kWater && c != GroundClass::kBush; }

const char* groundClassName(GroundClass c) { return kGroundNames.at(static_cast<size_t>(c)); }

bool parseGroundClass(const std::string& name, GroundClass& out) {
  return parseName(kGroundNames, name, out);
}

const char* obstacleKindName(ObstacleKind k) { return kObstacleNames.at(static_cast<size_t>(k)); }

bool parseObstacleKind(const std::string& name, ObstacleKind& out) {
  return parseName(kObstacleNames, name, out);
}

Eigen::Vector3f groundColour(GroundClass c) {
  switch (c) {
    case GroundClass::kGrass: return {0.32f, 0.55f, 0.22f};
    case GroundClass::kDirt: return {0.50f, 0.38f, 0.25f};
    case GroundClass::kGravel: return {0.58f, 0.56f, 0.52f};
    case GroundClass::kAsphalt: return {0.25f, 0.25f, 0.27f};
    case GroundClass::kConcrete: return {0.70f, 0.69f, 0.66f};
    case GroundClass::kSand: return {0.85f, 0.78f, 0.58f};
    case GroundClass::kMulch: return {0.40f, 0.25f, 0.15f};
    case GroundClass::kWater: return {0.20f, 0.40f, 0.65f};
    case GroundClass::kBush: return {0.15f, 0.35f, 0.12f};
    default: return {1.0f, 0.0f, 1.0f};
  }
}

bool GroundRegion::contains(const Vec2& p) const {
  switch (shape) {
    case Shape::kPolygon: return points.size() >= 3 && polygonContains(points, p);
    case Shape::kCircle: return (p - center).squaredNorm() <= radii.x() * radii.x();
    case Shape::kEllipse: {
      const Vec2 q = toLocal(p, center, yaw);
      return std::pow(q.x() / radii.x(), 2) + std::pow(q.y() / radii.y(), 2) <= 1.0;
    }
    case Shape::kRectangle: {
      const Vec2 q = toLocal(p, center, yaw);
      return std::abs(q.x()) <= radii.x() && std::abs(q.y()) <= radii.y();
    }
    case Shape::kTrail:
      for (size_t i = 1; i < points.size(); ++i)
        if (segmentDistance(p, points[i - 1], points[i]) <= 0.5 * width) return true;
      return false;
  }
  return false;
}

bool Obstacle::footprintContains(const Vec2& p) const {
  switch (shape) {
    case Shape::kCylinder: return (p - center).squaredNorm() <= radius * radius;
    case Shape::kBox: {
      const Vec2 q = toLocal(p, center, yaw);
      return std::abs(q.x()) <= half_size.x() && std::abs(q.y()) <= half_size.y();
    }
    case Shape::kPolyline:
      for (size_t i = 1; i < points.size(); ++i)
        if (segmentDistance(p, points[i - 1], points[i]) <= 0.5 * thickness) return true;
      return false;
  }
  return false;
}

void Obstacle::bounds(Vec2& lo, Vec2& hi) const {
  switch (shape) {
    case Shape::kCylinder:
      lo = center - Vec2::Constant(radius);
      hi = center + Vec2::Constant(radius);
      return;
    case Shape::kBox: {
      const double r = half_size.norm();
      lo = center - Vec2::Constant(r);
      hi = center + Vec2::Constant(r);
      return;
    }
    case Shape::kPolyline:
      lo = Vec2::Constant(1e18);
      hi = Vec2::Constant(-1e18);
      for (const Vec2& q : points) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      lo -= Vec2::Constant(0.5 * thickness);
      hi += Vec2::Constant(0.5 * thickness);
      return;
  }
}

GroundClass World::groundAt(const Vec2& p) const {
  for (auto it = ground.rbegin(); it != ground.rend(); ++it)
    if (it->contains(p)) return it->ground;
  return default_ground;
}

const TargetObject* World::object(const std::string& name) const {
  for (const TargetObject& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

Vec2 World::goalPosition() const {
  if (const TargetObject* o = object(mission.goal_object)) return o->position;
  if (mission.goal_point) return *mission.goal_point;
  return mission.prior_goal;
}

}  // namespace wildos_sim
