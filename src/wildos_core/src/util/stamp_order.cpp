#include "wildos_core/util/stamp_order.h"

#include <cmath>
#include <stdexcept>

namespace wildos {

StampOrder::StampOrder(double jump_back_tolerance) : tolerance_(jump_back_tolerance) {
  if (!std::isfinite(tolerance_) || tolerance_ < 0.0)
    throw std::invalid_argument("clock_jump_tolerance must be a finite number >= 0 [s]");
}

StampOrder::Verdict StampOrder::check(double stamp) const {
  if (!any_ || stamp >= last_) return Verdict::kNew;
  return last_ - stamp <= tolerance_ ? Verdict::kStale : Verdict::kClockJumped;
}

}  // namespace wildos
