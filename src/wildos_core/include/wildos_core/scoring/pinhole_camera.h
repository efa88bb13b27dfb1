// PinholeCamera: one camera of a VisionMaps message — intrinsics K and the pose of
// its optical frame (REP 103: z forward, x right, y down) in the z-up world. It gives
// the projection pi(v_i) of Sec. IV-E and the world heading h_p of each pixel's ray.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wildos {

// A pixel by index; its centre has continuous coordinates (u, v) = (col, row), as in
// ROS camera models (integer coordinates are pixel centres).
struct Pixel {
  int row = 0;
  int col = 0;
};

class PinholeCamera {
 public:
  // Throws std::invalid_argument when the size is not positive, K is not finite or
  // not of the form [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0, or the pose is not
  // finite or its rotation is not orthonormal (tolerance 1e-6).
  PinholeCamera(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical, int height,
                int width);

  int height() const { return height_; }
  int width() const { return width_; }
  const Eigen::Matrix3d& K() const { return K_; }
  const Eigen::Isometry3d& pose() const { return T_world_optical_; }
  Eigen::Vector3d position() const { return T_world_optical_.translation(); }

  // Continuous pixel coordinates (u, v) of a world point; none when it is not in
  // front of the camera (optical z <= 0) or the result is not finite.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_world) const;

  // The pixel containing a world point: in front of the camera and inside the image.
  std::optional<Pixel> projectToPixel(const Eigen::Vector3d& p_world) const;

  // h_p: the ray K^-1 [u, v, 1] in the world, projected to the ground plane and
  // normalised; zero for a vertical ray (it has no heading).
  Eigen::Vector2d pixelHeading(double u, double v) const {
    const Eigen::Vector2d d = ray_xy_ * Eigen::Vector3d(u, v, 1.0);
    const double n = d.norm();
    return n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
  }

 private:
  Eigen::Matrix3d K_;
  Eigen::Isometry3d T_world_optical_;
  Eigen::Isometry3d T_optical_world_;
  Eigen::Matrix<double, 2, 3> ray_xy_;  // the x, y rows of R_world_optical * K^-1
  int height_;
  int width_;
};

}  // namespace wildos
