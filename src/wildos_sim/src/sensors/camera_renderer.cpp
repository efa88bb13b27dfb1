#include "wildos_sim/sensors/camera_renderer.h"

#include <algorithm>
#include <cmath>

namespace wildos_sim {
namespace {

using Colour = Eigen::Vector3f;
constexpr float kInfF = std::numeric_limits<float>::infinity();

// ---- Deterministic procedural noise in world coordinates ---------------------------

inline uint32_t hash2(int32_t x, int32_t y, uint32_t seed) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               seed * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x85ebca6bu;
  h ^= h >> 16;
  return h;
}

// Uniform in [0, 1] per integer lattice point: blocky "cells" (stones, chips, slabs).
inline float lattice(int32_t x, int32_t y, uint32_t seed) {
  return static_cast<float>(hash2(x, y, seed) & 0xffffffu) * (1.0f / 16777215.0f);
}

// Smooth value noise in [0, 1] with unit wavelength.
inline float valueNoise(float x, float y, uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0f - 2.0f * tx);
  ty = ty * ty * (3.0f - 2.0f * ty);
  const float a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const float c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

// How much of a pattern of the given wavelength survives a pixel footprint: fine
// detail fades to its mean instead of aliasing into shimmer far away.
inline float detail(float wavelength, float footprint) {
  return std::clamp(1.5f - 2.0f * footprint / wavelength, 0.0f, 1.0f);
}

// Noise of wavelength `scale` centred on 0 (in [-0.5, 0.5]), faded by the footprint.
inline float band(float x, float y, float scale, float footprint, uint32_t seed) {
  const float w = detail(scale, footprint);
  if (w <= 0.0f) return 0.0f;
  return w * (valueNoise(x / scale, y / scale, seed) - 0.5f);
}

// Blocky cells of size `scale` centred on 0, faded by the footprint.
inline float cells(float x, float y, float scale, float footprint, uint32_t seed) {
  const float w = detail(scale, footprint);
  if (w <= 0.0f) return 0.0f;
  return w * (lattice(static_cast<int32_t>(std::floor(x / scale)),
                      static_cast<int32_t>(std::floor(y / scale)), seed) -
              0.5f);
}

inline float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

inline float fract(float x) { return x - std::floor(x); }

// ---- Ground and obstacle albedo ------------------------------------------------------

// The look of each ground class at world point (x, y): base colour times
// class-specific patterns, so classes are told apart by texture as well as hue.
Colour groundAlbedo(GroundClass c, float x, float y, float fp, uint32_t seed) {
  const Colour base = groundColour(c);
  switch (c) {
    case GroundClass::kGrass: {
      // Patches of lusher and drier grass, then tufts and blades.
      const float patch = band(x, y, 4.0f, fp, seed) + 0.5f * band(x, y, 1.3f, fp, seed + 1);
      const float tuft = band(x, y, 0.25f, fp, seed + 2);
      const float blade = band(x, y, 0.05f, fp, seed + 3) + 0.6f * cells(x, y, 0.02f, fp, seed + 4);
      const Colour dry(0.55f, 0.58f, 0.28f);
      Colour col = base + (dry - base) * std::clamp(0.35f + 0.9f * patch, 0.0f, 1.0f);
      return col * (1.0f + 0.5f * tuft + 0.6f * blade);
    }
    case GroundClass::kDirt: {
      const float blotch = band(x, y, 2.0f, fp, seed + 10) + 0.5f * band(x, y, 0.5f, fp, seed + 11);
      const float grain = band(x, y, 0.03f, fp, seed + 12);
      return base * (1.0f + 0.45f * blotch + 0.35f * grain);
    }
    case GroundClass::kGravel: {
      const float stone = cells(x, y, 0.05f, fp, seed + 20) +
                          0.6f * cells(x + 0.021f, y + 0.013f, 0.03f, fp, seed + 21);
      const float patch = band(x, y, 1.5f, fp, seed + 22);
      return base * (1.0f + 0.6f * stone + 0.2f * patch);
    }
    case GroundClass::kAsphalt: {
      const float speck = cells(x, y, 0.015f, fp, seed + 30);
      const float wear = band(x, y, 5.0f, fp, seed + 31);
      return base * (1.0f + 0.35f * speck + 0.3f * wear);
    }
    case GroundClass::kConcrete: {
      // 2 m slabs, each a little different, with dark joints.
      const float sx = x / 2.0f, sy = y / 2.0f;
      const float slab = cells(x, y, 2.0f, fp, seed + 40);
      const float jx = std::min(fract(sx), 1.0f - fract(sx));
      const float jy = std::min(fract(sy), 1.0f - fract(sy));
      const float joint = (std::min(jx, jy) < 0.008f ? 1.0f : 0.0f) * detail(0.08f, fp);
      const float grain = band(x, y, 0.04f, fp, seed + 41);
      return base * (1.0f + 0.15f * slab + 0.2f * grain - 0.35f * joint);
    }
    case GroundClass::kSand: {
      // Wind ripples bent by low-frequency noise.
      const float warp = 3.0f * valueNoise(x * 0.3f, y * 0.3f, seed + 50);
      const float ripple = std::sin((0.8f * x + 0.6f * y) * 20.0f + warp) * detail(0.3f, fp);
      const float grain = band(x, y, 0.02f, fp, seed + 51);
      return base * (1.0f + 0.08f * ripple + 0.25f * grain);
    }
    case GroundClass::kMulch: {
      const float chip = cells(x, y, 0.04f, fp, seed + 60) +
                         0.7f * cells(x + 0.017f, y - 0.011f, 0.025f, fp, seed + 61);
      return base * (1.0f + 0.8f * chip + 0.3f * band(x, y, 1.0f, fp, seed + 62));
    }
    case GroundClass::kWater: {
      const float wave = band(x + 0.5f * y, y, 0.6f, fp, seed + 70) +
                         0.5f * band(x, y - 0.3f * x, 0.15f, fp, seed + 71);
      return base * (1.0f + 0.3f * wave);
    }
    case GroundClass::kBush: {
      const float leaf = band(x, y, 0.35f, fp, seed + 80) + 0.7f * band(x, y, 0.1f, fp, seed + 81);
      const float clump = band(x, y, 1.5f, fp, seed + 82);
      return base * (1.0f + 0.9f * leaf + 0.4f * clump);
    }
    default: return base;
  }
}

// Obstacle surfaces: their colour with a pattern by kind, in surface coordinates
// (s along the face, z up).
Colour obstacleAlbedo(const Obstacle& o, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                      float fp, uint32_t seed) {
  const Colour base = o.colour;
  const bool top = n.z() > 0.5;
  const float z = static_cast<float>(p.z());
  float s;
  if (o.shape == Obstacle::Shape::kCylinder && !top) {
    s = static_cast<float>(std::atan2(n.y(), n.x()) * o.radius);
  } else {
    s = static_cast<float>(-p.x() * n.y() + p.y() * n.x());
  }
  const float px = static_cast<float>(p.x()), py = static_cast<float>(p.y());
  // Darker at the foot, where the sky light is blocked by the ground around it.
  const float foot = 0.75f + 0.25f * std::min(1.0f, z / 0.6f);
  switch (o.kind) {
    case ObstacleKind::kTree: {
      if (top) return base * (1.0f + 0.8f * band(px, py, 0.3f, fp, seed + 90));
      const float bark =
          band(s * 6.0f, z, 0.6f, fp, seed + 91) + 0.5f * band(s, z, 0.9f, fp, seed + 92);
      return base * foot * (1.0f + 0.7f * bark);
    }
    case ObstacleKind::kRock: {
      const float u = top ? px : s, v = top ? py : z;
      const float grain = band(u, v, 0.2f, fp, seed + 100);
      const float speck = cells(u, v, 0.03f, fp, seed + 101);
      return base * foot * (1.0f + 0.6f * grain + 0.3f * speck);
    }
    case ObstacleKind::kBuilding: {
      if (top) return base * 0.7f * (1.0f + 0.3f * band(px, py, 1.0f, fp, seed + 110));
      // Storeys of 3 m with a window in each 2.5 m bay.
      const float bay = fract(s / 2.5f), storey = fract(z / 3.0f);
      const bool window = z > 1.0f && z < o.height - 0.6f && bay > 0.3f && bay < 0.7f &&
                          storey > 0.35f && storey < 0.8f;
      const float w = detail(0.5f, fp);
      const Colour glass(0.18f, 0.22f, 0.28f);
      const Colour wall = base * foot * (1.0f + 0.25f * band(s, z, 0.8f, fp, seed + 111));
      return window ? Colour(wall + (glass - wall) * w) : wall;
    }
    case ObstacleKind::kWall: {
      // Courses of 0.2 m blocks 0.4 m long, every other course shifted by half a block.
      const float course = std::floor(z / 0.2f);
      const float shift = std::fmod(course, 2.0f) * 0.2f;
      const float bx = fract((s + shift) / 0.4f), bz = fract(z / 0.2f);
      const float mortar = (bx < 0.04f || bz < 0.08f ? 1.0f : 0.0f) * detail(0.1f, fp);
      const float block = detail(0.4f, fp) *
                          (lattice(static_cast<int32_t>(std::floor((s + shift) / 0.4f)),
                                   static_cast<int32_t>(course), seed + 120) - 0.5f);
      return base * foot * (1.0f + 0.3f * block + 0.25f * mortar);
    }
    case ObstacleKind::kFence: {
      // Vertical boards with dark gaps.
      const float board = fract(s / 0.14f);
      const float gap = (board < 0.12f ? 1.0f : 0.0f) * detail(0.07f, fp);
      const float grain = band(s * 0.3f, z, 0.3f, fp, seed + 130);
      return base * foot * (1.0f + 0.4f * grain - 0.5f * gap);
    }
    case ObstacleKind::kCar: {
      // A darker glass band in the upper third.
      const bool glass = !top && z > 0.62f * o.height && z < 0.92f * o.height;
      return glass ? Colour(0.15f, 0.17f, 0.2f) : Colour(base * foot);
    }
    default: return base * foot;
  }
}

Colour lerp(const Colour& a, const Colour& b, float t) { return a + (b - a) * t; }

const Colour kZenith(0.28f, 0.47f, 0.82f);
const Colour kHorizon(0.76f, 0.83f, 0.90f);  // also the haze

Colour skyColour(const Eigen::Vector3d& d, const Eigen::Vector3d& sun, const Eigen::Vector3d& o,
                 uint32_t seed) {
  const float e = static_cast<float>(std::max(0.0, d.z()));
  Colour col = lerp(kHorizon, kZenith, std::pow(smoothstep(0.0f, 0.6f, e), 0.6f));
  // Clouds on a layer 800 m up, thinning towards the horizon where the haze takes over.
  if (e > 0.02f) {
    const double k = (800.0 - o.z()) / d.z();
    const float cx = static_cast<float>((o.x() + k * d.x()) / 600.0);
    const float cy = static_cast<float>((o.y() + k * d.y()) / 600.0);
    const float c =
        valueNoise(cx, cy, seed + 200) + 0.5f * valueNoise(2.7f * cx, 2.7f * cy, seed + 201);
    const float cover = smoothstep(0.75f, 1.1f, c) * smoothstep(0.02f, 0.2f, e);
    col = lerp(col, Colour(0.95f, 0.95f, 0.96f), 0.85f * cover);
  }
  const float glow = static_cast<float>(std::max(0.0, d.dot(sun)));
  const float g2 = glow * glow, g8 = g2 * g2 * g2 * g2;
  col += Colour(0.35f, 0.3f, 0.2f) * (g8 * g8 * g8);
  return col;
}

inline uint8_t toByte(float v) {
  return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

}  // namespace

void CameraFrame::resize(int w, int h) {
  width = w;
  height = h;
  const size_t n = static_cast<size_t>(w) * h;
  rgb.resize(3 * n);
  depth.resize(n);
  label.resize(n);
  instance.resize(n);
  traversability.resize(n);
  object_mask.resize(n);
  frontier.resize(n);
}

CameraRenderer::CameraRenderer(const World& world, const WorldRaster& raster,
                               const ObstacleIndex& index, const RenderSettings& settings)
    : world_(world), raster_(raster), index_(index), settings_(settings) {
  settings_.sun_direction.normalize();
}

void CameraRenderer::render(const PinholeCamera& camera,
                            const Eigen::Isometry3d& world_from_optical,
                            CameraFrame& frame, const std::string& target_object) const {
  frame.resize(camera.width, camera.height);
  const TargetObject* target = target_object.empty() ? nullptr : world_.object(target_object);
  const int target_obstacle = target ? target->obstacle : -2;

  const Eigen::Matrix3d r = world_from_optical.linear();
  const Eigen::Vector3d o = world_from_optical.translation();
  const Eigen::Vector3d col_u = r.col(0), col_v = r.col(1), col_z = r.col(2);
  const Eigen::Vector3d& sun = settings_.sun_direction;
  const uint32_t seed = settings_.texture_seed;
  const double max_range = settings_.max_range;
  const float inv_fog = static_cast<float>(1.0 / settings_.fog_distance);
  const float ambient = 0.42f, sunlight = 0.78f;
  const double res = raster_.resolution();
  const double rox = raster_.origin().x(), roy = raster_.origin().y();
  const float pixel_angle = static_cast<float>(1.0 / camera.fx);
  // Shadow rays stop once above the tallest obstacle.
  const double shadow_length = sun.z() > 1e-3 ? index_.maxHeight() / sun.z() + 1.0 : 0.0;

  for (int v = 0; v < camera.height; ++v) {
    const double b = (v - camera.cy) / camera.fy;
    for (int u = 0; u < camera.width; ++u) {
      const double a = (u - camera.cx) / camera.fx;
      const double inv_norm = 1.0 / std::sqrt(a * a + b * b + 1.0);
      const Eigen::Vector3d d = (a * col_u + b * col_v + col_z) * inv_norm;
      const size_t i = frame.index(u, v);

      // The ground plane is solved in closed form; only obstacles nearer than it are searched.
      const double t_ground = (d.z() < -1e-12 && o.z() > 0) ? -o.z() / d.z() : kInfF;
      double t;
      int obstacle;
      Eigen::Vector3d n;
      Colour col;
      if (index_.castObstacles(o, d, std::min(t_ground, max_range), t, obstacle, n)) {
        const Obstacle& ob = world_.obstacles[obstacle];
        const Eigen::Vector3d p = o + t * d;
        const float fp = static_cast<float>(t) * pixel_angle /
                         std::max(0.2f, static_cast<float>(std::abs(n.dot(d))));
        const float lambert = static_cast<float>(std::max(0.0, n.dot(sun)));
        bool lit = lambert > 0.0f;
        if (lit && settings_.shadows && t < settings_.shadow_range)
          lit = !index_.occluded(p + 1e-4 * n, sun, shadow_length);
        const float light = ambient * (0.8f + 0.2f * static_cast<float>(n.z())) +
                            (lit ? sunlight * lambert : 0.0f);
        col = obstacleAlbedo(ob, p, n, fp, seed) * light;
        frame.label[i] = obstacleLabel(ob.kind);
        frame.instance[i] = obstacle;
        frame.traversability[i] = 0.0f;
        frame.object_mask[i] = obstacle == target_obstacle ? 1 : 0;
      } else if (t_ground <= max_range) {
        t = t_ground;
        const double px = o.x() + t * d.x(), py = o.y() + t * d.y();
        int ix = static_cast<int>(std::floor((px - rox) / res));
        int iy = static_cast<int>(std::floor((py - roy) / res));
        GroundClass cls = world_.default_ground;
        float trav = 0.0f;  // outside the raster the robot may not go
        const bool in_raster = raster_.inside(ix, iy);
        if (in_raster) {
          cls = raster_.ground(ix, iy);
          trav = raster_.traversability(ix, iy);
        }
        // Pixel footprint on the ground: geometric mean of its across- and along-view sizes.
        const float fp = static_cast<float>(t) * pixel_angle /
                         std::sqrt(std::max(1e-4f, static_cast<float>(-d.z())));
        // Near the camera, class borders follow a wobbly line instead of the raster's steps.
        GroundClass look = cls;
        if (in_raster && fp < 0.1f) {
          const float fx = static_cast<float>(px), fy = static_cast<float>(py);
          const float jx = 0.2f * (valueNoise(fx * 2.0f, fy * 2.0f, seed + 300) - 0.5f) +
                           0.08f * (valueNoise(fx * 7.0f, fy * 7.0f, seed + 302) - 0.5f);
          const float jy = 0.2f * (valueNoise(fx * 2.0f, fy * 2.0f, seed + 301) - 0.5f) +
                           0.08f * (valueNoise(fx * 7.0f, fy * 7.0f, seed + 303) - 0.5f);
          int jix, jiy;
          if (raster_.cellOf(Vec2(px + jx, py + jy), jix, jiy)) look = raster_.ground(jix, jiy);
        }
        const Colour albedo =
            groundAlbedo(look, static_cast<float>(px), static_cast<float>(py), fp, seed);
        if (look == GroundClass::kWater) {
          // Water mirrors the sky, more so at grazing angles (Schlick's Fresnel term).
          const float c = static_cast<float>(-d.z());
          const float m = 1.0f - c, m2 = m * m;
          const float fresnel = 0.02f + 0.98f * m2 * m2 * m;
          const Eigen::Vector3d mirrored(d.x(), d.y(), -d.z());
          const Colour sky = skyColour(mirrored, sun, Eigen::Vector3d(px, py, 0.0), seed);
          col = lerp(albedo * (ambient + 0.3f * sunlight), sky, 0.25f + 0.6f * fresnel);
        } else {
          bool lit = sun.z() > 0;
          if (lit && settings_.shadows && t < settings_.shadow_range)
            lit = !index_.occluded(Eigen::Vector3d(px, py, 1e-4), sun, shadow_length);
          col = albedo * (ambient + (lit ? sunlight * static_cast<float>(sun.z()) : 0.0f));
        }
        frame.label[i] = static_cast<uint8_t>(cls);
        frame.instance[i] = -1;
        frame.traversability[i] = trav;
        frame.object_mask[i] = 0;
      } else {
        const Colour sky = skyColour(d, sun, o, seed);
        frame.rgb[3 * i] = toByte(sky.x());
        frame.rgb[3 * i + 1] = toByte(sky.y());
        frame.rgb[3 * i + 2] = toByte(sky.z());
        frame.depth[i] = kInfF;
        frame.label[i] = kLabelSky;
        frame.instance[i] = -1;
        frame.traversability[i] = 0.0f;
        frame.object_mask[i] = 0;
        continue;
      }
      // Aerial perspective: distant surfaces fade into the horizon haze.
      const float keep = std::exp(-static_cast<float>(t) * inv_fog);
      col = lerp(kHorizon, col, keep);
      frame.rgb[3 * i] = toByte(col.x());
      frame.rgb[3 * i + 1] = toByte(col.y());
      frame.rgb[3 * i + 2] = toByte(col.z());
      frame.depth[i] = static_cast<float>(t * inv_norm);
    }
  }
  markFrontier(frame);
}

void CameraRenderer::markFrontier(CameraFrame& f) const {
  const float thr = settings_.traversable_threshold;
  const float jump = static_cast<float>(settings_.frontier_depth_jump);
  const int reach = std::max(1, settings_.frontier_reach);
  auto traversableGround = [&](size_t i) {
    return f.label[i] < kLabelObstacleBase && f.traversability[i] >= thr;
  };
  std::fill(f.frontier.begin(), f.frontier.end(), 0);
  constexpr int kDirs[4][2] = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const size_t i = f.index(u, v);
      if (!traversableGround(i)) continue;
      const float dp = f.depth[i];
      bool frontier = false;
      for (const auto& dir : kDirs) {
        for (int k = 1; k <= reach && !frontier; ++k) {
          const int qu = u + k * dir[0], qv = v + k * dir[1];
          if (qu < 0 || qv < 0 || qu >= f.width || qv >= f.height) break;
          const size_t q = f.index(qu, qv);
          if (traversableGround(q)) continue;
          // Flat ground hides nothing, so only sky or an obstacle makes a discontinuity.
          frontier = f.label[q] == kLabelSky ||
                     (f.label[q] >= kLabelObstacleBase && dp - f.depth[q] > jump);
          break;
        }
        if (frontier) break;
      }
      f.frontier[i] = frontier ? 1 : 0;
    }
  }
}

void CameraRenderer::renderRig(const CameraRig& rig, const wildos::Pose2D& robot,
                               std::vector<CameraFrame>& frames,
                               const std::string& target_object) const {
  frames.resize(rig.size());
  for (size_t k = 0; k < rig.size(); ++k)
    render(rig.camera(k), rig.opticalInWorld(k, robot), frames[k], target_object);
}

}  // namespace wildos_sim
