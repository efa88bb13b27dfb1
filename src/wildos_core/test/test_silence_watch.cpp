#include "wildos_core/util/silence_watch.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using wildos::SilenceWatch;

namespace {

// The rig's three cameras at 1.4 Hz from t0 to t1 (exclusive), without `missing`.
std::vector<SilenceWatch::Event> feed(SilenceWatch& w, double t0, double t1, const std::string& missing = "") {
  std::vector<SilenceWatch::Event> all;
  for (double t = t0; t < t1; t += 0.7) {
    std::vector<std::string> names;
    for (const char* c : {"left", "front", "right"})
      if (c != missing) names.push_back(c);
    for (const auto& e : w.heard(names, t)) all.push_back(e);
  }
  return all;
}

TEST(SilenceWatch, AllHeardNothingToSay) {
  SilenceWatch w(5.0);
  EXPECT_TRUE(feed(w, 0.0, 60.0).empty());
}

TEST(SilenceWatch, ASilentCameraIsReportedOnceAndItsReturnOnce) {
  SilenceWatch w(5.0);
  feed(w, 0.0, 20.0);
  const auto gone = feed(w, 20.0, 50.0, "front");  // 30 s silent
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].name, "front");
  EXPECT_TRUE(gone[0].silent);
  EXPECT_GT(gone[0].gap, 5.0);
  EXPECT_LT(gone[0].gap, 6.0);  // said as soon as the timeout passed, not at the end
  EXPECT_TRUE(w.silent("front"));
  EXPECT_FALSE(w.silent("left"));
  const auto back = feed(w, 50.0, 60.0);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].name, "front");
  EXPECT_FALSE(back[0].silent);
  EXPECT_NEAR(back[0].gap, 30.0, 1.0);
  EXPECT_FALSE(w.silent("front"));
}

TEST(SilenceWatch, AGapShorterThanTheTimeoutIsNotSilence) {
  SilenceWatch w(5.0);
  feed(w, 0.0, 20.0);
  EXPECT_TRUE(feed(w, 20.0, 24.0, "front").empty());
  EXPECT_TRUE(feed(w, 24.0, 40.0).empty());
}

TEST(SilenceWatch, AJumpBackOfTheClockIsNeitherSilenceNorReturn) {
  SilenceWatch w(5.0);
  feed(w, 0.0, 30.0);
  EXPECT_TRUE(feed(w, 10.0, 30.0).empty());  // a bag loop: 20 s back, every camera still there
  // ... and a camera silent after the jump is still caught, on the new clock.
  const auto gone = feed(w, 30.0, 40.0, "left");
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].name, "left");
}

TEST(SilenceWatch, RefusesABadTimeout) {
  EXPECT_THROW(SilenceWatch{0.0}, std::invalid_argument);
  EXPECT_THROW(SilenceWatch{-1.0}, std::invalid_argument);
  EXPECT_THROW(SilenceWatch{NAN}, std::invalid_argument);
}

}  // namespace
