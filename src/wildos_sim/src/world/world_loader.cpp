#include "wildos_sim/world/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "wildos_sim/robot/unicycle.h"
#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRingSpacing = 0.5;  // largest gap between the points of a fence ring [m]
constexpr double kFarthest = 1e6;     // [m]
constexpr const char* kSeedFromMission = "from_mission";  // procedural.seed: per mission seed
constexpr double kReachResolution = 0.25;  // [m] grid of the loader's reachability check

struct NamedColour {
  const char* name;
  float r, g, b;
};
constexpr NamedColour kColours[] = {
    {"red", 0.80f, 0.10f, 0.10f},        {"green", 0.15f, 0.60f, 0.15f},
    {"blue", 0.10f, 0.25f, 0.80f},       {"orange", 1.00f, 0.50f, 0.00f},
    {"yellow", 0.95f, 0.85f, 0.10f},     {"white", 0.95f, 0.95f, 0.95f},
    {"black", 0.05f, 0.05f, 0.05f},      {"grey", 0.50f, 0.50f, 0.50f},
    {"gray", 0.50f, 0.50f, 0.50f},       {"brown", 0.45f, 0.30f, 0.15f},
    {"dark_green", 0.15f, 0.35f, 0.12f}, {"silver", 0.75f, 0.75f, 0.78f},
    {"beige", 0.80f, 0.74f, 0.60f},      {"purple", 0.50f, 0.20f, 0.60f},
    {"cyan", 0.10f, 0.70f, 0.80f}};

struct KindDefaults {
  Obstacle::Shape shape;
  double height, thickness;
  Eigen::Vector3f colour;
};

KindDefaults kindDefaults(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kTree:
      return {Obstacle::Shape::kCylinder, 8.0, 0.2, {0.20f, 0.36f, 0.14f}};
    case ObstacleKind::kRock:
      return {Obstacle::Shape::kCylinder, 0.6, 0.2, {0.47f, 0.45f, 0.42f}};
    case ObstacleKind::kBuilding:
      return {Obstacle::Shape::kBox, 10.0, 0.2, {0.76f, 0.70f, 0.60f}};
    case ObstacleKind::kWall:
      return {Obstacle::Shape::kPolyline, 2.0, 0.3, {0.60f, 0.58f, 0.55f}};
    case ObstacleKind::kFence:
      return {Obstacle::Shape::kPolyline, 1.5, 0.15, {0.55f, 0.55f, 0.58f}};
    case ObstacleKind::kCar:
      return {Obstacle::Shape::kBox, 1.5, 0.2, {0.70f, 0.10f, 0.10f}};
    default:
      return {Obstacle::Shape::kBox, 1.0, 0.2, {0.5f, 0.5f, 0.5f}};
  }
}

std::string joinNames(const char* (*name)(int), int count) {
  std::string out;
  for (int i = 0; i < count; ++i) out += (i ? ", " : "") + std::string(name(i));
  return out;
}

const char* groundName(int i) { return groundClassName(static_cast<GroundClass>(i)); }

