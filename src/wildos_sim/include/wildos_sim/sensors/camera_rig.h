// CameraRig: the paper's left / front / right RGB cameras (D455, 540 x 960) as pinhole
// models on base_link, posed in the ROS optical frame for CameraInfo and TF.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/grid/local_map.h"

namespace wildos_sim {

// An undistorted pinhole camera with square pixels. Pixel (u, v) = (column, row);
// integer coordinates are pixel centres (the OpenCV / CameraInfo convention).
struct PinholeCamera {
  int width = 960;
  int height = 540;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;

  // Intrinsics from the image size and the horizontal field of view [rad]; the
  // principal point is the image centre.
  static PinholeCamera fromFov(int width, int height, double horizontal_fov);
  // The same field of view at another resolution.
  PinholeCamera resized(int new_width, int new_height) const;

  double horizontalFov() const;
  double verticalFov() const;
  // Row-major 3x3 intrinsic matrix (CameraInfo::K).
  std::array<double, 9> K() const;

  // Optical-frame point -> pixel; false when the point is not in front (z <= 0).
  bool project(const Eigen::Vector3d& p_optical, Eigen::Vector2d& pixel) const;
  // Pixel and depth (optical z) -> optical-frame point.
  Eigen::Vector3d backProject(const Eigen::Vector2d& pixel, double depth) const;
  // Unit ray through a pixel in the optical frame.
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;
  bool inImage(const Eigen::Vector2d& pixel) const;
};

// Where a camera sits on the robot. base_link is the robot's ground-projected
// centre (z = 0 on the simulator's flat ground), x forward, y left, z up.
struct CameraMount {
  std::string name;                                 // "left", "front", "right"
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in base_link [m]
  double yaw = 0.0;    // about base_link z, positive to the left [rad]
  double pitch = 0.0;  // positive tilts the view down [rad]
  PinholeCamera camera;
};

struct CameraRigConfig {
  int width = 960;
  int height = 540;
  double horizontal_fov = 1.2217304763960306;  // 70 deg [rad]
  double side_yaw = 1.0471975511965976;  // 60 deg; left +side_yaw, right -side_yaw [rad]
  double mount_height = 0.7;                    // above the ground [m]
  // Each camera sits this far from base_link along its own viewing direction, so
  // the three share the front of the body and look out radially.
  double mount_offset = 0.3;  // [m]
  double pitch = 0.0;         // downward tilt of all three [rad]
};

class CameraRig {
 public:
  CameraRig() : CameraRig(CameraRigConfig()) {}
  explicit CameraRig(const CameraRigConfig& config);
  explicit CameraRig(std::vector<CameraMount> mounts) : mounts_(std::move(mounts)) {}

  size_t size() const { return mounts_.size(); }
  const CameraMount& mount(size_t i) const { return mounts_.at(i); }
  const PinholeCamera& camera(size_t i) const { return mounts_.at(i).camera; }
  // All cameras at another resolution, same fields of view and mounts.
  CameraRig resized(int width, int height) const;

  // Camera body frame (x forward, y left, z up) in base_link: the camera_link TF.
  Eigen::Isometry3d bodyInBase(size_t i) const;
  // Optical frame (z forward, x right, y down) in base_link.
  Eigen::Isometry3d opticalInBase(size_t i) const;
  // Optical frame in the world for a robot at (x, y, yaw) on the ground.
  Eigen::Isometry3d opticalInWorld(size_t i, const wildos::Pose2D& robot) const;

  // Rotation taking optical-frame vectors to the camera body frame.
  static Eigen::Matrix3d bodyFromOptical();
  // base_link in the world for a robot at (x, y, yaw).
  static Eigen::Isometry3d baseInWorld(const wildos::Pose2D& robot);

 private:
  std::vector<CameraMount> mounts_;
};

}  // namespace wildos_sim
