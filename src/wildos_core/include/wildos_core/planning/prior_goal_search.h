// PriorGoalSearch: where to drive once the prior goal g0 is reached (or found
// unreachable) without the object ever having been seen. g0 is coarse: the object
// lies somewhere within its error around it, perhaps behind what hid it from g0
// itself. Algorithm 9 has nothing left to drive to there, so the robot would stop.
// Instead it visits waypoints on rings around g0, spaced so that every point of the
// disc of radius search_radius lies within about 0.7 spacing of one, each time the
// pending one nearest the robot; the cameras see around it on the way. A waypoint
// the robot comes within reach_radius of is visited; one it does not get
// progress_distance closer to within waypoint_timeout (inside a building, beyond the
// world) is given up. Not in the paper (README, "Planner").
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace wildos {

struct PriorGoalSearchParams {
  double search_radius = 25.0;     // [m] how far from g0 the object may be
  double spacing = 10.0;           // [m] between rings, and between waypoints on a ring
  double reach_radius = 2.0;       // [m] a waypoint this close to the robot is visited
  double waypoint_timeout = 40.0;  // [s] without progress_distance of approach: give up
  double progress_distance = 1.0;  // [m]
};

// Throws std::invalid_argument unless every value is finite, search_radius and
// spacing are > 0, reach_radius, waypoint_timeout and progress_distance >= 0.
void validate(const PriorGoalSearchParams& params);

// The waypoints around `centre`: the centre, then K = ceil(search_radius / spacing)
// rings of radius r_k = search_radius k / K, each with ceil(2 pi r_k / spacing)
// waypoints evenly spaced (every other ring turned by half a step).
std::vector<Eigen::Vector2d> searchRings(const Eigen::Vector2d& centre, const PriorGoalSearchParams& params);

class PriorGoalSearch {
 public:
  explicit PriorGoalSearch(const PriorGoalSearchParams& params = {});  // validates

  // Lays the waypoints around g0; an earlier search is dropped.
  void start(const Eigen::Vector2d& g0);
  void stop();
  const PriorGoalSearchParams& params() const { return params_; }
  bool active() const { return active_; }
  const Eigen::Vector2d& centre() const { return centre_; }

  // The waypoint to drive to with the robot at `robot` at time `t` [s]. First the
  // pending waypoints within reach_radius of the robot are visited, and the current
  // one is given up after waypoint_timeout without progress; then the current one
  // is kept, or the pending one nearest the robot becomes current. None when the
  // search is not active or no waypoint is pending.
  std::optional<Eigen::Vector2d> update(const Eigen::Vector2d& robot, double t);
  // The planner cannot reach the current waypoint: give it up now.
  void giveUpCurrent();

  const std::vector<Eigen::Vector2d>& pending() const { return pending_; }
  size_t visited() const { return visited_; }
  size_t givenUp() const { return given_up_; }

 private:
  PriorGoalSearchParams params_;
  bool active_ = false;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> pending_;
  std::optional<size_t> current_;  // index into pending_
  double best_distance_ = 0.0;     // the robot's closest approach to the current waypoint
  double progress_time_ = 0.0;     // when it last improved by progress_distance
  size_t visited_ = 0, given_up_ = 0;

  void drop(size_t index);
};

}  // namespace wildos
