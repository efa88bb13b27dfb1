#include "wildos_sim/mission/goal_reversals.h"

#include <gtest/gtest.h>

using wildos_sim::GoalReversalCounter;
using wildos_sim::Vec2;

TEST(GoalReversalCounter, SteadyAndGentlyTurningGoalsAreNoReversal) {
  GoalReversalCounter counter;
  for (int i = 0; i < 20; ++i) {
    const double a = 0.1 * i;  // a 115 degree turn in small steps, as along a curved path
    counter.add(Vec2(i, 0), Vec2(i + 5 * std::cos(a), 5 * std::sin(a)));
  }
  EXPECT_EQ(counter.reversals(), 0);
}

TEST(GoalReversalCounter, CountsEachSwitchBetweenOppositeFrontiers) {
  GoalReversalCounter counter;
  for (int i = 0; i < 6; ++i) counter.add(Vec2(0, 0), i % 2 ? Vec2(-5, 0.5) : Vec2(5, 0));
  EXPECT_EQ(counter.reversals(), 5);
}

TEST(GoalReversalCounter, IgnoresGoalsAtTheRobotAndNonFiniteGoals) {
  GoalReversalCounter counter;
  counter.add(Vec2(0, 0), Vec2(5, 0));
  counter.add(Vec2(0, 0), Vec2(-0.5, 0));  // holding: the goal is the robot's position
  counter.add(Vec2(0, 0), Vec2(NAN, 0));
  counter.add(Vec2(0, 0), Vec2(5, 1));
  EXPECT_EQ(counter.reversals(), 0);
}
