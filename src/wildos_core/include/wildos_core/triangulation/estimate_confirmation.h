// EstimateConfirmation: whether the goal estimate is really the object. A mask that
// fires on something else gives a consistent, well-triangulated estimate too; the robot
// drives there and would wait forever. Close to the estimate (well inside LiDAR range)
// the real object is unmistakable, so cameras that view the estimate from there and see
// no object mask, set after set, reject it; so does a robot standing on the estimate
// (closer than confirm_min_range) whose cameras facing it see no mask. Misses count only
// once the robot stopped closing in: a learned mask may fade on the real object as the
// robot drives up to it, and the robot is at the object a few seconds later. A rejected
// place is not accepted again.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/scoring/pinhole_camera.h"

namespace wildos {

struct EstimateConfirmationParams {
  double confirm_min_range = 2.0;  // [m] closer, the object may fill or leave the image
  double confirm_range = 8.0;      // [m] farther, a missing mask proves little
  size_t confirm_misses = 4;       // consecutive sets without the mask that reject
  double reject_radius = 5.0;      // [m] (ground plane) estimates this close to a rejected one are refused
  // [m] (ground plane) an estimate this close to the cameras' mean position lies under the
  // robot: no solid object is there, whatever the masks show (a mask that keeps firing on
  // the grass ahead held a robot standing on a false estimate; standing still, it made no
  // new views to move the estimate with). Only that point is wrong, the object may stand
  // a metre away: the place is not rejected. 0 turns the test off.
  double footprint_radius = 0.3;
  // [m] (ground plane) a set in which the robot is this much closer to the estimate than
  // in any set before is an approach: it counts no miss (nor restarts the count). The
  // default model's masks of the orange flag faded at 2-8 m and the flag was forgotten
  // 0.1-0.8 m from where the robot was driving. 0 turns the hold off.
  double approach_progress = 0.2;
};

// Throws std::invalid_argument unless 0 <= confirm_min_range < confirm_range (finite),
// confirm_misses >= 1, and reject_radius, footprint_radius and approach_progress >= 0
// (finite).
void validate(const EstimateConfirmationParams& params);

// One camera of a vision-maps set and how many object-mask pixels it has.
struct CameraSight {
  PinholeCamera camera;
  size_t mask_pixels = 0;
};

enum class ConfirmationResult {
  kNotViewed,    // no camera views the estimate from the band: the count is unchanged
  kSeen,         // a camera viewing it from the band has mask pixels: the count restarts
  kApproaching,  // viewed without a mask by a robot closing in: the count is unchanged
  kMiss,         // cameras view it from the band, none has a mask pixel
  kRejected,     // the confirm_misses-th consecutive miss: the estimate is rejected
};

const char* toString(ConfirmationResult result);

class EstimateConfirmation {
 public:
  explicit EstimateConfirmation(const EstimateConfirmationParams& params = {});  // validates

  // One vision-maps set against the current estimate (fixed frame). An estimate more
  // than reject_radius from the one the count is of starts a new count.
  ConfirmationResult update(const Eigen::Vector3d& estimate, const std::vector<CameraSight>& cameras);
  // Whether the estimate lies under the robot (within footprint_radius of the cameras'
  // mean position, ground plane).
  bool underfoot(const Eigen::Vector3d& estimate, const std::vector<CameraSight>& cameras) const;
  // The object was found at the estimate otherwise (a LiDAR fix): the count restarts.
  void confirm() { misses_ = 0; }
  // A new estimate is to come (a reset): the count restarts, rejected places stay.
  void restart() { startCount(Eigen::Vector3d::Constant(NAN)); }
  // Another object is searched for: rejected places are forgotten too.
  void clear();
  // A place given up elsewhere (the planner could not reach it, or found nothing there).
  void reject(const Eigen::Vector3d& p) { rejected_.push_back(p); }

  // Within reject_radius (ground plane) of a rejected estimate.
  bool isRejected(const Eigen::Vector3d& p) const;
  size_t misses() const { return misses_; }
  const std::vector<Eigen::Vector3d>& rejected() const { return rejected_; }
  const EstimateConfirmationParams& params() const { return params_; }
  // New parameters from the next update on; the count and the rejected places are kept.
  // Throws std::invalid_argument as the constructor does (nothing changes then).
  void setParams(const EstimateConfirmationParams& params) {
    validate(params);
    params_ = params;
  }

 private:
  // Whether the camera views p in front of it, inside its image, from the band.
  bool views(const PinholeCamera& camera, const Eigen::Vector3d& p) const;
  // Whether the robot came approach_progress closer to the estimate than ever in this count.
  bool closingIn(const Eigen::Vector3d& estimate, const std::vector<CameraSight>& cameras);
  void startCount(const Eigen::Vector3d& estimate);

  EstimateConfirmationParams params_;
  size_t misses_ = 0;
  Eigen::Vector3d counted_at_ = Eigen::Vector3d::Constant(NAN);  // the estimate the count is of
  double closest_ = INFINITY;  // [m] the robot's least distance to it in this count
  std::vector<Eigen::Vector3d> rejected_;
};

}  // namespace wildos
