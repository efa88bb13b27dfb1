// Test scenes: a ground plane at z = 0 and axis-aligned boxes, scanned by a
// small spinning LiDAR (rings x columns, like the simulator's, fewer beams).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace wildos_octomap::test {

struct Box {
  Eigen::Vector3d min, max;
};

struct Scene {
  std::vector<Box> boxes;
  bool ground = true;

  // Distance along a unit ray to the first surface, +inf without a hit.
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    if (ground && d.z() < -1e-9) best = -o.z() / d.z();
    for (const Box& b : boxes) {  // slab test
      double t0 = 0.0, t1 = best;
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          hit = o[a] >= b.min[a] && o[a] <= b.max[a];
          continue;
        }
        double ta = (b.min[a] - o[a]) / d[a], tb = (b.max[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
      if (hit && t0 < best) best = t0;
    }
    return best;
  }
};

struct ScanConfig {
  int rings = 24, columns = 720;
  double min_elevation = -0.4, max_elevation = 0.2;  // [rad]
  double min_azimuth = -M_PI, max_azimuth = M_PI;
  double max_range = 30.0;
};

// Returns in the fixed frame, from a sensor at `origin`.
inline std::vector<Eigen::Vector3f> scan(const Scene& scene, const Eigen::Vector3d& origin,
                                         const ScanConfig& c = ScanConfig()) {
  std::vector<Eigen::Vector3f> out;
  for (int r = 0; r < c.rings; ++r) {
    const double e = c.min_elevation + (c.max_elevation - c.min_elevation) * r / std::max(1, c.rings - 1);
    for (int k = 0; k < c.columns; ++k) {
      const double a = c.min_azimuth + (c.max_azimuth - c.min_azimuth) * k / c.columns;
      const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const double t = scene.cast(origin, d);
      if (t <= c.max_range) out.push_back((origin + t * d).cast<float>());
    }
  }
  return out;
}

// A wall across the x axis at x = 5.02 (off a voxel boundary; 0.2 m thick, 6 m wide, 2 m high).
inline Scene wallScene() {
  Scene s;
  s.boxes.push_back({Eigen::Vector3d(5.02, -3.0, 0.0), Eigen::Vector3d(5.22, 3.0, 2.0)});
  return s;
}

}  // namespace wildos_octomap::test
