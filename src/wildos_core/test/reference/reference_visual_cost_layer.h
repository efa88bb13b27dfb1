// The plain statement of VisualCostLayer's projection and fusion, the fast layer
// is held to: every pixel of a block read one by one, each block's ray through the
// full K^-1 and pose and intersected with the ground plane, its footprint tested
// against every cell near it by separating axes, and the cells kept in a map over
// the whole lattice (no window).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "wildos_core/planning/visual_cost_layer.h"

namespace wildos::reference {

class ReferenceVisualCostLayer {
 public:
  struct Cell {
    float log_odds = 0.0f;
    int observations = 0;
  };
  using Key = std::pair<long long, long long>;  // lattice index (floor(x / cs), floor(y / cs))

  explicit ReferenceVisualCostLayer(const VisualCostLayerParams& params) : p_(params) {}

  void integrate(const std::vector<TraversabilityView>& views, double ground_height) {
    std::map<Key, std::pair<float, int>> frame;  // sum and count of the frame's samples
    for (const TraversabilityView& view : views) {
      const PinholeCamera& cam = view.camera;
      const cv::Mat& T = *view.T_vis;
      const int s = p_.stride;
      for (int by = 0; by < T.rows / s; ++by) {
        for (int bx = 0; bx < T.cols / s; ++bx) {
          double sum = 0.0;
          int ground_pixels = 0;
          for (int r = by * s; r < (by + 1) * s; ++r)
            for (int c = bx * s; c < (bx + 1) * s; ++c)
              if (rayOf(cam, c, r).z() < 0.0) sum += T.at<float>(r, c), ++ground_pixels;
          if (ground_pixels == 0) continue;
          const float mean = static_cast<float>(sum / ground_pixels);
          Eigen::Vector2d quad[4];
          if (!footprint(cam, bx * s + 0.5 * (s - 1), by * s + 0.5 * (s - 1), ground_height, quad))
            continue;
          Eigen::Vector2d lo = quad[0], hi = quad[0];
          for (const auto& q : quad) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
          const long long x0 = static_cast<long long>(std::floor(lo.x() / p_.cell_size)) - 1;
          const long long x1 = static_cast<long long>(std::floor(hi.x() / p_.cell_size)) + 1;
          const long long y0 = static_cast<long long>(std::floor(lo.y() / p_.cell_size)) - 1;
          const long long y1 = static_cast<long long>(std::floor(hi.y() / p_.cell_size)) + 1;
          for (long long y = y0; y <= y1; ++y)
            for (long long x = x0; x <= x1; ++x)
              if (overlapsCell(quad, x, y)) {
                auto& acc = frame[{x, y}];
                acc.first += mean;
                ++acc.second;
              }
        }
      }
    }
    for (const auto& [key, acc] : frame) {
      Cell& cell = cells_[key];
      const float mean = acc.first / static_cast<float>(acc.second);
      cell.log_odds += mean < static_cast<float>(p_.tau_block) ? p_.hit_log_odds : p_.miss_log_odds;
      cell.log_odds = std::min(p_.max_log_odds, std::max(p_.min_log_odds, cell.log_odds));
      ++cell.observations;
    }
  }

  Cell cell(long long x, long long y) const {
    const auto it = cells_.find({x, y});
    return it == cells_.end() ? Cell() : it->second;
  }
  const std::map<Key, Cell>& cells() const { return cells_; }

  static Eigen::Vector3d rayOf(const PinholeCamera& cam, double u, double v) {
    return cam.pose().linear() * (cam.K().inverse() * Eigen::Vector3d(u, v, 1));
  }

  // Where a ray from the camera meets the plane z = ground_height; none when it
  // does not look down.
  static bool groundPoint(const PinholeCamera& cam, const Eigen::Vector3d& ray,
                          double ground_height, Eigen::Vector3d& g) {
    if (ray.z() >= 0.0) return false;
    g = cam.position() + ((ground_height - cam.position().z()) / ray.z()) * ray;
    return true;
  }

  // The block's ground footprint (world xy, convex, in order); false when the
  // ground between its edge rays lies outside [r_min, r_max].
  bool footprint(const PinholeCamera& cam, double u, double v, double ground_height,
                 Eigen::Vector2d (&quad)[4]) const {
    const Eigen::Vector3d c = cam.position();
    const double height = c.z() - ground_height;
    if (height <= 0.0) return false;
    const Eigen::Vector3d centre_ray = rayOf(cam, u, v);
    const Eigen::Vector2d flat = centre_ray.head<2>();
    if (flat.norm() <= 1e-9) return false;
    // The ground ranges of the block's lower and upper edge rays.
    double edge[2];
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector3d e;
      const double dv = k == 0 ? 0.5 * p_.stride : -0.5 * p_.stride;
      edge[k] = groundPoint(cam, rayOf(cam, u, v + dv), ground_height, e)
                    ? (e.head<2>() - c.head<2>()).norm()
                    : std::numeric_limits<double>::infinity();
    }
    const double near = std::max(p_.r_min, std::min(edge[0], edge[1]));
    const double far = std::min(p_.r_max, std::max(edge[0], edge[1]));
    if (!(far > near)) return false;
    // Width: the block's s / f radians at the slant range of each end.
    auto width = [&](double r) { return std::hypot(r, height) * p_.stride / cam.K()(0, 0); };
    const Eigen::Vector2d h = flat / flat.norm(), n(-h.y(), h.x());
    const Eigen::Vector2d a = c.head<2>() + near * h, b = c.head<2>() + far * h;
    quad[0] = a + n * width(near) / 2;
    quad[1] = b + n * width(far) / 2;
    quad[2] = b - n * width(far) / 2;
    quad[3] = a - n * width(near) / 2;
    return true;
  }

  // Positive-area overlap of a convex quadrilateral and cell (x, y), by the
  // separating axis theorem: the cell's two axes and the quadrilateral's edge normals.
  bool overlapsCell(const Eigen::Vector2d (&quad)[4], long long x, long long y) const {
    const double cs = p_.cell_size;
    const Eigen::Vector2d square[4] = {{x * cs, y * cs}, {(x + 1) * cs, y * cs},
                                       {(x + 1) * cs, (y + 1) * cs}, {x * cs, (y + 1) * cs}};
    std::vector<Eigen::Vector2d> axes = {{1, 0}, {0, 1}};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d e = quad[(k + 1) % 4] - quad[k];
      if (e.norm() > 0.0) axes.push_back(Eigen::Vector2d(-e.y(), e.x()));
    }
    for (const Eigen::Vector2d& axis : axes) {
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& q : quad) a0 = std::min(a0, q.dot(axis)), a1 = std::max(a1, q.dot(axis));
      for (const auto& q : square) b0 = std::min(b0, q.dot(axis)), b1 = std::max(b1, q.dot(axis));
      if (a1 <= b0 || b1 <= a0) return false;
    }
    return true;
  }

 private:
  VisualCostLayerParams p_;
  std::map<Key, Cell> cells_;
};

}  // namespace wildos::reference
