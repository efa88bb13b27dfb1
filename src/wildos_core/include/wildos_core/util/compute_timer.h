// ComputeTimer: what one message cost a stage, in wall time and in CPU time of
// the thread that handled it. Every nodelet reports it per message on
// ~compute_time (wildos_msgs/ComputeTime), so that a soak can draw each stage's
// cost against distance and a mission can be summed into CPU-seconds per
// mission-second. Thread CPU time leaves out waits (TF, a lockstep clock, a
// mutex) and other nodelets' threads; it also leaves out a library's own worker
// threads (libtorch's intra-op pool), which only the wall time shows.
#pragma once

#include <string>

namespace wildos {

struct ComputeTime {
  double wall_ms = 0.0;
  double cpu_ms = 0.0;  // of the calling thread only
};

class ComputeTimer {
 public:
  ComputeTimer() { restart(); }
  void restart();
  // Since construction or the last restart(); call from the thread that started it.
  ComputeTime elapsed() const;

 private:
  double wall0_ms_ = 0.0;
  double cpu0_ms_ = 0.0;
};

// Monotonic wall clock and this thread's CPU clock [ms], from an arbitrary origin.
double wallClockMs();
double threadCpuMs();

// A wildos_msgs/ComputeTime (or any message with its fields), filled without this
// library depending on ROS: the one line each nodelet adds.
template <class Msg, class Stamp>
Msg computeTimeMsg(const std::string& stage, const Stamp& stamp, const ComputeTime& t) {
  Msg m;
  m.header.stamp = stamp;
  m.stage = stage;
  m.wall_ms = t.wall_ms;
  m.cpu_ms = t.cpu_ms;
  return m;
}

}  // namespace wildos
