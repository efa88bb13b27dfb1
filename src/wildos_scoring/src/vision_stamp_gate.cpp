#include "wildos_scoring/vision_stamp_gate.h"

#include <cmath>
#include <stdexcept>

namespace wildos_scoring {

VisionStampGate::VisionStampGate(double jump_back_tolerance) : tolerance_(jump_back_tolerance) {
  if (!std::isfinite(tolerance_) || tolerance_ < 0.0)
    throw std::invalid_argument("clock_jump_tolerance must be a finite number >= 0 [s]");
}

VisionStampGate::Verdict VisionStampGate::check(double stamp) {
  if (!used_ || stamp > last_used_) return Verdict::kNew;
  if (last_used_ - stamp <= tolerance_) return Verdict::kSeen;  // a late set, or the same one
  used_ = false;
  return Verdict::kClockJumped;
}

}  // namespace wildos_scoring
