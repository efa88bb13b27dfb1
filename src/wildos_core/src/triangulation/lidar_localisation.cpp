#include "wildos_core/triangulation/lidar_localisation.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

namespace wildos {

namespace {

// The mask as a bitmap over its bounding box: constant-time membership.
class MaskBitmap {
 public:
  explicit MaskBitmap(const MaskPixels& mask) {
    u0_ = v0_ = INT_MAX;
    int u1 = INT_MIN, v1 = INT_MIN;
    for (const Eigen::Vector2f& px : mask) {
      const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
      u0_ = std::min(u0_, u), v0_ = std::min(v0_, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
    }
    w_ = u1 - u0_ + 1;
    h_ = v1 - v0_ + 1;
    bits_.assign(static_cast<size_t>(w_) * static_cast<size_t>(h_), 0);
    for (const Eigen::Vector2f& px : mask)
      bits_[index(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())))] = 1;
  }
  bool contains(double u, double v) const {
    if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) return false;  // also NaN
    const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
    if (iu < u0_ || iv < v0_ || iu >= u0_ + w_ || iv >= v0_ + h_) return false;
    return bits_[index(iu, iv)] != 0;
  }

 private:
  size_t index(int u, int v) const {
    return static_cast<size_t>(v - v0_) * static_cast<size_t>(w_) + static_cast<size_t>(u - u0_);
  }
  int u0_, v0_, w_ = 0, h_ = 0;
  std::vector<uint8_t> bits_;
};

}  // namespace

std::optional<LidarFix> localiseWithLidar(const std::vector<Eigen::Vector3f>& points,
                                          const Eigen::Matrix3d& K,
                                          const Eigen::Isometry3d& T_world_optical,
                                          const MaskPixels& mask, size_t min_lidar_points) {
  validateView(K, T_world_optical, mask);
  if (mask.empty()) return std::nullopt;
  const MaskBitmap bitmap(mask);
  const Eigen::Isometry3d T_optical_world = T_world_optical.inverse();
  std::vector<double> depths;
  for (const Eigen::Vector3f& pw : points) {
    if (!pw.allFinite()) continue;  // drivers mark missing returns with NaN
    const Eigen::Vector3d pc = T_optical_world * pw.cast<double>();
    if (pc.z() <= 0.0) continue;
    const Eigen::Vector3d uv = K * (pc / pc.z());
    if (bitmap.contains(uv.x(), uv.y())) depths.push_back(pc.z());
  }
  if (depths.size() < std::max<size_t>(min_lidar_points, 1)) return std::nullopt;
  const size_t mid = depths.size() / 2;
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(mid), depths.end());
  double median = depths[mid];
  if (depths.size() % 2 == 0)
    median = 0.5 * (median + *std::max_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(mid)));

  const CentroidRay ray = centroidRay(K, T_world_optical, mask);
  // The centroid ray at optical depth z: the direction's z component in the optical frame.
  const double dir_z = (T_world_optical.linear().transpose() * ray.direction).z();
  LidarFix fix;
  fix.median_depth = median;
  fix.num_points = depths.size();
  fix.point = ray.origin + (median / dir_z) * ray.direction;
  return fix;
}

}  // namespace wildos
