#include "wildos_sim/sensors/camera_rig.h"

#include <cmath>

namespace wildos_sim {

PinholeCamera PinholeCamera::fromFov(int width, int height, double horizontal_fov) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  // The image spans [-0.5, width - 0.5] in pixel coordinates, so its half width is width / 2.
  c.fx = 0.5 * width / std::tan(0.5 * horizontal_fov);
  c.fy = c.fx;
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

PinholeCamera PinholeCamera::resized(int new_width, int new_height) const {
  PinholeCamera c;
  c.width = new_width;
  c.height = new_height;
  const double sx = static_cast<double>(new_width) / width;
  const double sy = static_cast<double>(new_height) / height;
  c.fx = fx * sx;
  c.fy = fy * sy;
  // Scale about the image corner (-0.5, -0.5) so the principal point keeps its place.
  c.cx = (cx + 0.5) * sx - 0.5;
  c.cy = (cy + 0.5) * sy - 0.5;
  return c;
}

double PinholeCamera::horizontalFov() const { return 2.0 * std::atan(0.5 * width / fx); }
double PinholeCamera::verticalFov() const { return 2.0 * std::atan(0.5 * height / fy); }

std::array<double, 9> PinholeCamera::K() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }

bool PinholeCamera::project(const Eigen::Vector3d& p, Eigen::Vector2d& pixel) const {
  if (!(p.z() > 0)) return false;
  pixel = Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  return true;
}

Eigen::Vector3d PinholeCamera::backProject(const Eigen::Vector2d& pixel, double depth) const {
  return Eigen::Vector3d((pixel.x() - cx) / fx * depth, (pixel.y() - cy) / fy * depth, depth);
}

Eigen::Vector3d PinholeCamera::ray(const Eigen::Vector2d& pixel) const {
  return backProject(pixel, 1.0).normalized();
}

bool PinholeCamera::inImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width - 0.5 &&
         pixel.y() < height - 0.5;
}

CameraRig::CameraRig(const CameraRigConfig& config) {
  const PinholeCamera camera =
      PinholeCamera::fromFov(config.width, config.height, config.horizontal_fov);
  const std::array<std::pair<const char*, double>, 3> views{
      {{"left", config.side_yaw}, {"front", 0.0}, {"right", -config.side_yaw}}};
  for (const auto& [name, yaw] : views) {
    CameraMount m;
    m.name = name;
    m.yaw = yaw;
    m.pitch = config.pitch;
    m.position = Eigen::Vector3d(config.mount_offset * std::cos(yaw),
                                 config.mount_offset * std::sin(yaw), config.mount_height);
    m.camera = camera;
    mounts_.push_back(m);
  }
}

CameraRig CameraRig::resized(int width, int height) const {
  std::vector<CameraMount> mounts = mounts_;
  for (CameraMount& m : mounts) m.camera = m.camera.resized(width, height);
  return CameraRig(std::move(mounts));
}

Eigen::Matrix3d CameraRig::bodyFromOptical() {
  // Columns: the optical x (right), y (down), z (forward) axes in the body frame.
  Eigen::Matrix3d r;
  r << 0, 0, 1,
      -1, 0, 0,
      0, -1, 0;
  return r;
}

Eigen::Isometry3d CameraRig::baseInWorld(const wildos::Pose2D& robot) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(robot.x, robot.y, 0.0);
  t.linear() = Eigen::AngleAxisd(robot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d CameraRig::bodyInBase(size_t i) const {
  const CameraMount& m = mount(i);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = m.position;
  // With y to the left, a positive rotation about y turns x (forward) towards -z: down.
  t.linear() = (Eigen::AngleAxisd(m.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(m.pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d CameraRig::opticalInBase(size_t i) const {
  Eigen::Isometry3d t = bodyInBase(i);
  t.linear() = t.linear() * bodyFromOptical();
  return t;
}

Eigen::Isometry3d CameraRig::opticalInWorld(size_t i, const wildos::Pose2D& robot) const {
  return baseInWorld(robot) * opticalInBase(i);
}

}  // namespace wildos_sim
