#include "wildos_core/scoring/pinhole_camera.h"

#include <cmath>
#include <stdexcept>

namespace wildos {

PinholeCamera::PinholeCamera(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
                             int height, int width)
    : K_(K), T_world_optical_(T_world_optical), height_(height), width_(width) {
  if (height < 1 || width < 1)
    throw std::invalid_argument("PinholeCamera: image size " + std::to_string(height) + " x " +
                                std::to_string(width) + " is not positive");
  if (!K.allFinite() || K(0, 0) <= 0.0 || K(1, 1) <= 0.0 || K(1, 0) != 0.0 || K(2, 0) != 0.0 ||
      K(2, 1) != 0.0 || K(2, 2) != 1.0)
    throw std::invalid_argument(
        "PinholeCamera: K must be finite, [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  if (!T_world_optical.matrix().allFinite())
    throw std::invalid_argument("PinholeCamera: the camera pose is not finite");
  const Eigen::Matrix3d R = T_world_optical.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0)
    throw std::invalid_argument("PinholeCamera: the pose's rotation is not a rotation matrix");
  T_optical_world_ = T_world_optical.inverse(Eigen::Isometry);
  ray_xy_ = (R * K.inverse()).topRows<2>();
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d p = T_optical_world_ * p_world;
  if (!(p.z() > 0.0)) return std::nullopt;
  const Eigen::Vector3d q = K_ * p;
  const Eigen::Vector2d uv(q.x() / q.z(), q.y() / q.z());
  if (!uv.allFinite()) return std::nullopt;
  return uv;
}

std::optional<Pixel> PinholeCamera::projectToPixel(const Eigen::Vector3d& p_world) const {
  const auto uv = project(p_world);
  if (!uv) return std::nullopt;
  // Pixel (r, c) covers [c - 0.5, c + 0.5) x [r - 0.5, r + 0.5).
  const double col = std::floor(uv->x() + 0.5), row = std::floor(uv->y() + 0.5);
  if (col < 0.0 || row < 0.0 || col >= width_ || row >= height_) return std::nullopt;
  return Pixel{static_cast<int>(row), static_cast<int>(col)};
}

}  // namespace wildos
