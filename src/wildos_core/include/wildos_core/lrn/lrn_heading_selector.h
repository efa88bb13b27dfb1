// LrnHeadingSelector: the LRN baseline (Schmittle et al.) as the WildOS authors
// re-implemented it (REFERENCE-NOTES.md): memoryless apart from a low-pass filter,
// no graph. Visual frontier pixels above a threshold are back-projected at a fixed
// distance and histogrammed by world yaw around the robot; the histogram is
// normalised, blended with uniform, EMA-filtered, multiplied by a Gaussian around
// the goal heading and one around the previously chosen heading; the argmax
// heading becomes a goal d_local ahead (the goal itself when it is near).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wildos {

struct LrnParams {
  int n_bins = 72;                    // 5 degree yaw bins
  double frontier_threshold = 0.7;    // F_vis above this is frontier heat
  double opening_kernel = 0.021;      // opening of the heat mask, fraction of the image
                                      // width (the authors' 20 px at 960)
  double projection_distance = 5.0;   // [m] fixed back-projection depth
  double uniform_blend = 0.1;         // weight of the uniform histogram
  double ema_alpha = 0.1;             // weight of a new histogram in the filter
  double goal_sigma_deg = 90.0;       // Gaussian around the goal heading
  double previous_sigma_deg = 110.0;  // Gaussian around the previous heading
  double d_local = 5.0;               // [m] the goal ahead of the robot
  double goal_radius = 6.0;           // [m] nearer than this, the goal itself is sent
};

// One camera's frontier map with its pinhole intrinsics and optical-frame pose.
struct LrnCameraView {
  const float* frontiers = nullptr;  // F_vis, row-major, width * height
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  Eigen::Isometry3d world_from_optical = Eigen::Isometry3d::Identity();
};

class LrnHeadingSelector {
 public:
  // Throws std::invalid_argument for n_bins < 1, rates outside [0, 1] or
  // non-positive sigmas and distances.
  explicit LrnHeadingSelector(const LrnParams& params = LrnParams());

  // Adds one instant's frontier heat of all cameras to the filter. Cameras with
  // bad intrinsics or a non-finite pose are skipped (returns how many were used).
  int observe(const std::vector<LrnCameraView>& views, const Eigen::Vector2d& robot);
  // The histogram of yaw directions (world yaw of bin k = k * 360 / n_bins deg)
  // of one instant, before filtering: for tests and visualisation.
  std::vector<double> histogram(const std::vector<LrnCameraView>& views,
                                const Eigen::Vector2d& robot) const;

  // The local goal: the goal itself within goal_radius, else d_local along the
  // best heading. Records the heading for the next call.
  Eigen::Vector2d chooseGoal(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal);

  const std::vector<double>& filtered() const { return filtered_; }
  std::optional<double> previousHeading() const { return previous_heading_; }
  void reset();

 private:
  double binYaw(int k) const;

  LrnParams params_;
  std::vector<double> filtered_;  // EMA of the normalised, blended histograms
  bool has_observation_ = false;
  std::optional<double> previous_heading_;
};

}  // namespace wildos
