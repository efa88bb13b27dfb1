// Synthetic views of one object for the triangulation tests and benchmark: a
// camera (960 x 540, 90 deg across) driven along a straight path that sees the
// object at a given range, a disc mask where the object projects (shifted by a
// segmentation error), odometry noise on the reported pose, and optionally one
// false-positive view whose mask lies on something else.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos::testing {

constexpr double kDeg = M_PI / 180.0;

struct ScenarioCamera {
  int width = 960, height = 540;
  double fx = 480.0, fy = 480.0, cx = 479.5, cy = 269.5;
  Eigen::Matrix3d K() const {
    Eigen::Matrix3d k;
    k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return k;
  }
};

// The optical frame (z forward, x right, y down) of a level camera at position
// looking along yaw (world z up).
inline Eigen::Isometry3d levelCamera(const Eigen::Vector3d& position, double yaw) {
  const Eigen::Vector3d z(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d x(std::sin(yaw), -std::cos(yaw), 0.0);
  const Eigen::Vector3d y(0.0, 0.0, -1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, y, z;
  T.translation() = position;
  return T;
}

// Pixels of the disc (centre, radius) inside the image; the nearest pixel when
// the disc is smaller than one.
inline MaskPixels discMask(const Eigen::Vector2d& centre, double radius, const ScenarioCamera& cam) {
  MaskPixels mask;
  const double r = std::max(radius, 0.5);
  for (int v = int(std::floor(centre.y() - r)); v <= int(std::ceil(centre.y() + r)); ++v)
    for (int u = int(std::floor(centre.x() - r)); u <= int(std::ceil(centre.x() + r)); ++u)
      if (u >= 0 && v >= 0 && u < cam.width && v < cam.height &&
          (Eigen::Vector2d(u, v) - centre).norm() <= r)
        mask.emplace_back(float(u), float(v));
  if (mask.empty()) {
    const Eigen::Vector2d c = centre.array().round();
    if (c.x() >= 0 && c.y() >= 0 && c.x() < cam.width && c.y() < cam.height)
      mask.emplace_back(float(c.x()), float(c.y()));
  }
  return mask;
}

struct ScenarioParams {
  double range = 60.0;             // [m] path midpoint to object
  int num_views = 8;               // equally spaced along the path
  double baseline = 20.0;          // [m] path length
  double path_angle = 90 * kDeg;   // between the path and the line of sight
  double object_radius = 1.5;      // [m]
  double centroid_noise_px = 4.0;  // sigma of the mask's shift per axis (0.5 deg)
  double position_noise = 0.05;    // [m] sigma per axis of the reported position
  double rotation_noise = 0.2 * kDeg;  // sigma per axis of the reported rotation
  double heading_jitter = 10 * kDeg;   // the camera does not look exactly at the object
  double camera_height = 1.2, object_height = 1.0;
  bool false_positive = false;  // one random view's mask lies on something else
  ScenarioCamera camera;
};

struct SyntheticView {
  Eigen::Matrix3d K;
  Eigen::Isometry3d T_world_optical;  // as reported (with odometry noise)
  MaskPixels mask;
  double stamp = 0.0;
};

struct Scenario {
  Eigen::Vector3d object;
  double range = 0.0;
  std::vector<SyntheticView> views;
  int false_positive_view = -1;
};

// Camera poses along the path in a random place and orientation of the world.
inline std::vector<Eigen::Isometry3d> pathCameras(const ScenarioParams& p, std::mt19937& rng,
                                                  Eigen::Vector3d& object) {
  std::uniform_real_distribution<double> offset(-500.0, 500.0), angle(-M_PI, M_PI);
  std::normal_distribution<double> jitter(0.0, p.heading_jitter);
  const Eigen::Vector3d mid(offset(rng), offset(rng), p.camera_height);
  const double bearing = angle(rng);
  object = mid + p.range * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0.0);
  object.z() = p.object_height;
  const double heading = bearing + p.path_angle;
  const Eigen::Vector3d along(std::cos(heading), std::sin(heading), 0.0);
  std::vector<Eigen::Isometry3d> cams;
  for (int i = 0; i < p.num_views; ++i) {
    const double s = p.num_views == 1 ? 0.0 : p.baseline * (double(i) / (p.num_views - 1) - 0.5);
    const Eigen::Vector3d c = mid + s * along;
    const Eigen::Vector3d to = object - c;
    cams.push_back(levelCamera(c, std::atan2(to.y(), to.x()) + jitter(rng)));
  }
  return cams;
}

// The pose odometry would report: true pose plus small errors.
inline Eigen::Isometry3d noisyPose(const Eigen::Isometry3d& T, const ScenarioParams& p, std::mt19937& rng) {
  std::normal_distribution<double> dp(0.0, p.position_noise), dr(0.0, p.rotation_noise);
  const Eigen::Vector3d w(dr(rng), dr(rng), dr(rng));
  Eigen::Isometry3d out = T;
  if (w.norm() > 0) out.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * T.linear();
  out.translation() += Eigen::Vector3d(dp(rng), dp(rng), dp(rng));
  return out;
}

// Where the object projects in a camera (true pose), and its radius in pixels.
inline Eigen::Vector3d projectObject(const Eigen::Isometry3d& T_true, const Eigen::Vector3d& object,
                                     double radius, const ScenarioCamera& cam) {
  const Eigen::Vector3d pc = T_true.inverse() * object;
  return {cam.fx * pc.x() / pc.z() + cam.cx, cam.fy * pc.y() / pc.z() + cam.cy, cam.fx * radius / pc.z()};
}

// A mask on something else: at least 8 deg to the side of the object's pixel
// (object_u), on the ground below the horizon, 3-15 px across.
inline MaskPixels falsePositiveMask(double object_u, const ScenarioCamera& cam, std::mt19937& rng) {
  std::uniform_real_distribution<double> side(8 * kDeg, 35 * kDeg), row(cam.cy, cam.cy + 120), size(3, 15);
  double u = object_u + cam.fx * std::tan(side(rng)) * (rng() % 2 ? 1 : -1);
  if (u < 0 || u >= cam.width) u = 2 * object_u - u;  // the other side
  return discMask({std::clamp(u, 0.0, cam.width - 1.0), row(rng)}, size(rng), cam);
}

// Views of the object from the given true camera poses.
inline Scenario scenarioFromCameras(const std::vector<Eigen::Isometry3d>& cams, const Eigen::Vector3d& object,
                                    const ScenarioParams& p, std::mt19937& rng) {
  Scenario sc;
  sc.object = object;
  sc.range = p.range;
  std::normal_distribution<double> noise_px(0.0, p.centroid_noise_px);
  if (p.false_positive)
    sc.false_positive_view = std::uniform_int_distribution<int>(0, int(cams.size()) - 1)(rng);
  const ScenarioCamera& cam = p.camera;
  for (size_t i = 0; i < cams.size(); ++i) {
    SyntheticView v;
    v.K = cam.K();
    v.stamp = double(i);
    const Eigen::Vector3d px = projectObject(cams[i], object, p.object_radius, cam);
    if (int(i) == sc.false_positive_view)
      v.mask = falsePositiveMask(px.x(), cam, rng);
    else
      v.mask = discMask(px.head<2>() + Eigen::Vector2d(noise_px(rng), noise_px(rng)), px.z(), cam);
    v.T_world_optical = noisyPose(cams[i], p, rng);
    sc.views.push_back(std::move(v));
  }
  return sc;
}

inline Scenario makeScenario(const ScenarioParams& p, std::mt19937& rng) {
  Eigen::Vector3d object;
  const auto cams = pathCameras(p, rng, object);
  return scenarioFromCameras(cams, object, p, rng);
}

// n cameras on a circle of the given radius around the object, looking at it
// (with heading jitter): a long mission in which every view sees the object.
inline Scenario circleScenario(double radius, int n, const ScenarioParams& p, std::mt19937& rng) {
  const Eigen::Vector3d object(120.0, -40.0, p.object_height);
  std::normal_distribution<double> jitter(0.0, p.heading_jitter);
  std::vector<Eigen::Isometry3d> cams;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const Eigen::Vector3d c = object + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    cams.push_back(levelCamera({c.x(), c.y(), p.camera_height}, a + M_PI + jitter(rng)));
  }
  ScenarioParams q = p;
  q.range = radius;
  return scenarioFromCameras(cams, object, q, rng);
}

// The accuracy target's distribution at one range: 4-12 views, equally spaced at
// more than 1 m (so all are kept) over a baseline of up to 25 m, a path 30-150
// deg off the line of sight (straight at the object leaves the depth unobservable).
inline ScenarioParams randomScenarioParams(std::mt19937& rng, double range, bool false_positive) {
  ScenarioParams p;
  p.range = range;
  p.num_views = std::uniform_int_distribution<int>(4, 12)(rng);
  const double min_baseline = std::max(4.0, 1.3 * (p.num_views - 1));
  p.baseline = std::uniform_real_distribution<double>(min_baseline, 25.0)(rng);
  p.path_angle = std::uniform_real_distribution<double>(30 * kDeg, 150 * kDeg)(rng);
  p.false_positive = false_positive;
  return p;
}

}  // namespace wildos::testing
