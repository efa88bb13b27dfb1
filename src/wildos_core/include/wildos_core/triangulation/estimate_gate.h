// EstimateGate: which goal estimates may become the planner's goal (issue: goal
// switches on evidence). Triangulation published goals 1.2 m under the ground and
// 24.6 m in the air from 3 inlier views, and the planner switched to each at once; a
// mask on something else beside the start pulled a robot 150 m back across the map.
//  - Plausible: its height lies in a band around the ground; its spread is bounded
//    relative to its range; it lies within the particles' depth d_max of the cameras
//    (near-parallel rays meet far beyond what a mask can show); its inlier views see it
//    under enough parallax (driving straight at an object gives no depth). A LiDAR fix has measured depth: height only.
//  - Switch on evidence: a plausible estimate replaces the current goal when it is the
//    same goal moved (within same_goal_radius), when there is no current goal (none yet,
//    or it was forgotten), or when its evidence beats the current goal's by
//    switch_margin. Evidence: inlier views (LiDAR fixes count lidar_weight each) times
//    the parallax factor, over (1 + spread / range).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos {

struct EstimateEvidence {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double sigma = 0.0;     // [m] largest standard deviation of its spread
  double range = 0.0;     // [m] from the latest view's camera
  size_t support = 0;     // inlier views, or agreeing LiDAR fixes
  double parallax = 0.0;  // [rad] largest angle between two inlier views, seen from it
  bool lidar = false;     // a LiDAR fix (measured depth)
};

struct EstimateGateParams {
  double min_height = -0.5;  // [m] above the ground: lower is underground
  double max_height = 5.0;   // [m] higher is in the air (the objects stand on the ground)
  double max_spread_fraction = 0.5;  // sigma / range above this: depth not fixed yet
  double max_range = 100.0;          // [m] farther from the latest view: beyond d_max
  double min_parallax_deg = 3.0;     // inlier views must see it this far apart
  double parallax_full_deg = 10.0;   // parallax at which evidence stops growing
  double lidar_weight = 3.0;         // evidence of one LiDAR fix, in inlier views
  double same_goal_radius = 5.0;     // [m] a move within this updates the same goal
  double switch_margin = 2.0;        // a different goal must have this times the evidence
  // g0 is a goal too: a first estimate farther than prior_radius from it must bring at
  // least prior_evidence (a mask on a look-alike 57 m from g0, from 4 views at 50 m,
  // took a robot 90 m out of its way on fence_corridor). 0 evidence: off.
  double prior_radius = 30.0;   // [m]
  double prior_evidence = 6.0;  // in inlier views at full parallax
};

class EstimateGate {
 public:
  // Throws std::invalid_argument on an out-of-domain parameter.
  explicit EstimateGate(const EstimateGateParams& params = {});

  // Why the estimate may not become a goal, or none when it is plausible.
  // ground_height: the ground's height under the robot [m] in the estimate's frame.
  std::optional<std::string> implausible(const EstimateEvidence& e, double ground_height) const;
  double evidence(const EstimateEvidence& e) const;
  // Whether `candidate` replaces `current` (none: there is no goal estimate now; then
  // the prior g0, when known, is the goal it must beat). Sets `why`.
  bool replaces(const EstimateEvidence& candidate, const std::optional<EstimateEvidence>& current,
                std::string& why, const std::optional<Eigen::Vector2d>& prior = std::nullopt) const;

  const EstimateGateParams& params() const { return params_; }

 private:
  EstimateGateParams params_;
};

// The largest angle between two of the rays' origins seen from `point` (the parallax of
// the views), over the rays that pass within max_miss [rad] of it (the inliers).
double inlierParallax(const std::vector<CentroidRay>& rays, const Eigen::Vector3d& point, double max_miss);

}  // namespace wildos
