#include "wildos_core/triangulation/robust_ray_intersection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include <Eigen/Cholesky>

namespace wildos {

namespace {

double tukeyWeight(double theta, double cutoff) {
  if (theta >= cutoff) return 0.0;
  const double u = theta / cutoff;
  return (1.0 - u * u) * (1.0 - u * u);
}

// Midpoint of the closest approach of two rays; false when they are near
// parallel or the point is not at least d_min in front of both cameras.
bool pairMidpoint(const CentroidRay& a, const CentroidRay& b, double d_min, Eigen::Vector3d& out) {
  const Eigen::Vector3d w0 = a.origin - b.origin;
  const double c = a.direction.dot(b.direction);
  const double denom = 1.0 - c * c;
  if (denom < 1e-12) return false;
  const double da = a.direction.dot(w0), db = b.direction.dot(w0);
  const double s = (c * db - da) / denom;  // along a
  const double t = (db - c * da) / denom;  // along b
  if (s < d_min || t < d_min) return false;
  out = 0.5 * (a.origin + s * a.direction + b.origin + t * b.direction);
  return true;
}

double msacCost(const std::vector<CentroidRay>& rays, const Eigen::Vector3d& p, double cutoff) {
  double cost = 0.0;
  for (const CentroidRay& r : rays) {
    const double e = std::min(bearingError(r, p), cutoff);
    cost += e * e;
  }
  return cost;
}

std::vector<std::pair<size_t, size_t>> hypothesisPairs(size_t n, const RayIntersectionParams& params) {
  std::vector<std::pair<size_t, size_t>> pairs;
  if (n * (n - 1) / 2 <= params.max_hypotheses) {
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
    return pairs;
  }
  std::mt19937 rng(params.seed);
  auto draw = [&](size_t m) { return static_cast<size_t>((static_cast<uint64_t>(rng()) * m) >> 32); };
  while (pairs.size() < params.max_hypotheses) {
    const size_t i = draw(n), j = draw(n - 1);
    pairs.emplace_back(i, j >= i ? j + 1 : j);  // j != i
  }
  return pairs;
}

struct Normal {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double sum_w = 0.0, sum_w_sin2 = 0.0;
  Eigen::Vector3d sum_w_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_w_direction = Eigen::Vector3d::Zero();
  size_t inliers = 0;
};

// The weighted normal equations of sum_i w_i |P_i (p - o_i)|^2 / r_i^2 around p.
Normal normalEquations(const std::vector<CentroidRay>& rays, const Eigen::Vector3d& p, double cutoff) {
  Normal n;
  for (const CentroidRay& r : rays) {
    const double theta = bearingError(r, p);
    const double w = tukeyWeight(theta, cutoff);
    if (w <= 0.0) continue;
    const double range2 = std::max((p - r.origin).squaredNorm(), 1e-12);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - r.direction * r.direction.transpose();
    n.A += (w / range2) * P;
    n.b += (w / range2) * (P * r.origin);
    n.sum_w += w;
    const double s = std::sin(theta);
    n.sum_w_sin2 += w * s * s;
    n.sum_w_origin += w * r.origin;
    n.sum_w_direction += w * r.direction;
    ++n.inliers;
  }
  return n;
}

// Keeps the depth of p in front of the inlier cameras within [d_min, d_max]: a
// near-parallel bundle leaves the depth free, and the particles assume that range.
Eigen::Vector3d clampDepth(const Normal& n, const Eigen::Vector3d& p, double d_min, double d_max) {
  const Eigen::Vector3d centre = n.sum_w_origin / n.sum_w;
  const Eigen::Vector3d axis = n.sum_w_direction.normalized();
  const double s = (p - centre).dot(axis);
  const double clamped = std::clamp(s, d_min, d_max);
  return p + (clamped - s) * axis;
}

}  // namespace

double bearingError(const CentroidRay& ray, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - ray.origin;
  if (v.squaredNorm() == 0.0) return M_PI;
  return std::atan2(v.cross(ray.direction).norm(), v.dot(ray.direction));
}

RayIntersection robustRayIntersection(const std::vector<CentroidRay>& rays,
                                      const RayIntersectionParams& params) {
  RayIntersection result;
  if (rays.size() < 2) return result;
  const double cutoff = params.outlier_angle;

  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p;
  for (const auto& [i, j] : hypothesisPairs(rays.size(), params)) {
    Eigen::Vector3d candidate;
    if (!pairMidpoint(rays[i], rays[j], params.d_min, candidate)) continue;
    const double cost = msacCost(rays, candidate, cutoff);
    if (cost < best_cost) {
      best_cost = cost;
      p = candidate;
    }
  }
  if (!std::isfinite(best_cost)) return result;

  Normal n;
  for (int it = 0; it < params.iterations; ++it) {
    n = normalEquations(rays, p, cutoff);
    if (n.inliers < 2) return result;
    // A tiny ridge toward the current point keeps the solve defined for a
    // near-parallel bundle; it moves a well-conditioned solution by ~1e-12.
    const double mu = 1e-12 * n.A.trace();
    const Eigen::Vector3d next = clampDepth(
        n, (n.A + mu * Eigen::Matrix3d::Identity()).ldlt().solve(n.b + mu * p), params.d_min,
        params.d_max);
    const double step = (next - p).norm();
    p = next;
    if (step < 1e-9 * (1.0 + p.norm())) break;
  }
  n = normalEquations(rays, p, cutoff);
  if (n.inliers < 2) return result;

  result.ok = true;
  result.point = p;
  result.inliers = n.inliers;
  // Each ray gives two angular residual components; three unknowns.
  const double dof = std::max(2.0 * n.sum_w - 3.0, 1.0);
  const double sigma2 = std::max(n.sum_w_sin2 / dof, params.angular_noise * params.angular_noise);
  const double mu = 1e-12 * n.A.trace();
  result.covariance = sigma2 * (n.A + mu * Eigen::Matrix3d::Identity()).inverse();
  return result;
}

}  // namespace wildos
