#include "wildos_sim/mission/fault_schedule.h"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

using wildos_sim::Corruption;
using wildos_sim::FaultKind;
using wildos_sim::FaultSchedule;

namespace {

std::string refusal(const std::string& spec) {
  try {
    FaultSchedule::parse(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSchedule, NoneAndEmptyInjectNothing) {
  for (const char* spec : {"", "none", "  "}) {
    const FaultSchedule s = FaultSchedule::parse(spec);
    EXPECT_TRUE(s.empty()) << spec;
    EXPECT_FALSE(s.tfMissing(10.0));
    EXPECT_EQ(s.clockLag(1e6), 0.0);
  }
}

TEST(FaultSchedule, ParsesEveryKind) {
  const FaultSchedule s = FaultSchedule::parse(
      "camera_silent:camera_front:at=40:for=30; tf_missing:at=40:for=5, clock_back:at=40:by=20;"
      "malformed:at=50.5:for=2.5");
  ASSERT_EQ(s.faults().size(), 4u);
  EXPECT_EQ(s.faults()[0].kind, FaultKind::kCameraSilent);
  EXPECT_EQ(s.faults()[0].camera, "front");  // the rig's name, without "camera_"
  EXPECT_EQ(s.faults()[0].end(), 70.0);
  EXPECT_EQ(s.faults()[1].kind, FaultKind::kTfMissing);
  EXPECT_EQ(s.faults()[2].kind, FaultKind::kClockBack);
  EXPECT_EQ(s.faults()[2].by, 20.0);
  EXPECT_EQ(s.faults()[3].kind, FaultKind::kMalformed);
  EXPECT_EQ(s.faults()[3].at, 50.5);
  EXPECT_EQ(s.faults()[3].duration, 2.5);
  EXPECT_EQ(FaultSchedule::parse("camera_silent:left:at=1:for=2").faults()[0].camera, "left");
}

TEST(FaultSchedule, ActiveFromStartUntilEnd) {
  const FaultSchedule s = FaultSchedule::parse("camera_silent:front:at=40:for=30;tf_missing:at=10:for=5;"
                                               "malformed:at=20:for=1");
  EXPECT_FALSE(s.cameraSilent("front", 39.99));
  EXPECT_TRUE(s.cameraSilent("front", 40.0));
  EXPECT_TRUE(s.cameraSilent("front", 69.99));
  EXPECT_FALSE(s.cameraSilent("front", 70.0));
  EXPECT_FALSE(s.cameraSilent("left", 50.0));  // only the camera named
  EXPECT_FALSE(s.tfMissing(9.9));
  EXPECT_TRUE(s.tfMissing(12.0));
  EXPECT_FALSE(s.tfMissing(15.0));
  EXPECT_FALSE(s.malformed(12.0));
  EXPECT_TRUE(s.malformed(20.5));
  EXPECT_FALSE(s.malformed(21.0));
}

TEST(FaultSchedule, ClockLagsByTheSumOfTheJumpsSoFar) {
  const FaultSchedule s = FaultSchedule::parse("clock_back:at=40:by=20;clock_back:at=60:by=10");
  EXPECT_EQ(s.clockLag(39.95), 0.0);
  EXPECT_EQ(s.clockLag(40.0), 20.0);
  EXPECT_EQ(s.clockLag(59.0), 20.0);
  EXPECT_EQ(s.clockLag(60.0), 30.0);
  // The stack's clock: back from 39.95 to 20, then forward again.
  EXPECT_LT(40.0 - s.clockLag(40.0), 39.95 - s.clockLag(39.95));
  EXPECT_GT(40.05 - s.clockLag(40.05), 40.0 - s.clockLag(40.0));
}

TEST(FaultSchedule, ClockMustStayAboveZero) {
  EXPECT_NE(refusal("clock_back:at=10:by=10").find("above 0"), std::string::npos);
  EXPECT_NE(refusal("clock_back:at=10:by=5;clock_back:at=12:by=7").find("above 0"), std::string::npos);
  EXPECT_NO_THROW(FaultSchedule::parse("clock_back:at=10:by=9.5"));
}

TEST(FaultSchedule, RefusesBadSpecsNamingTheFaultAndTheProblem) {
  const auto has = [](const std::string& spec, const std::string& words) {
    const std::string why = refusal(spec);
    return why.find(words) != std::string::npos && why.find(spec.substr(0, spec.find(';'))) != std::string::npos;
  };
  EXPECT_TRUE(has("camera_gone:at=1:for=2", "unknown kind 'camera_gone'"));
  EXPECT_TRUE(has("tf_missing:at=1", "'for=' is missing"));
  EXPECT_TRUE(has("tf_missing:for=1", "'at=' is missing"));
  EXPECT_TRUE(has("tf_missing:at=x:for=1", "at=x is not a finite number"));
  EXPECT_TRUE(has("tf_missing:at=3s:for=1", "at=3s is not a finite number"));
  EXPECT_TRUE(has("tf_missing:at=-3:for=1", "at=-3 is not a finite number"));
  EXPECT_TRUE(has("tf_missing:at=nan:for=1", "at=nan is not a finite number"));
  EXPECT_TRUE(has("tf_missing:at=1:for=0", "for must be > 0"));
  EXPECT_TRUE(has("tf_missing:at=1:for=2:at=3", "'at' given twice"));
  EXPECT_TRUE(has("tf_missing:at=1:by=2", "no key 'by'"));
  EXPECT_TRUE(has("clock_back:at=10:for=2", "no key 'for'"));
  EXPECT_TRUE(has("malformed:at=1:for=2:10", "'10' is not KEY=SECONDS"));
  EXPECT_TRUE(has("camera_silent:at=1:for=2", "needs a camera name"));
  // In a list, the refusal names the fault that is wrong.
  EXPECT_NE(refusal("tf_missing:at=1:for=2;malformed:at=1").find("fault 'malformed:at=1': 'for=' is missing"),
            std::string::npos);
  // Every refusal says what is expected.
  EXPECT_NE(refusal("bogus").find("camera_silent:CAMERA:at=T:for=D"), std::string::npos);
}

TEST(FaultSchedule, ChecksTheCameraNames) {
  const FaultSchedule s = FaultSchedule::parse("camera_silent:camera_back:at=1:for=2");
  try {
    s.checkCameras({"left", "front", "right"});
    FAIL() << "camera_back accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no camera 'camera_back'; the cameras are camera_left, camera_front, "
                                         "camera_right"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.checkCameras({}), std::invalid_argument);
  EXPECT_NO_THROW(FaultSchedule::parse("camera_silent:camera_front:at=1:for=2").checkCameras({"front"}));
}

TEST(FaultSchedule, TransitionsOncePerStartAndEnd) {
  const FaultSchedule s = FaultSchedule::parse("tf_missing:at=10:for=5;clock_back:at=12:by=4");
  EXPECT_TRUE(s.transitions(0.0, 9.95).empty());
  EXPECT_EQ(s.transitions(9.95, 10.0), std::vector<std::string>{"start tf_missing:at=10:for=5"});
  EXPECT_TRUE(s.transitions(10.0, 10.05).empty());
  EXPECT_EQ(s.transitions(11.95, 12.0), std::vector<std::string>{"start clock_back:at=12:by=4"});
  EXPECT_EQ(s.transitions(14.95, 15.0), std::vector<std::string>{"end tf_missing:at=10:for=5"});
  // One long step sees both.
  EXPECT_EQ(s.transitions(0.0, 100.0).size(), 3u);
}

TEST(FaultSchedule, CorruptionsTakeTurns) {
  std::set<Corruption> seen;
  for (uint64_t i = 0; i < 5; ++i) seen.insert(FaultSchedule::corruption(i));
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(FaultSchedule::corruption(7), FaultSchedule::corruption(2));
  EXPECT_STREQ(FaultSchedule::name(Corruption::kNanValues), "NaN values");
}

}  // namespace
