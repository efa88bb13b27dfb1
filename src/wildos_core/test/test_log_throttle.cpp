// One line per text and period; other texts are not held back by it. A hand-moved
// clock makes the period exact (no sleeps, no wall-clock race under load).
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "wildos_core/log_throttle.h"

using wildos::LogThrottle;
using std::chrono::milliseconds;

namespace {

struct ManualClock {
  std::chrono::steady_clock::time_point now{};
  LogThrottle::Clock function() {
    return [this] { return now; };
  }
};

}  // namespace

TEST(LogThrottle, LetsEachLineThroughOncePerPeriod) {
  ManualClock clock;
  LogThrottle throttle(0.05, clock.function());
  EXPECT_TRUE(throttle.due("camera_left: NaN pose"));
  EXPECT_FALSE(throttle.due("camera_left: NaN pose"));
  EXPECT_TRUE(throttle.due("camera_left: mask encoding 'rgb8'"));  // another kind: not hidden
  clock.now += milliseconds(49);
  EXPECT_FALSE(throttle.due("camera_left: NaN pose")) << "let through before the period ended";
  clock.now += milliseconds(1);
  EXPECT_TRUE(throttle.due("camera_left: NaN pose")) << "held back after the period";
  EXPECT_FALSE(throttle.due("camera_left: NaN pose"));
  clock.now += milliseconds(10);
  EXPECT_TRUE(throttle.due("camera_left: mask encoding 'rgb8'"));  // its own period ran out at 50 ms
}

TEST(LogThrottle, StaysBoundedWithChangingLines) {
  ManualClock clock;
  LogThrottle throttle(10.0, clock.function());
  EXPECT_TRUE(throttle.due("line 0"));
  EXPECT_FALSE(throttle.due("line 0"));
  for (int i = 1; i < 1000; ++i) throttle.due("line " + std::to_string(i));
  EXPECT_TRUE(throttle.due("line 0"));  // forgotten when the table was cleared
}

TEST(LogThrottle, DefaultsToTheSteadyClock) {
  LogThrottle throttle(3600.0);
  EXPECT_TRUE(throttle.due("x"));
  EXPECT_FALSE(throttle.due("x"));
}
