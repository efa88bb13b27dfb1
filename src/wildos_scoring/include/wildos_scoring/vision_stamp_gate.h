// Which vision maps are new to the scorer: a stamp after the last one used. Without
// more, a clock that jumps back (a bag played in a loop, a restarted simulator) would
// make every later stamp look old and stop scoring for good; a stamp more than the
// tolerance before the last one used is taken for such a jump, and the memory of the
// last stamp starts again from it.
#pragma once

namespace wildos_scoring {

class VisionStampGate {
 public:
  enum class Verdict {
    kNew,         // after the last stamp used (or none used yet)
    kSeen,        // the last stamp used, or a little before it: nothing new
    kClockJumped  // far before it: the clock went back; the memory is reset, use it
  };

  // Throws std::invalid_argument unless the tolerance [s] is finite and >= 0.
  explicit VisionStampGate(double jump_back_tolerance);

  Verdict check(double stamp);  // [s]
  void markUsed(double stamp) {
    last_used_ = stamp;
    used_ = true;
  }
  bool used(double stamp) const { return used_ && stamp == last_used_; }
  double lastUsed() const { return last_used_; }  // [s], kept through a reset for the log

 private:
  double tolerance_;
  double last_used_ = 0.0;
  bool used_ = false;
};

}  // namespace wildos_scoring
