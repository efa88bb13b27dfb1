// VisionStampGate: new vision maps pass once; after the clock jumps back (a bag loop)
// they pass again instead of being taken for old ones forever.
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_scoring/vision_stamp_gate.h"

using wildos_scoring::VisionStampGate;
using Verdict = VisionStampGate::Verdict;

TEST(VisionStampGate, PassesEachNewStampOnce) {
  VisionStampGate gate(1.0);
  EXPECT_EQ(gate.check(100.0), Verdict::kNew);
  EXPECT_EQ(gate.check(100.0), Verdict::kNew);  // not used yet: still new
  gate.markUsed(100.0);
  EXPECT_TRUE(gate.used(100.0));
  EXPECT_EQ(gate.check(100.0), Verdict::kSeen);
  EXPECT_EQ(gate.check(99.5), Verdict::kSeen);  // a late set within the tolerance
  EXPECT_EQ(gate.check(100.1), Verdict::kNew);
}

TEST(VisionStampGate, TakesAStampFarBeforeTheLastForAClockJumpAndCarriesOn) {
  VisionStampGate gate(1.0);
  gate.markUsed(500.0);
  EXPECT_EQ(gate.check(3.0), Verdict::kClockJumped);  // the bag started again
  EXPECT_FALSE(gate.used(500.0));
  EXPECT_EQ(gate.check(3.0), Verdict::kNew);  // reported once, then plain new maps
  gate.markUsed(3.0);
  EXPECT_EQ(gate.check(3.2), Verdict::kNew);
  EXPECT_EQ(gate.check(3.0), Verdict::kSeen);
}

TEST(VisionStampGate, RefusesAToleranceThatIsNotANumberOrNegative) {
  EXPECT_THROW(VisionStampGate(-1.0), std::invalid_argument);
  EXPECT_THROW(VisionStampGate(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_NO_THROW(VisionStampGate(0.0));
}
