// One line per text and period; other texts are not held back by it.
#include <thread>

#include <gtest/gtest.h>

#include "wildos_core/log_throttle.h"

using wildos::LogThrottle;

TEST(LogThrottle, LetsEachLineThroughOncePerPeriod) {
  LogThrottle throttle(0.05);
  EXPECT_TRUE(throttle.due("camera_left: NaN pose"));
  EXPECT_FALSE(throttle.due("camera_left: NaN pose"));
  EXPECT_TRUE(throttle.due("camera_left: mask encoding 'rgb8'"));  // another kind: not hidden
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  EXPECT_TRUE(throttle.due("camera_left: NaN pose"));
  for (int i = 0; i < 1000; ++i) throttle.due("line " + std::to_string(i));  // stays bounded
  EXPECT_TRUE(throttle.due("line 0"));
}
