// PathFollower: the controller half of the Nav2 stand-in — pure pursuit along a
// planned path, producing (v, omega) within the unicycle's limits. It turns in
// place when the path lies far off its heading, slows toward the end, drives
// reverse stretches backwards and stops within a tolerance of the path end.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/robot/unicycle.h"

namespace wildos_sim {

struct PathFollowerConfig {
  // Pure-pursuit lookahead [m]: speed times lookahead_time, within [min_lookahead,
  // lookahead]. Slow on a tight curve, the robot looks closer and cuts it less.
  double lookahead = 1.0;
  double min_lookahead = 0.4;
  double lookahead_time = 0.8;      // [s]
  double goal_tolerance = 0.15;     // [m] from the path end (and from each cusp)
  double rotate_threshold = 0.9;    // [rad] heading error that starts a turn in place
  double rotate_resume = 0.25;      // [rad] heading error that ends it (hysteresis)
  double rotate_gain = 2.0;         // [1/s] turn-in-place rate per radian of error
  double slowdown_distance = 1.0;   // [m] before the end (or a cusp) where speed ramps down
  double min_speed = 0.1;           // [m/s] floor of the ramp, so the end is reached
};

struct VelocityCommand {
  double v = 0.0;      // [m/s], negative backwards
  double omega = 0.0;  // [rad/s], counter-clockwise
};

class PathFollower {
 public:
  explicit PathFollower(const UnicycleLimits& limits = {}, const PathFollowerConfig& config = {});

  // Poses along the path from near the robot to its end. A step whose direction
  // opposes the pose's heading is driven backwards; the path splits at each
  // cusp into stretches driven in one direction.
  void setPath(const std::vector<wildos::Pose2D>& path);
  void clear();

  // The command for the robot at pose; zero once done().
  VelocityCommand compute(const wildos::Pose2D& pose);

  bool hasPath() const { return !stretches_.empty(); }
  // The path end was reached (or there is no path).
  bool done() const { return done_; }
  // True while the last command was a turn in place.
  bool rotating() const { return rotating_; }

 private:
  // A part of the path driven in one direction, as a polyline with arc lengths.
  struct Stretch {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> arc;   // arc length at each point
    std::vector<double> turn;  // |heading change| at each point [rad]
    bool reverse = false;
  };

  // Moves progress_ to the closest point of the current stretch ahead of it.
  void updateProgress(const Eigen::Vector2d& position);
  // The point at arc_length along the stretch; past the end it continues along
  // the last segment's direction, so the approach stays straight.
  Eigen::Vector2d pointAt(double arc_length) const;
  // Speed at which the heading change along the next `window` metres can be
  // driven within the angular speed limit.
  double bendSpeed(double window) const;

  UnicycleLimits limits_;
  PathFollowerConfig config_;
  std::vector<Stretch> stretches_;
  size_t current_ = 0;     // stretch being driven
  size_t segment_ = 0;     // segment of the current stretch holding progress_
  double progress_ = 0.0;  // arc length of the robot's projection on the stretch
  double speed_ = 0.0;     // magnitude of the last commanded speed
  bool done_ = true;
  bool rotating_ = false;
};

}  // namespace wildos_sim
