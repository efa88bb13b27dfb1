#include "wildos_core/triangulation/triangulation_view.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace wildos {

namespace {

// Uniform in [0, n) from one raw 32-bit draw (multiply-shift: no modulo bias worth
// mentioning for masks far below 2^32 pixels).
size_t drawIndex(std::mt19937& rng, size_t n) {
  return static_cast<size_t>((static_cast<uint64_t>(rng()) * n) >> 32);
}

// Uniform in (0, 1) from one raw 32-bit draw.
double drawUnit(std::mt19937& rng) { return (static_cast<double>(rng()) + 0.5) * 0x1p-32; }

Eigen::Matrix3d inverseIntrinsics(const Eigen::Matrix3d& K) {
  // K is upper triangular with K(2,2) = 1 (validateView), so the inverse is exact in closed form.
  const double fx = K(0, 0), s = K(0, 1), cx = K(0, 2), fy = K(1, 1), cy = K(1, 2);
  Eigen::Matrix3d Kinv;
  Kinv << 1.0 / fx, -s / (fx * fy), (s * cy - cx * fy) / (fx * fy),  //
      0.0, 1.0 / fy, -cy / fy,                                       //
      0.0, 0.0, 1.0;
  return Kinv;
}

}  // namespace

void validateView(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T, const MaskPixels& mask) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("triangulation view: " + what); };
  if (!K.allFinite()) fail("intrinsics K are not finite");
  if (!(K(0, 0) > 0.0 && K(1, 1) > 0.0)) fail("intrinsics need fx > 0 and fy > 0 (zero or unset K?)");
  if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0)
    fail("intrinsics must be [fx s cx; 0 fy cy; 0 0 1]");
  if (!T.matrix().allFinite()) fail("camera pose is not finite");
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
    fail("camera pose rotation is not a rotation matrix");
  for (const Eigen::Vector2f& px : mask)
    if (!px.allFinite()) fail("mask pixel is not finite");
}

CentroidRay centroidRay(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T, const MaskPixels& mask) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2f& px : mask) sum += px.cast<double>();
  const Eigen::Vector2d c = sum / static_cast<double>(mask.size());
  CentroidRay ray;
  ray.origin = T.translation();
  ray.direction = (T.linear() * (inverseIntrinsics(K) * Eigen::Vector3d(c.x(), c.y(), 1.0))).normalized();
  return ray;
}

void projectParticles(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T, const MaskPixels& mask,
                      size_t N_p, double d_min, double d_max, std::mt19937& rng,
                      std::vector<Eigen::Vector3d>& out) {
  if (mask.empty()) return;
  const Eigen::Matrix3d M = T.linear() * inverseIntrinsics(K);  // pixel -> world direction
  const Eigen::Vector3d t = T.translation();
  out.reserve(out.size() + N_p);
  for (size_t k = 0; k < N_p; ++k) {
    const Eigen::Vector2f& px = mask[drawIndex(rng, mask.size())];
    const double d = d_min + (d_max - d_min) * drawUnit(rng);
    out.push_back(t + d * (M * Eigen::Vector3d(px.x(), px.y(), 1.0)));
  }
}

}  // namespace wildos
