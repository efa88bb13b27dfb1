// Unicycle: the simulated robot standing in for Spot — a planar pose driven by
// (v, omega) under speed and acceleration limits, a rectangular footprint, and a
// collision test against the true world.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

// Spot's body seen from above: a rectangle centred on base_link, length along
// the heading (x) and width across it (y).
struct Footprint {
  double length = 1.1;  // [m]
  double width = 0.5;   // [m]

  double circumradius() const { return 0.5 * std::hypot(length, width); }
  double inscribedRadius() const { return 0.5 * std::min(length, width); }
  // The same rectangle grown by margin on every side.
  Footprint inflated(double margin) const { return {length + 2.0 * margin, width + 2.0 * margin}; }

  // Calls visit(ix, iy) for every cell of a grid of square cells that the
  // footprint overlaps with positive area; stops and returns false as soon as
  // visit does. centre is in continuous cell coordinates (cell (i, j) spans
  // [i, i+1) x [j, j+1)), yaw is measured from the grid's x axis and cell_size
  // converts the footprint's metres into cells. Exact: a separating-axis test
  // of each candidate cell against the rotated rectangle.
  template <class Visit>
  bool forEachCell(const Eigen::Vector2d& centre, double yaw, double cell_size,
                   Visit&& visit) const {
    const double a = 0.5 * length / cell_size, b = 0.5 * width / cell_size;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double ac = std::abs(c), as = std::abs(s);
    const double ext_x = a * ac + b * as, ext_y = a * as + b * ac;
    // A unit cell projects onto either rectangle axis with half-extent (|c| + |s|) / 2.
    const double cell_half = 0.5 * (ac + as);
    const int x0 = static_cast<int>(std::floor(centre.x() - ext_x));
    const int x1 = static_cast<int>(std::ceil(centre.x() + ext_x)) - 1;
    const int y0 = static_cast<int>(std::floor(centre.y() - ext_y));
    const int y1 = static_cast<int>(std::ceil(centre.y() + ext_y)) - 1;
    for (int iy = y0; iy <= y1; ++iy) {
      const double dy = iy + 0.5 - centre.y();
      for (int ix = x0; ix <= x1; ++ix) {
        const double dx = ix + 0.5 - centre.x();
        if (std::abs(c * dx + s * dy) >= a + cell_half) continue;
        if (std::abs(-s * dx + c * dy) >= b + cell_half) continue;
        if (!visit(ix, iy)) return false;
      }
    }
    return true;
  }
};

struct UnicycleLimits {
  double max_forward_speed = 1.0;         // [m/s]
  double max_reverse_speed = 0.3;         // [m/s], a magnitude
  double max_angular_speed = 1.0;         // [rad/s]
  double max_linear_acceleration = 1.0;   // [m/s^2], speeding up and braking
  double max_angular_acceleration = 2.0;  // [rad/s^2]

  double clampLinear(double v) const {
    return std::clamp(v, -max_reverse_speed, max_forward_speed);
  }
  double clampAngular(double w) const {
    return std::clamp(w, -max_angular_speed, max_angular_speed);
  }
};

class Unicycle {
 public:
  explicit Unicycle(const UnicycleLimits& limits = {}, const Footprint& footprint = {});

  // Places the robot at rest and zeroes the distance travelled.
  void reset(const wildos::Pose2D& pose);
  // Zeroes the velocity at once (a collision stops the robot).
  void stop();
  // Applies the command (v, omega) for dt seconds. The command is clamped to the
  // speed limits; the velocity then moves toward it no faster than the
  // acceleration limits allow, and the pose follows the exact arc of the mean
  // velocity over the step.
  void step(double v, double omega, double dt);

  const wildos::Pose2D& pose() const { return pose_; }
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return omega_; }
  // Length of the path driven since reset(), forwards and backwards alike [m].
  double distanceTravelled() const { return distance_; }
  const UnicycleLimits& limits() const { return limits_; }
  const Footprint& footprint() const { return footprint_; }

  // True when any raster cell under the footprint at pose is blocked (an
  // obstacle, water or bush) or lies outside the raster.
  bool collides(const WorldRaster& raster, const wildos::Pose2D& pose) const;
  bool inCollision(const WorldRaster& raster) const { return collides(raster, pose_); }

 private:
  UnicycleLimits limits_;
  Footprint footprint_;
  wildos::Pose2D pose_;
  double v_ = 0.0;
  double omega_ = 0.0;
  double distance_ = 0.0;
};

}  // namespace wildos_sim
