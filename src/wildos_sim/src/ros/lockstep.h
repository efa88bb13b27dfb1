// Lockstep: simulated time moves on only once the stack has answered the latest sensors,
// so that a mission does not depend on how busy the machine is.
#pragma once

#include <functional>
#include <mutex>

#include <ros/time.h>

namespace wildos_sim {

// One answer the lockstep waits for: the latest stamp heard, and whether the stage stayed
// silent past the timeout (then it is not waited for until it speaks again). The counts go
// into results.json, so that a run whose stage went silent does not pass for a whole one.
struct Ack {
  const char* what;
  const char* key;  // its name in results.json
  bool wanted = true, silent = false;
  double stamp = -1.0;  // sim seconds
  int answers = 0, timeouts = 0;
  void heard(const ros::Time& t) { stamp = std::max(stamp, t.toSec()); silent = false; ++answers; }
  bool answered(double t) const { return !wanted || silent || stamp >= t - 1e-6; }
};

class Lockstep {
 public:
  // Each local map must be answered by a graph and a local goal stamped with the map's
  // stamp (or later); with a vision model, the latest camera set by its vision maps too.
  Ack graph{"navigation graph", "navgraph"}, local_goal{"local goal", "local_goal"},
      vision_maps{"vision maps", "vision_maps"};
  double camera_stamp = -1.0;  // the latest camera set, which the vision maps must answer

  explicit Lockstep(double timeout) : timeout_(timeout) {}
  // The stack's clock jumped back (fault injection): answers are awaited at the new stamps.
  void restartClock() {
    for (Ack* ack : {&graph, &local_goal, &vision_maps}) ack->stamp = -1.0;
    camera_stamp = -1.0;
  }
  double timeout() const { return timeout_; }

  // Blocks until every wanted answer to the local map of `map_stamp` has come, or warns
  // once about each stage silent for the timeout. `mutex` guards the Acks (the callbacks
  // call heard() under it); `offer(vision_due)` runs every second while waiting, without
  // the lock, to publish the sensors again (a stage may have subscribed after they went out).
  void wait(const ros::Time& map_stamp, std::mutex& mutex, const std::function<void(bool)>& offer);

 private:
  double timeout_;  // [s] wall clock
};

}  // namespace wildos_sim
