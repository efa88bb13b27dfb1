#include "wildos_core/util/stamp_order.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using wildos::StampOrder;
using V = StampOrder::Verdict;

TEST(StampOrder, FirstAndLaterStampsAreNew) {
  StampOrder order(1.0);
  EXPECT_EQ(order.check(50.0), V::kNew);
  order.accept(50.0);
  EXPECT_EQ(order.check(50.0), V::kNew);  // the same stamp again: a map republished
  EXPECT_EQ(order.check(50.2), V::kNew);
}

TEST(StampOrder, ALittleBeforeIsStaleFartherBackIsAJump) {
  StampOrder order(1.0);
  order.accept(50.0);
  EXPECT_EQ(order.check(49.8), V::kStale);
  EXPECT_EQ(order.check(49.0), V::kStale);  // the tolerance itself: still reordering
  EXPECT_EQ(order.check(48.9), V::kClockJumped);
  EXPECT_EQ(order.check(30.0), V::kClockJumped);
}

TEST(StampOrder, AfterAJumpTheOrderStartsAgainFromIt) {
  StampOrder order(1.0);
  order.accept(50.0);
  ASSERT_EQ(order.check(30.0), V::kClockJumped);
  order.accept(30.0);
  EXPECT_EQ(order.last(), 30.0);
  EXPECT_EQ(order.check(30.2), V::kNew);   // the stream goes on at once ...
  EXPECT_EQ(order.check(29.9), V::kStale);  // ... and reordering is still refused
}

TEST(StampOrder, ResetForgetsTheLastStamp) {
  StampOrder order(0.5);
  order.accept(50.0);
  order.reset();
  EXPECT_FALSE(order.any());
  EXPECT_EQ(order.check(10.0), V::kNew);
}

TEST(StampOrder, RefusesABadTolerance) {
  EXPECT_THROW(StampOrder{-1.0}, std::invalid_argument);
  EXPECT_THROW(StampOrder{NAN}, std::invalid_argument);
  EXPECT_THROW(StampOrder{INFINITY}, std::invalid_argument);
  EXPECT_NO_THROW(StampOrder{0.0});
}
