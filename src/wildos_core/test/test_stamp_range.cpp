// stampUsable / stampFarAhead (util/stamp_range.h): which ROS stamps a stage may take.
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "wildos_core/util/stamp_range.h"

using namespace wildos;

namespace {

// What roscpp does with a difference of two stamps: it must fit a signed 32-bit second.
bool durationFits(uint32_t a, uint32_t b) {
  const int64_t d = int64_t(a) - int64_t(b);
  return d >= std::numeric_limits<int32_t>::min() && d <= std::numeric_limits<int32_t>::max();
}

}  // namespace

TEST(StampRange, UsableUpToTheLastSecondBefore2038) {
  EXPECT_TRUE(stampUsable(0));
  EXPECT_TRUE(stampUsable(1766400000u));  // 2025-12-22
  EXPECT_TRUE(stampUsable(2147483647u));  // 2038-01-19 03:14:07
  EXPECT_FALSE(stampUsable(2147483648u));
  EXPECT_FALSE(stampUsable(3000000000u));
  EXPECT_FALSE(stampUsable(std::numeric_limits<uint32_t>::max()));  // the fuzzer's end of time
}

// The property the stages rely on: any two usable stamps (zero included) differ by a
// duration ROS can hold, and an unusable one does not with some usable one.
TEST(StampRange, AnyTwoUsableStampsHaveADurationThatFits) {
  const uint32_t usable[] = {0u, 1u, 1000u, 1766400000u, kLastUsableStampSec - 1, kLastUsableStampSec};
  for (uint32_t a : usable)
    for (uint32_t b : usable) EXPECT_TRUE(durationFits(a, b)) << a << " - " << b;
  const uint32_t unusable[] = {kLastUsableStampSec + 1, 3000000000u, std::numeric_limits<uint32_t>::max()};
  for (uint32_t a : unusable) {
    ASSERT_FALSE(stampUsable(a));
    EXPECT_FALSE(durationFits(a, 0)) << a;  // (0 - 2^31 just fits: durations go one further down)
  }
}

TEST(StampRange, FarAheadOnlyBeyondTheMarginAndOnlyWithAClock) {
  const double now = 1766400000.0;
  EXPECT_FALSE(stampFarAhead(now, now, 30.0));
  EXPECT_FALSE(stampFarAhead(now + 30.0, now, 30.0));  // at the margin: a clock a little off
  EXPECT_TRUE(stampFarAhead(now + 30.5, now, 30.0));
  EXPECT_TRUE(stampFarAhead(now + 1e9, now, 30.0));
  EXPECT_FALSE(stampFarAhead(now - 1e6, now, 30.0));  // the past is another check's business
  EXPECT_FALSE(stampFarAhead(now, 0.0, 30.0)) << "no clock yet (simulated time before /clock)";
}
