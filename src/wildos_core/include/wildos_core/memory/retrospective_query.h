// Retrospective query: "where did you see a golf cart?" answered from the VisualMemory
// before exploring. The entries whose feature is within tau_sim of the query's text
// embedding give bearing rays; the triangulation's robust estimator
// (robust_ray_intersection.h, the one GoalTriangulator runs) intersects them. Its inliers
// form a candidate; the rest are searched again for further objects. Candidates carry
// their spread and are ranked by evidence: views, baseline, similarity.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/memory/visual_memory.h"
#include "wildos_core/triangulation/robust_ray_intersection.h"

namespace wildos {

struct RetrospectiveQueryParams {
  float tau_sim = 0.09f;            // an entry is a hit when cos(entry, query) > tau_sim (paper's S_vis)
  RayIntersectionParams rays;       // the triangulation's (rayIntersectionParams(GoalTriangulatorParams))
  size_t max_candidates = 5;
  // The most similar hits only: a query near many entries (a common thing, a loose tau_sim)
  // must not make the robust estimator's O(hypotheses x rays) cost grow with the mission.
  size_t max_hits = 512;
  // A confident candidate (one the robot may go to at once): this many inlier views ...
  size_t min_views = 3;
  double min_baseline = 2.0;        // [m] ... this far apart (the largest distance between their cameras) ...
  double max_sigma_fraction = 0.25; // ... and a spread (largest sigma) at most this fraction of its range.
  double full_baseline = 10.0;      // [m] the baseline at which the evidence stops growing with it
};

void validate(const RetrospectiveQueryParams& params);  // throws std::invalid_argument

struct MemoryCandidate {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  size_t views = 0;            // inlier rays
  double baseline = 0.0;       // [m] largest distance between the inliers' cameras
  double similarity = 0.0;     // mean cosine of the inliers with the query
  double range = 0.0;          // [m] from the nearest inlier camera
  double sigma = 0.0;          // [m] sqrt of the covariance's largest eigenvalue
  double evidence = 0.0;       // ranking: views * similarity * min(1, baseline / full_baseline)
  bool confident = false;
  std::vector<size_t> entries;  // indices into VisualMemory::entries() of the inliers
  std::vector<CentroidRay> rays;  // their rays, in the same order
  std::vector<double> stamps;
  std::vector<double> similarities;
};

struct RetrospectiveResult {
  size_t hits = 0;  // entries above tau_sim
  std::vector<MemoryCandidate> candidates;  // best evidence first
};

// Throws std::invalid_argument on a bad query (wrong D, not finite, zero) or parameters.
RetrospectiveResult retrospectiveQuery(const VisualMemory& memory, const std::vector<float>& query,
                                       const RetrospectiveQueryParams& params);

// The candidates from a given set of rays and similarities (the query's second half; the
// benchmark and the tests use it on their own rays).
std::vector<MemoryCandidate> candidatesFromRays(const std::vector<CentroidRay>& rays,
                                                const std::vector<double>& similarity,
                                                const std::vector<double>& stamps,
                                                const RetrospectiveQueryParams& params);

// A ray as a camera view GoalTriangulator::addView takes: K = I, the optical z axis along
// the ray, one mask pixel at (0, 0); its centroid ray is the ray itself. The memory's rays
// reach the triangulation as such views, so one estimator and one set of rules decide.
struct RayView {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
  MaskPixels mask;
};
RayView viewOfRay(const CentroidRay& ray);

}  // namespace wildos
