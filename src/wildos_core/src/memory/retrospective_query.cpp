#include "wildos_core/memory/retrospective_query.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace wildos {

void validate(const RetrospectiveQueryParams& p) {
  auto fail = [](const char* what) { throw std::invalid_argument(std::string("RetrospectiveQueryParams: ") + what); };
  if (!(p.tau_sim > -1.f && p.tau_sim < 1.f)) fail("tau_sim not in (-1, 1)");
  if (p.max_candidates < 1) fail("max_candidates < 1");
  if (p.max_hits < 2) fail("max_hits < 2");
  if (p.min_views < 2) fail("min_views < 2 (one ray fixes no point)");
  if (!(p.min_baseline >= 0.0) || !(p.full_baseline > 0.0)) fail("min_baseline < 0 or full_baseline <= 0");
  if (!(p.max_sigma_fraction > 0.0)) fail("max_sigma_fraction <= 0");
  if (!(p.rays.outlier_angle > 0.0) || !(p.rays.d_min >= 0.0) || !(p.rays.d_max > p.rays.d_min))
    fail("ray intersection parameters out of range");
}

std::vector<MemoryCandidate> candidatesFromRays(const std::vector<CentroidRay>& rays,
                                                const std::vector<double>& similarity,
                                                const std::vector<double>& stamps,
                                                const RetrospectiveQueryParams& params) {
  validate(params);
  if (similarity.size() != rays.size() || stamps.size() != rays.size())
    throw std::invalid_argument("candidatesFromRays: rays, similarities and stamps differ in number");
  std::vector<MemoryCandidate> out;
  std::vector<size_t> left(rays.size());
  for (size_t i = 0; i < left.size(); ++i) left[i] = i;
  // Each round explains one object's rays; what they leave may be another object's.
  while (out.size() < params.max_candidates && left.size() >= 2) {
    std::vector<CentroidRay> subset;
    subset.reserve(left.size());
    for (size_t i : left) subset.push_back(rays[i]);
    const RayIntersection r = robustRayIntersection(subset, params.rays);
    if (!r.ok) break;
    MemoryCandidate c;
    c.point = r.point;
    c.covariance = r.covariance;
    std::vector<size_t> rest;
    double sum_sim = 0.0;
    c.range = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < left.size(); ++k) {
      const size_t i = left[k];
      if (bearingError(rays[i], r.point) < params.rays.outlier_angle) {  // Tukey weight > 0: an inlier
        c.entries.push_back(i);
        c.rays.push_back(rays[i]);
        c.stamps.push_back(stamps[i]);
        c.similarities.push_back(similarity[i]);
        sum_sim += similarity[i];
        c.range = std::min(c.range, (r.point - rays[i].origin).norm());
      } else {
        rest.push_back(i);
      }
    }
    if (c.entries.size() < 2) break;
    c.views = c.entries.size();
    c.similarity = sum_sim / static_cast<double>(c.views);
    for (size_t a = 0; a < c.rays.size(); ++a)
      for (size_t b = a + 1; b < c.rays.size(); ++b)
        c.baseline = std::max(c.baseline, (c.rays[a].origin - c.rays[b].origin).norm());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(c.covariance, Eigen::EigenvaluesOnly);
    c.sigma = std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff()));
    c.evidence = static_cast<double>(c.views) * c.similarity * std::min(1.0, c.baseline / params.full_baseline);
    c.confident = c.views >= params.min_views && c.baseline >= params.min_baseline &&
                  c.sigma <= params.max_sigma_fraction * std::max(c.range, 1e-9);
    out.push_back(std::move(c));
    left.swap(rest);
  }
  std::stable_sort(out.begin(), out.end(), [](const MemoryCandidate& a, const MemoryCandidate& b) {
    if (a.confident != b.confident) return a.confident;
    return a.evidence > b.evidence;
  });
  return out;
}

RayView viewOfRay(const CentroidRay& ray) {
  // Optical z along the ray; x level where the ray allows (any frame with that z would do).
  const Eigen::Vector3d z = ray.direction.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitX());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  RayView v;
  v.T_world_optical.linear() << x, y, z;
  v.T_world_optical.translation() = ray.origin;
  v.mask = {Eigen::Vector2f(0.f, 0.f)};
  return v;
}

RetrospectiveResult retrospectiveQuery(const VisualMemory& memory, const std::vector<float>& query,
                                       const RetrospectiveQueryParams& params) {
  validate(params);
  RetrospectiveResult result;
  if (memory.size() == 0) return result;
  const std::vector<float> sims = memory.similarities(query);
  const std::vector<const MemoryEntry*> entries = memory.entries();
  std::vector<size_t> above;
  for (size_t i = 0; i < sims.size(); ++i)
    if (sims[i] > params.tau_sim) above.push_back(i);
  result.hits = above.size();
  if (above.size() > params.max_hits) {
    std::nth_element(above.begin(), above.begin() + static_cast<std::ptrdiff_t>(params.max_hits), above.end(),
                     [&](size_t a, size_t b) { return sims[a] > sims[b]; });
    above.resize(params.max_hits);
    std::sort(above.begin(), above.end());  // back in memory order: the same answer for the same hits
  }
  std::vector<size_t> index;
  std::vector<CentroidRay> rays;
  std::vector<double> sim, stamps;
  for (size_t i : above) {
    index.push_back(i);
    rays.push_back({entries[i]->origin, entries[i]->direction});
    sim.push_back(sims[i]);
    stamps.push_back(entries[i]->stamp);
  }
  result.candidates = candidatesFromRays(rays, sim, stamps, params);
  for (MemoryCandidate& c : result.candidates)
    for (size_t& e : c.entries) e = index[e];
  return result;
}

}  // namespace wildos
