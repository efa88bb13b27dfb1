#include "wildos_core/triangulation/estimate_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wildos {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string format(const char* fmt, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

EstimateGate::EstimateGate(const EstimateGateParams& p) : params_(p) {
  const bool ok = std::isfinite(p.min_height) && std::isfinite(p.max_height) && p.min_height < p.max_height &&
                  p.max_spread_fraction > 0.0 && p.max_range > 0.0 && p.min_parallax_deg >= 0.0 &&
                  p.parallax_full_deg > 0.0 && p.lidar_weight > 0.0 && p.same_goal_radius >= 0.0 &&
                  p.switch_margin >= 1.0 && p.prior_radius >= 0.0 && p.prior_evidence >= 0.0 &&
                  std::isfinite(p.max_spread_fraction + p.max_range + p.parallax_full_deg + p.lidar_weight +
                                p.same_goal_radius + p.switch_margin + p.prior_radius + p.prior_evidence);
  if (!ok)
    throw std::invalid_argument("EstimateGate: need min_height < max_height, max_spread_fraction, "
                                "max_range, parallax_full_deg, lidar_weight > 0, switch_margin >= 1, all finite");
}

std::optional<std::string> EstimateGate::implausible(const EstimateEvidence& e, double ground_height) const {
  if (!e.position.allFinite() || !std::isfinite(e.sigma) || !std::isfinite(ground_height))
    return std::string("not finite");
  const double h = e.position.z() - ground_height;
  if (h < params_.min_height) return format("%.1f m under the ground (least %.1f m)", -h, -params_.min_height);
  if (h > params_.max_height) return format("%.1f m above the ground (at most %.1f m)", h, params_.max_height);
  if (e.lidar) return std::nullopt;
  if (e.range > params_.max_range)
    return format("%.0f m from the cameras, beyond d_max = %.0f m: rays that meet that far are near-parallel",
                  e.range, params_.max_range);
  if (e.sigma > params_.max_spread_fraction * std::max(e.range, 1e-6))
    return format("spread %.1f m at %.1f m range: depth not fixed yet", e.sigma, e.range);
  if (e.parallax < params_.min_parallax_deg * kDeg)
    return format("its views see it only %.1f degrees apart (least %.1f): no depth", e.parallax / kDeg,
                  params_.min_parallax_deg);
  return std::nullopt;
}

double EstimateGate::evidence(const EstimateEvidence& e) const {
  if (e.lidar) return params_.lidar_weight * static_cast<double>(e.support);
  const double parallax = std::min(1.0, e.parallax / (params_.parallax_full_deg * kDeg));
  return static_cast<double>(e.support) * parallax / (1.0 + e.sigma / std::max(e.range, 1e-6));
}

bool EstimateGate::replaces(const EstimateEvidence& c, const std::optional<EstimateEvidence>& current,
                            std::string& why, const std::optional<Eigen::Vector2d>& prior) const {
  if (!current) {
    const double from_prior = prior ? (c.position.head<2>() - *prior).norm() : 0.0;
    if (from_prior > params_.prior_radius && evidence(c) < params_.prior_evidence) {
      why = format("%.0f m from g0 with evidence %.1f: g0 holds", from_prior, evidence(c));
      return false;
    }
    why = "no goal estimate yet";
    return true;
  }
  const double moved = (c.position - current->position).head<2>().norm();
  if (moved <= params_.same_goal_radius) {
    why = format("the same goal, moved %.1f m (%.0f m allowed)", moved, params_.same_goal_radius);
    return true;
  }
  const double ec = evidence(c), eo = evidence(*current);
  if (ec >= params_.switch_margin * eo) {
    why = format("evidence %.1f against the current goal's %.1f", ec, eo);
    return true;
  }
  why = format("evidence %.1f does not beat the current goal's %.1f by the margin", ec, eo);
  return false;
}

double inlierParallax(const std::vector<CentroidRay>& rays, const Eigen::Vector3d& point, double max_miss) {
  std::vector<Eigen::Vector3d> seen;  // unit directions from the point to inlier cameras
  seen.reserve(rays.size());
  const double cos_miss = std::cos(max_miss);
  for (const CentroidRay& r : rays) {
    const Eigen::Vector3d to_point = point - r.origin;
    const double d = to_point.norm();
    if (!(d > 1e-9) || r.direction.dot(to_point) / d < cos_miss) continue;
    seen.push_back(-to_point / d);
  }
  double min_cos = 1.0;
  for (size_t i = 0; i < seen.size(); ++i)
    for (size_t j = i + 1; j < seen.size(); ++j) min_cos = std::min(min_cos, seen[i].dot(seen[j]));
  return std::acos(std::clamp(min_cos, -1.0, 1.0));
}

}  // namespace wildos