// The standing arcs of a ring once the gaps (counter-clockwise [from, to] in radians) are cut;
// none when the gaps cover the whole ring.
std::vector<std::vector<Vec2>> ringArcs(const Vec2& c, const Vec2& radii, double yaw,
                                        const std::vector<std::pair<double, double>>& gaps) {
  if (gaps.empty()) {
    std::vector<Vec2> ring = sampleEllipseArc(c, radii, yaw, 0.0, 2.0 * kPi, kRingSpacing);
    ring.back() = ring.front();
    return {ring};
  }
  std::vector<std::pair<double, double>> cut;
  for (const auto& [from, to] : gaps) {
    const double s = std::fmod(std::fmod(from, 2.0 * kPi) + 2.0 * kPi, 2.0 * kPi);
    const double len = std::fmod(std::fmod(to - from, 2.0 * kPi) + 2.0 * kPi, 2.0 * kPi);
    cut.emplace_back(s, s + len);
  }
  std::sort(cut.begin(), cut.end());
  std::vector<std::pair<double, double>> merged{cut.front()};
  for (size_t i = 1; i < cut.size(); ++i) {
    if (cut[i].first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, cut[i].second);
    else
      merged.push_back(cut[i]);
  }
  // A gap that runs past 360 deg may swallow gaps at the start of the circle.
  while (merged.size() > 1 && merged.back().second - 2.0 * kPi >= merged.front().first) {
    merged.back().second = std::max(merged.back().second, merged.front().second + 2.0 * kPi);
    merged.erase(merged.begin());
  }
  std::vector<std::vector<Vec2>> arcs;
  for (size_t i = 0; i < merged.size(); ++i) {
    const double a0 = merged[i].second;
    const double a1 = i + 1 < merged.size() ? merged[i + 1].first : merged[0].first + 2.0 * kPi;
    if (a1 - a0 > 1e-9) arcs.push_back(sampleEllipseArc(c, radii, yaw, a0, a1, kRingSpacing));
  }
  return arcs;
}

class WorldParser {
 public:
  explicit WorldParser(std::string source) : source_(std::move(source)) {}

  World parse(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) fail(root, "the world file is empty");
    if (!root.IsMap()) fail(root, "a world file is a map (name, extent, ground, obstacles, ...)");
    checkKeys(root,
              {"name", "extent", "default_ground", "ground", "obstacles", "objects", "procedural",
               "mission"},
              "the world");
    World w;
    w.name = root["name"] ? text(root["name"], "name") : defaultName();
    const YAML::Node extent = require(root, "extent", "the world");
    checkKeys(extent, {"min", "max"}, "extent");
    w.min = vec2(require(extent, "min", "extent"), "extent.min");
    w.max = vec2(require(extent, "max", "extent"), "extent.max");
    if (!(w.max.x() > w.min.x() && w.max.y() > w.min.y()))
      fail(extent, "extent.max must be greater than extent.min in x and y");
    try {  // before anything the size of the extent is allocated
      checkRasterSize(w.min, w.max, kDefaultRasterResolution);
    } catch (const std::invalid_argument& e) {
      fail(extent, e.what());
    }
    if (root["default_ground"]) w.default_ground = groundClass(root["default_ground"]);

    for (const YAML::Node& g : list(root, "ground")) parseGround(g, w);
    for (const YAML::Node& o : list(root, "obstacles")) parseObstacle(o, w);
    std::set<std::string> names;
    for (const YAML::Node& o : list(root, "objects")) {
      parseObject(o, w);
      if (!names.insert(w.objects.back().name).second)
        fail(o["name"], "a second object named '" + w.objects.back().name + "'");
    }
    const YAML::Node mission = require(root, "mission", "the world");
    parseMission(mission, w);
    if (root["procedural"]) {
      ClutterSpec clutter = parseProcedural(root["procedural"]);
      const YAML::Node seed = root["procedural"]["seed"];
      // `seed: from_mission`: each mission seed scatters its own clutter (applyMissionSeed).
      if (seed.IsScalar() && seed.Scalar() == kSeedFromMission)
        w.mission.variation.seeded_clutter = std::make_shared<const ClutterSpec>(std::move(clutter));
      else
        scatterClutter(clutter, w);
    }
    checkMission(mission, w);
    return w;
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    fail(line(at), what);
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  static int line(const YAML::Node& n) {
    if (!n.IsDefined()) return 0;
    const YAML::Mark m = n.Mark();
    return m.is_null() ? 0 : m.line + 1;
  }

