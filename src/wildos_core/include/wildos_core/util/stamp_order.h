// StampOrder: orders a stream of stamped inputs (a stage's local maps). A stamp at or after
// the last one accepted is new; one a little before it (up to the tolerance: messages that
// arrived out of order) is stale and to be skipped; one farther back means the clock jumped
// back (a bag played in a loop, a restarted simulator or driver). Skipping those too would stop
// the stage until the clock caught up again — for good with a looped bag — so the order starts
// again from such a stamp.
#pragma once

namespace wildos {

class StampOrder {
 public:
  enum class Verdict { kNew, kStale, kClockJumped };

  // Throws std::invalid_argument unless the tolerance [s] is finite and >= 0.
  explicit StampOrder(double jump_back_tolerance = 1.0);

  Verdict check(double stamp) const;  // [s]
  void accept(double stamp) {
    last_ = stamp;
    any_ = true;
  }
  void reset() { any_ = false; }
  bool any() const { return any_; }
  double last() const { return last_; }  // [s] the last stamp accepted
  double tolerance() const { return tolerance_; }

 private:
  double tolerance_;
  double last_ = 0.0;
  bool any_ = false;
};

}  // namespace wildos
