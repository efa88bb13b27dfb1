// FaultSchedule: the faults a mission injects into what the simulator publishes, parsed from
// a spec such as "camera_silent:camera_front:at=40:for=30; tf_missing:at=60:for=5" (times in
// mission seconds). It answers which faults are active at a mission time, how far the clock
// the stack sees lags behind mission time (clock_back), and how to corrupt the n-th message
// of a malformed burst. ROS-free: sim_node applies it to the messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wildos_sim {

enum class FaultKind { kCameraSilent, kTfMissing, kClockBack, kMalformed };

struct Fault {
  FaultKind kind = FaultKind::kTfMissing;
  std::string camera;     // camera_silent: the rig's name of the camera ("front")
  double at = 0.0;        // [s] mission time it starts
  double duration = 0.0;  // [s] "for="; 0 for clock_back, which is a jump
  double by = 0.0;        // [s] clock_back: how far the stack's clock jumps back
  double end() const { return at + duration; }
  bool activeAt(double t) const { return t >= at && t < at + duration; }
};

// How one message of a malformed burst is broken; they take turns, so that a burst of a
// few seconds tries each on every input.
enum class Corruption { kTruncatedData, kWrongStep, kWrongEncoding, kNanValues, kMismatchedSize };

class FaultSchedule {
 public:
  FaultSchedule() = default;
  // "" or "none": no faults. Faults are separated by ';' or ','; fields by ':'. Throws
  // std::invalid_argument naming the fault and what is wrong with it.
  static FaultSchedule parse(const std::string& spec);

  // Throws std::invalid_argument when a camera_silent names none of `cameras`.
  void checkCameras(const std::vector<std::string>& cameras) const;

  const std::vector<Fault>& faults() const { return faults_; }
  bool empty() const { return faults_.empty(); }

  bool cameraSilent(const std::string& camera, double t) const;
  bool tfMissing(double t) const;
  bool malformed(double t) const;
  // [s] how far the stack's clock is behind mission time at t: the sum of the jumps so far.
  double clockLag(double t) const;
  // The faults that start or end in (from, to], as "start"/"end" lines for the log.
  std::vector<std::string> transitions(double from, double to) const;

  static Corruption corruption(uint64_t message_index);
  static const char* name(Corruption c);
  static const char* name(FaultKind k);
  static std::string describe(const Fault& f);

 private:
  std::vector<Fault> faults_;
};

}  // namespace wildos_sim