  std::string defaultName() const {
    std::string s = source_.substr(source_.find_last_of('/') + 1);
    return s.substr(0, s.find('.'));
  }

  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a map");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, "keys of " + what + " must be words");
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) fail(kv.first, "duplicate key '" + key + "' in " + what);
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        const std::string hint = key == "color" ? " (did you mean 'colour'?)" : "";
        std::string known;
        for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' in " + what + hint + " (known: " + known + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const {
    const YAML::Node v = map[key];
    if (!v || v.IsNull()) fail(v ? v : map, what + " needs '" + key + "'");
    return v;
  }

  std::vector<YAML::Node> list(const YAML::Node& map, const char* key) const {
    std::vector<YAML::Node> out;
    const YAML::Node v = map[key];
    if (!v || v.IsNull()) return out;
    if (!v.IsSequence()) fail(v, std::string("'") + key + "' must be a list");
    for (const YAML::Node& item : v) out.push_back(item);
    return out;
  }

  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + " must be a non-empty text");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& what) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, what + " must be a number");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& what) const {
    const double v = number(n, what);
    if (!(v > 0)) fail(n, what + " must be greater than 0, not " + n.Scalar());
    return v;
  }

  double nonNegative(const YAML::Node& n, const std::string& what) const {
    const double v = number(n, what);
    if (v < 0) fail(n, what + " must not be negative, not " + n.Scalar());
    return v;
  }

  long long integer(const YAML::Node& n, const std::string& what, long long lo,
                    long long hi) const {
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v))
      fail(n, what + " must be a whole number");
    if (v < lo || v > hi)
      fail(n, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  bool boolean(const YAML::Node& n, const std::string& what) const {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
      fail(n, what + " must be true or false");
    return v;
  }

  Vec2 vec2(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, what + " must be a pair [x, y]");
    const Vec2 v(number(n[0], what + "[0]"), number(n[1], what + "[1]"));
    // Beyond this, grid indices computed from the coordinates would overflow.
    if (v.cwiseAbs().maxCoeff() > kFarthest)
      fail(n, what + " lies more than " + std::to_string(static_cast<int>(kFarthest)) +
                  " m from the origin");
    return v;
  }

  Vec2 positiveVec2(const YAML::Node& n, const std::string& what) const {
    const Vec2 v = vec2(n, what);
    if (!(v.minCoeff() > 0)) fail(n, what + " must have both entries greater than 0");
    return v;
  }

  std::vector<Vec2> points(const YAML::Node& n, const std::string& what, size_t at_least) const {
    if (!n.IsSequence()) fail(n, what + " must be a list of [x, y]");
    if (n.size() < at_least)
      fail(n, what + " needs at least " + std::to_string(at_least) + " points, has " +
                  std::to_string(n.size()));
    std::vector<Vec2> out;
    for (size_t i = 0; i < n.size(); ++i)
      out.push_back(vec2(n[i], what + "[" + std::to_string(i) + "]"));
    return out;
  }

  Range range(const YAML::Node& n, const std::string& what, bool whole) const {
    auto one = [&](const YAML::Node& v, const std::string& w) {
      return whole ? static_cast<double>(integer(v, w, 0, 100000)) : nonNegative(v, w);
    };
    Range r;
    if (n.IsSequence() && n.size() == 2) {
      r = {one(n[0], what + "[0]"), one(n[1], what + "[1]")};
      if (r.min > r.max) fail(n, what + " must be [min, max] with min <= max");
    } else if (n.IsScalar()) {
      r.min = r.max = one(n, what);
    } else {
      fail(n, what + " must be a number or [min, max]");
    }
    return r;
  }

  double angleDeg(const YAML::Node& map, const char* key, const std::string& what) const {
    return map[key] ? number(map[key], what + "." + key) * kDeg : 0.0;
  }

  GroundClass groundClass(const YAML::Node& n) const {
    GroundClass g;
    if (!n.IsScalar() || !parseGroundClass(n.Scalar(), g))
      fail(n, "unknown ground class '" + (n.IsScalar() ? n.Scalar() : std::string("?")) +
                  "' (known: " + joinNames(groundName, static_cast<int>(GroundClass::kCount)) +
                  ")");
    return g;
  }

  Eigen::Vector3f colour(const YAML::Node& n) const {
    if (n.IsScalar()) {
      for (const NamedColour& c : kColours)
        if (n.Scalar() == c.name) return {c.r, c.g, c.b};
      std::string known;
      for (const NamedColour& c : kColours)
        known += (known.empty() ? "" : ", ") + std::string(c.name);
      fail(n, "unknown colour '" + n.Scalar() + "' (known: " + known + ", or [r, g, b] in 0..1)");
    }
    if (!n.IsSequence() || n.size() != 3) fail(n, "colour must be a name or [r, g, b] in 0..1");
    Eigen::Vector3f c;
    for (int i = 0; i < 3; ++i) {
      const double v = number(n[i], "colour");
      if (v < 0 || v > 1) fail(n[i], "colour components must be in 0..1, not " + n[i].Scalar());
      c[i] = static_cast<float>(v);
    }
    return c;
  }

  void parseGround(const YAML::Node& n, World& w) const {
    const std::string what = "ground region";
    if (!n.IsMap()) fail(n, what + " must be a map with 'class' and 'shape'");
    GroundRegion r;
    r.ground = groundClass(require(n, "class", what));
    const YAML::Node shape = require(n, "shape", what);
    const std::string s = text(shape, "shape");
    if (s == "polygon") {
      checkKeys(n, {"class", "shape", "points"}, "a polygon region");
      r.shape = GroundRegion::Shape::kPolygon;
      r.points = points(require(n, "points", "a polygon region"), "points", 3);
    } else if (s == "circle") {
      checkKeys(n, {"class", "shape", "center", "radius"}, "a circle region");
      r.shape = GroundRegion::Shape::kCircle;
      r.center = vec2(require(n, "center", "a circle region"), "center");
      const double radius = positive(require(n, "radius", "a circle region"), "radius");
      r.radii = Vec2(radius, radius);
    } else if (s == "ellipse") {
      checkKeys(n, {"class", "shape", "center", "radii", "yaw_deg"}, "an ellipse region");
      r.shape = GroundRegion::Shape::kEllipse;
      r.center = vec2(require(n, "center", "an ellipse region"), "center");
      r.radii = positiveVec2(require(n, "radii", "an ellipse region"), "radii");
      r.yaw = angleDeg(n, "yaw_deg", "ellipse");
    } else if (s == "rectangle") {
      checkKeys(n, {"class", "shape", "center", "size", "yaw_deg"}, "a rectangle region");
      r.shape = GroundRegion::Shape::kRectangle;
      r.center = vec2(require(n, "center", "a rectangle region"), "center");
      r.radii = 0.5 * positiveVec2(require(n, "size", "a rectangle region"), "size");
      r.yaw = angleDeg(n, "yaw_deg", "rectangle");
    } else if (s == "trail") {
      checkKeys(n, {"class", "shape", "points", "width"}, "a trail");
      const std::vector<Vec2> pts = points(require(n, "points", "a trail"), "points", 2);
      addTrail(w, r.ground, pts, positive(require(n, "width", "a trail"), "width"));
      return;
    } else {
      fail(shape,
           "unknown region shape '" + s + "' (known: polygon, circle, ellipse, rectangle, trail)");
    }
    w.ground.push_back(std::move(r));
  }

  std::vector<std::pair<double, double>> gaps(const YAML::Node& n) const {
    std::vector<std::pair<double, double>> out;
    if (!n) return out;
    if (!n.IsSequence()) fail(n, "gaps must be a list of [from_deg, to_deg]");
    for (const YAML::Node& g : n) {
      if (!g.IsSequence() || g.size() != 2) fail(g, "a gap is [from_deg, to_deg]");
      const double from = number(g[0], "gap from_deg"), to = number(g[1], "gap to_deg");
      const double len = std::fmod(std::fmod(to - from, 360.0) + 360.0, 360.0);
      if (len <= 0.0) fail(g, "a gap must open a non-zero angle (from_deg != to_deg)");
      out.emplace_back(from * kDeg, to * kDeg);
    }
    return out;
  }

  void parseObstacle(const YAML::Node& n, World& w) const {
    if (!n.IsMap()) fail(n, "an obstacle must be a map with 'kind'");
    const YAML::Node kind_node = require(n, "kind", "an obstacle");
    ObstacleKind kind;
    if (!kind_node.IsScalar() || !parseObstacleKind(kind_node.Scalar(), kind) ||
        kind == ObstacleKind::kObject)
      fail(kind_node, "unknown obstacle kind '" +
                          (kind_node.IsScalar() ? kind_node.Scalar() : "?") +
                          "' (known: tree, rock, building, wall, fence, car; target objects go "
                          "in 'objects:')");
    const KindDefaults d = kindDefaults(kind);
    Obstacle o;
    o.kind = kind;
    o.height = d.height;
    o.thickness = d.thickness;
    o.colour = d.colour;
    std::string shape = d.shape == Obstacle::Shape::kCylinder ? "cylinder"
                        : d.shape == Obstacle::Shape::kBox    ? "box"
                                                              : "polyline";
    if (n["shape"]) shape = text(n["shape"], "shape");
    const std::string what = std::string("a ") + obstacleKindName(kind) + " (" + shape + ")";
    auto common = [&](std::initializer_list<const char*> keys) {
      std::vector<std::string> all{"kind", "shape", "height", "colour"};
      all.insert(all.end(), keys.begin(), keys.end());
      checkKeys(n, all, what);
      if (n["height"]) o.height = positive(n["height"], "height");
      if (n["colour"]) o.colour = colour(n["colour"]);
    };
    if (shape == "cylinder") {
      common({"center", "radius"});
      o.shape = Obstacle::Shape::kCylinder;
      o.center = vec2(require(n, "center", what), "center");
      o.radius = positive(require(n, "radius", what), "radius");
      w.obstacles.push_back(o);
    } else if (shape == "box") {
      common({"center", "size", "yaw_deg"});
      o.shape = Obstacle::Shape::kBox;
      o.center = vec2(require(n, "center", what), "center");
      const bool sized = n["size"] || kind != ObstacleKind::kCar;
      o.half_size = 0.5 * (sized ? positiveVec2(require(n, "size", what), "size") : Vec2(4.5, 1.8));
      o.yaw = angleDeg(n, "yaw_deg", "box");
      w.obstacles.push_back(o);
    } else if (shape == "polyline") {
      common({"points", "thickness", "closed"});
      if (n["thickness"]) o.thickness = positive(n["thickness"], "thickness");
      std::vector<Vec2> pts = points(require(n, "points", what), "points", 2);
      if (n["closed"] && boolean(n["closed"], "closed")) {
        if (pts.size() < 3) fail(n["points"], "a closed polyline needs at least 3 points");
        pts.push_back(pts.front());
      }
      addPolylineObstacle(w, o, pts);
    } else if (shape == "circle" || shape == "ellipse") {
      if (shape == "circle")
        common({"center", "radius", "thickness", "gaps"});
      else
        common({"center", "radii", "yaw_deg", "thickness", "gaps"});
      if (n["thickness"]) o.thickness = positive(n["thickness"], "thickness");
      const Vec2 c = vec2(require(n, "center", what), "center");
      Vec2 radii;
      if (shape == "circle")
        radii = Vec2::Constant(positive(require(n, "radius", what), "radius"));
      else
        radii = positiveVec2(require(n, "radii", what), "radii");
      const double yaw = angleDeg(n, "yaw_deg", "ellipse");
      const auto arcs = ringArcs(c, radii, yaw, gaps(n["gaps"]));
      if (arcs.empty()) fail(n["gaps"], "the gaps leave no fence standing");
      for (const std::vector<Vec2>& arc : arcs) addPolylineObstacle(w, o, arc);
    } else {
      fail(n["shape"], "unknown obstacle shape '" + shape +
                           "' (known: cylinder, box, polyline, circle, ellipse)");
    }
  }

  void parseObject(const YAML::Node& n, World& w) const {
    if (!n.IsMap()) fail(n, "an object must be a map with 'name', 'shape' and 'position'");
    checkKeys(n, {"name", "shape", "position", "radius", "size", "yaw_deg", "height", "colour"},
              "an object");
    TargetSpec t;
    t.name = text(require(n, "name", "an object"), "name");
    const YAML::Node shape = require(n, "shape", "object '" + t.name + "'");
    const std::string s = text(shape, "shape");
    const std::string what = "object '" + t.name + "' (" + s + ")";
    t.position = vec2(require(n, "position", what), "position");
    auto forbid = [&](const char* key) {
      if (n[key]) fail(n[key], std::string("'") + key + "' does not apply to " + what);
    };
    if (s == "cylinder") {
      forbid("size");
      forbid("yaw_deg");
      t.shape = TargetSpec::Shape::kCylinder;
      t.radius = positive(require(n, "radius", what), "radius");
      t.height = positive(require(n, "height", what), "height");
    } else if (s == "box" || s == "sign") {
      forbid("radius");
      t.shape = s == "box" ? TargetSpec::Shape::kBox : TargetSpec::Shape::kSign;
      // A sign is a thin tall board; its yaw is the direction the board runs along.
      if (s == "box" || n["size"])
        t.size = positiveVec2(require(n, "size", what), "size");
      else
        t.size = Vec2(1.2, 0.1);
      if (s == "box" || n["height"])
        t.height = positive(require(n, "height", what), "height");
      else
        t.height = 2.2;
      t.yaw = angleDeg(n, "yaw_deg", "object");
    } else {
      fail(shape, "unknown object shape '" + s + "' (known: cylinder, box, sign)");
    }
    if (n["colour"])
      t.colour = colour(n["colour"]);
    else
      t.colour = targetPreset(t.name).colour;
    if (!insideExtent(w, t.position)) fail(n["position"], what + " lies outside the extent");
    addTargetObject(w, t);
  }

  void parseMission(const YAML::Node& n, World& w) const {
    checkKeys(n,
              {"start", "start_yaw_deg", "goal_object", "goal_point", "prior_goal", "d_reach",
               "time_limit", "start_jitter", "prior_goal_error"},
              "mission");
    Mission& m = w.mission;
    m.start = vec2(require(n, "start", "mission"), "mission.start");
    m.start_yaw = angleDeg(n, "start_yaw_deg", "mission");
    if (n["goal_object"] && n["goal_point"])
      fail(n["goal_point"], "give the mission goal_object or goal_point, not both");
    if (n["goal_object"]) {
      m.goal_object = text(n["goal_object"], "goal_object");
      if (!w.object(m.goal_object)) {
        std::string known;
        for (const TargetObject& o : w.objects)
          known += (known.empty() ? "'" : ", '") + o.name + "'";
        fail(n["goal_object"], "goal_object '" + m.goal_object + "' names no object (objects: " +
                                   (known.empty() ? "none" : known) + ")");
      }
    } else if (n["goal_point"]) {
      m.goal_point = vec2(n["goal_point"], "goal_point");
    } else {
      fail(n, "mission needs 'goal_object' or 'goal_point'");
    }
    m.prior_goal = n["prior_goal"] ? vec2(n["prior_goal"], "prior_goal") : w.goalPosition();
    if (n["d_reach"]) m.d_reach = positive(n["d_reach"], "d_reach");
    if (n["time_limit"]) m.time_limit = positive(n["time_limit"], "time_limit");
    parseVariation(n, m.variation);
  }

  // The per-seed keys (applyMissionSeed() draws from them).
  void parseVariation(const YAML::Node& n, MissionVariation& v) const {
    if (const YAML::Node j = n["start_jitter"]) {
      if (!j.IsSequence() || j.size() != 3)
        fail(j, "start_jitter must be [dx, dy, dyaw_deg]: the start moves within +-dx, +-dy [m] "
                "and its heading within +-dyaw_deg");
      v.start_jitter = Vec2(nonNegative(j[0], "start_jitter dx"), nonNegative(j[1], "start_jitter dy"));
      v.start_yaw_jitter = nonNegative(j[2], "start_jitter dyaw_deg") * kDeg;
      if (v.start_yaw_jitter > kPi) fail(j[2], "start_jitter dyaw_deg must be at most 180");
    }
    if (const YAML::Node e = n["prior_goal_error"]) {
      if (n["prior_goal"])
        fail(e, "give the mission prior_goal (g0 fixed) or prior_goal_error (g0 drawn per seed), "
                "not both");
      const Range r = range(e, "prior_goal_error", false);
      v.prior_goal_error = std::make_pair(r.min, r.max);
    }
  }

  // Checks that need the whole world, including the expanded procedural clutter.
  void checkMission(const YAML::Node& n, const World& w) const {
    const Mission& m = w.mission;
    if (!insideExtent(w, m.start)) fail(n["start"], "mission.start lies outside the extent");
    if (!isTraversable(w.groundAt(m.start)))
      fail(n["start"], std::string("mission.start is on untraversable ground (") +
                           groundClassName(w.groundAt(m.start)) + ")");
    for (const Obstacle& o : w.obstacles)
      if (o.footprintContains(m.start))
        fail(n["start"], std::string("mission.start lies inside an obstacle (") +
                             obstacleKindName(o.kind) + ")");
    if (m.goal_point && !insideExtent(w, *m.goal_point))
      fail(n["goal_point"], "goal_point lies outside the extent");
    if (!insideExtent(w, m.prior_goal))
      fail(n["prior_goal"] ? n["prior_goal"] : n, "prior_goal lies outside the extent");
    const YAML::Node goal_line = n["goal_object"] ? n["goal_object"] : n["goal_point"];
    if (const TargetObject* goal = w.object(m.goal_object)) {
      const std::string what = "goal_object '" + goal->name + "'";
      if (!isTraversable(w.groundAt(goal->position)))
        fail(goal_line, what + " stands on untraversable ground (" + groundClassName(w.groundAt(goal->position)) +
                            ")");
      for (size_t i = 0; i < w.obstacles.size(); ++i)
        if (static_cast<int>(i) != goal->obstacle && w.obstacles[i].footprintContains(goal->position))
          fail(goal_line, what + " stands inside an obstacle (" + obstacleKindName(w.obstacles[i].kind) + ")");
    }
    // Only a goal no robot could ever reach: half the body's width from obstacles (the
    // scenarios keep 0.6 m, docs/WORLD_FORMAT.md). Seeded clutter is checked per seed.
    const double clearance = Footprint().inscribedRadius();
    if (!goalReachable(w, clearance, kReachResolution)) {
      char what[160];
      std::snprintf(what, sizeof what, "no way leads from mission.start to the goal keeping %.2f m (half the "
                    "robot's width) from obstacles and untraversable ground", clearance);
      fail(goal_line, what);
    }
  }

  static bool insideExtent(const World& w, const Vec2& p) {
    return p.x() >= w.min.x() && p.y() >= w.min.y() && p.x() <= w.max.x() && p.y() <= w.max.y();
  }

  ClutterSpec parseProcedural(const YAML::Node& n) const {
    checkKeys(n, {"seed", "area", "on", "tree_clusters", "bushes", "rocks", "keep_clear"},
              "procedural");
    ClutterSpec c;
    const YAML::Node seed = require(n, "seed", "procedural");
    if (!(seed.IsScalar() && seed.Scalar() == kSeedFromMission))
      c.seed = static_cast<uint32_t>(integer(seed, "seed (or from_mission)", 0, 4294967295LL));
    if (const YAML::Node a = n["area"]) {
      checkKeys(a, {"min", "max"}, "procedural.area");
      c.area_min = vec2(require(a, "min", "procedural.area"), "area.min");
      c.area_max = vec2(require(a, "max", "procedural.area"), "area.max");
      if (!(c.area_max.x() > c.area_min.x() && c.area_max.y() > c.area_min.y()))
        fail(a, "area.max must be greater than area.min in x and y");
    }
    if (const YAML::Node on = n["on"]) {
      if (!on.IsSequence() || on.size() == 0) fail(on, "'on' must be a list of ground classes");
      c.on.clear();
      for (const YAML::Node& g : on) c.on.push_back(groundClass(g));
    }
    if (const YAML::Node t = n["tree_clusters"]) {
      checkKeys(t, {"count", "trees_per_cluster", "radius", "tree_radius", "tree_height"},
                "tree_clusters");
      c.tree_clusters =
          static_cast<int>(integer(require(t, "count", "tree_clusters"), "count", 0, 100000));
      if (t["trees_per_cluster"])
        c.trees_per_cluster = range(t["trees_per_cluster"], "trees_per_cluster", true);
      if (t["radius"]) c.cluster_radius = range(t["radius"], "radius", false);
      if (t["tree_radius"]) c.tree_radius = positiveRange(t["tree_radius"], "tree_radius");
      if (t["tree_height"]) c.tree_height = positiveRange(t["tree_height"], "tree_height");
    }
    if (const YAML::Node b = n["bushes"]) {
      checkKeys(b, {"count", "radius"}, "bushes");
      c.bushes = static_cast<int>(integer(require(b, "count", "bushes"), "count", 0, 100000));
      if (b["radius"]) c.bush_radius = positiveRange(b["radius"], "radius");
    }
    if (const YAML::Node r = n["rocks"]) {
      checkKeys(r, {"count", "radius", "height"}, "rocks");
      c.rocks = static_cast<int>(integer(require(r, "count", "rocks"), "count", 0, 100000));
      if (r["radius"]) c.rock_radius = positiveRange(r["radius"], "radius");
      if (r["height"]) c.rock_height = positiveRange(r["height"], "height");
    }
    const double items = double(c.tree_clusters) * c.trees_per_cluster.max + c.bushes + c.rocks;
    if (items > kMaxClutterItems)
      fail(n, "procedural asks for up to " + std::to_string(static_cast<long long>(items)) +
                  " items (tree_clusters x trees_per_cluster + bushes + rocks), more than the limit of " +
                  std::to_string(static_cast<long long>(kMaxClutterItems)) + " (kMaxClutterItems)");
    if (const YAML::Node k = n["keep_clear"]) {
      checkKeys(k, {"start", "goal", "trails", "obstacles", "corridors"}, "keep_clear");
      if (k["start"]) c.clear_start = nonNegative(k["start"], "keep_clear.start");
      if (k["goal"]) c.clear_goal = nonNegative(k["goal"], "keep_clear.goal");
      if (k["trails"]) c.clear_trails = nonNegative(k["trails"], "keep_clear.trails");
      if (k["obstacles"]) c.clear_obstacles = nonNegative(k["obstacles"], "keep_clear.obstacles");
      for (const YAML::Node& corridor : list(k, "corridors")) {
        checkKeys(corridor, {"points", "width"}, "a corridor");
        Corridor cor;
        cor.points = points(require(corridor, "points", "a corridor"), "points", 2);
        cor.width = positive(require(corridor, "width", "a corridor"), "width");
        c.corridors.push_back(std::move(cor));
      }
    }
    return c;
  }

  Range positiveRange(const YAML::Node& n, const std::string& what) const {
    const Range r = range(n, what, false);
    if (!(r.min > 0)) fail(n, what + " must be greater than 0");
    return r;
  }

  std::string source_;
};

}  // namespace

World parseWorld(const std::string& yaml_text, const std::string& source_name) {
  WorldParser parser(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    parser.fail(e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax: " + e.msg);
  }
  try {
    return parser.parse(root);
  } catch (const YAML::Exception& e) {
    parser.fail(e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

World loadWorld(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open the world file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ":0: cannot read the world file");
  return parseWorld(buffer.str(), path);
}

}  // namespace wildos_sim
