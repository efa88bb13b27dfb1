#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "wildos_sim/mission/goal_estimate_track.h"

using namespace wildos_sim;

namespace {

// The robot drives north along x = 0 towards an object at (0, 100), one metre per second.
Vec2 robotAt(double t) { return Vec2(0.0, t); }

}  // namespace

TEST(GoalEstimateTrack, RecordsTheFirstEstimateWithItsErrorAndRange) {
  GoalEstimateTrack track(Vec2(0, 100));
  for (double t = 0; t < 20; t += 1) track.addRobot(t, robotAt(t));
  EXPECT_FALSE(track.first());
  track.addEstimate(20, robotAt(20), Vec2(6, 108));  // 10 m off, 80 m away
  track.addEstimate(30, robotAt(30), Vec2(3, 104));  // 5 m off
  ASSERT_TRUE(track.first());
  EXPECT_DOUBLE_EQ(track.first()->error_m, 10.0);
  EXPECT_DOUBLE_EQ(track.first()->range_m, 80.0);
  EXPECT_DOUBLE_EQ(track.first()->time_s, 20.0);
  EXPECT_DOUBLE_EQ(track.last()->error_m, 5.0);
  EXPECT_EQ(track.estimates().size(), 2u);
}

TEST(GoalEstimateTrack, JudgesTheLatestEstimateWhenTheRobotFirstComesWithin50m) {
  GoalEstimateTrack track(Vec2(0, 100));
  track.addEstimate(10, robotAt(10), Vec2(0, 120));  // 20 m off
  track.addEstimate(40, robotAt(40), Vec2(0, 96));   // 4 m off, 60 m away
  for (double t = 41; t <= 60; t += 1) track.addRobot(t, robotAt(t));
  track.addEstimate(70, robotAt(70), Vec2(0, 100.5));  // later, better ones do not count
  ASSERT_TRUE(track.nearTime());
  EXPECT_DOUBLE_EQ(*track.nearTime(), 50.0);
  ASSERT_TRUE(track.atNear());
  EXPECT_DOUBLE_EQ(track.atNear()->error_m, 4.0);
  EXPECT_DOUBLE_EQ(track.last()->error_m, 0.5);
  // Leaving and coming back within 50 m changes nothing.
  track.addRobot(80, Vec2(0, 0));
  track.addRobot(90, robotAt(60));
  EXPECT_DOUBLE_EQ(*track.nearTime(), 50.0);
}

TEST(GoalEstimateTrack, HasNoEstimateAt50mWhenNoneCameBefore) {
  GoalEstimateTrack track(Vec2(0, 100));
  for (double t = 0; t <= 55; t += 1) track.addRobot(t, robotAt(t));
  track.addEstimate(56, robotAt(56), Vec2(1, 100));
  EXPECT_DOUBLE_EQ(*track.nearTime(), 50.0);
  EXPECT_FALSE(track.atNear());
  // An estimate heard in the step the robot crosses 50 m came after that moment (the
  // robot's position is taken first).
  GoalEstimateTrack other(Vec2(0, 100));
  other.addEstimate(50, robotAt(50), Vec2(2, 100));
  EXPECT_DOUBLE_EQ(*other.nearTime(), 50.0);
  EXPECT_FALSE(other.atNear());
}

TEST(GoalEstimateTrack, TakesTheFirstEstimateBasedPlanAsTheSwitchFromG0) {
  GoalEstimateTrack track(Vec2(0, 100));
  track.addGoalSource(1.0, false);
  EXPECT_FALSE(track.switchTime());
  track.addGoalSource(21.4, true);
  track.addGoalSource(22.0, false);  // e.g. after a reset
  track.addGoalSource(30.0, true);
  ASSERT_TRUE(track.switchTime());
  EXPECT_DOUBLE_EQ(*track.switchTime(), 21.4);
}

TEST(GoalEstimateTrack, IgnoresEstimatesThatAreNotFinite) {
  GoalEstimateTrack track(Vec2(0, 100));
  track.addEstimate(1, robotAt(1), Vec2(NAN, 3));
  EXPECT_TRUE(track.estimates().empty());
}

TEST(GoalEstimateTrack, WritesNullForWhatDidNotHappen) {
  GoalEstimateTrack track(Vec2(2, 100));
  std::ostringstream none;
  track.writeJson(none);
  EXPECT_NE(none.str().find("\"estimates\": 0"), std::string::npos) << none.str();
  EXPECT_NE(none.str().find("\"first_error_m\": null"), std::string::npos);
  EXPECT_NE(none.str().find("\"error_at_50m_m\": null"), std::string::npos);
  EXPECT_NE(none.str().find("\"goal_switch_time_s\": null"), std::string::npos);

  track.addEstimate(20, robotAt(20), Vec2(2, 90));
  track.addGoalSource(20.2, true);
  for (double t = 21; t <= 60; t += 1) track.addRobot(t, robotAt(t));
  std::ostringstream some;
  track.writeJson(some);
  const std::string j = some.str();
  EXPECT_NE(j.find("\"object\": [2.000, 100.000]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"first_error_m\": 10.000"), std::string::npos) << j;
  EXPECT_NE(j.find("\"first_range_m\": 80.025"), std::string::npos) << j;
  EXPECT_NE(j.find("\"time_at_50m_s\": 51.000"), std::string::npos) << j;
  EXPECT_NE(j.find("\"error_at_50m_m\": 10.000"), std::string::npos) << j;
  EXPECT_NE(j.find("\"final_error_m\": 10.000"), std::string::npos) << j;
  EXPECT_NE(j.find("\"goal_switch_time_s\": 20.200"), std::string::npos) << j;
}
