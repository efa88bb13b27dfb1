// ROS 1 stamps are unsigned 32-bit seconds but durations signed 32-bit: the difference
// of a stamp after 2038-01-19 and an ordinary one does not fit, and roscpp throws
// std::runtime_error from inside library code (message_filters' synchronisers, tf2),
// where no stage can catch it and the nodelet manager ends. Stages refuse such stamps
// at their inputs. (Seconds only: wildos_core stays free of ROS.)
#pragma once

#include <cstdint>
#include <limits>

namespace wildos {

constexpr uint32_t kLastUsableStampSec = static_cast<uint32_t>(std::numeric_limits<int32_t>::max());

// True when a stamp of `sec` seconds differs from any other usable one by a duration ROS
// can hold.
constexpr bool stampUsable(uint32_t sec) { return sec <= kLastUsableStampSec; }

// True when `stamp` lies more than `max_ahead` seconds after `now` [s]. A stage that
// refuses stamps older than the last one it used would otherwise be stuck behind one
// stamp from the far future for good. now <= 0 (no clock yet): never.
constexpr bool stampFarAhead(double stamp, double now, double max_ahead) {
  return now > 0.0 && stamp - now > max_ahead;
}

}  // namespace wildos
