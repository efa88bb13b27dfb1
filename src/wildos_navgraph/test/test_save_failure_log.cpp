#include "wildos_navgraph/save_failure_log.h"

#include <gtest/gtest.h>

namespace wildos_navgraph {
namespace {

const char* kFull = "cannot save g.txt: writing g.txt.tmp failed: File too large";
const char* kReadOnly = "cannot save g.txt: cannot create g.txt.tmp: Permission denied";

TEST(SaveFailureLog, LogsTheFirstFailureOfAKindOnly) {
  SaveFailureLog log(60.0);
  EXPECT_TRUE(log.failed(kFull, 0.0));
  for (double t = 2.0; t < 60.0; t += 2.0) EXPECT_FALSE(log.failed(kFull, t)) << t;
  EXPECT_EQ(log.failures(), 30u);
}

TEST(SaveFailureLog, RepeatsALastingFailureAfterThePeriod) {
  SaveFailureLog log(60.0);
  EXPECT_TRUE(log.failed(kFull, 0.0));
  EXPECT_FALSE(log.failed(kFull, 59.0));
  EXPECT_TRUE(log.failed(kFull, 60.5));
  EXPECT_FALSE(log.failed(kFull, 61.0));
}

// A throttle per call site would swallow the second kind for the rest of its period.
TEST(SaveFailureLog, LogsAnotherKindAtOnce) {
  SaveFailureLog log(60.0);
  EXPECT_TRUE(log.failed(kReadOnly, 0.0));
  EXPECT_FALSE(log.failed(kReadOnly, 2.0));
  EXPECT_TRUE(log.failed(kFull, 4.0));
  EXPECT_FALSE(log.failed(kFull, 6.0));
  EXPECT_TRUE(log.failed(kReadOnly, 8.0));
}

TEST(SaveFailureLog, ASuccessCountsTheFailuresOnceAndStartsOver) {
  SaveFailureLog log(60.0);
  EXPECT_EQ(log.succeeded(), 0u);  // nothing failed: nothing to say
  log.failed(kFull, 0.0);
  log.failed(kFull, 2.0);
  log.failed(kFull, 4.0);
  EXPECT_EQ(log.succeeded(), 3u);
  EXPECT_EQ(log.succeeded(), 0u);
  // The same fault coming back after a success is news again.
  EXPECT_TRUE(log.failed(kFull, 6.0));
}

}  // namespace
}  // namespace wildos_navgraph
