#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_sim/planning/local_planner.h"

using wildos::CellState;
using wildos::LocalMap;
using wildos::Pose2D;
using wildos_sim::Footprint;
using wildos_sim::LocalPlanner;
using wildos_sim::LocalPlannerConfig;
using Status = wildos_sim::LocalPlanner::Status;

namespace {

constexpr float kUnknown = -1.0f;

// A 20 m x 20 m map at 0.1 m centred on the origin; fill(x, y) gives the
// traversability at each cell centre (negative: unknown).
LocalMap makeMap(const std::function<float(double, double)>& fill,
                 const Pose2D& origin = Pose2D{-10.0, -10.0, 0.0}) {
  const int n = 200;
  const double res = 0.1;
  std::vector<float> t(static_cast<size_t>(n) * n);
  const LocalMap frame(n, n, res, origin, std::vector<float>(t.size(), 1.0f), 0.5f);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const Eigen::Vector2d c = frame.cellCenter(ix, iy);
      t[static_cast<size_t>(iy) * n + ix] = fill(c.x(), c.y());
    }
  return LocalMap(n, n, res, origin, std::move(t), 0.5f);
}

// A 0.3 m thick wall along x = 0, open for y in [gap_lo, gap_hi].
std::function<float(double, double)> wall(double gap_lo, double gap_hi) {
  return [=](double x, double y) {
    return std::abs(x) < 0.15 && !(y > gap_lo && y < gap_hi) ? 0.0f : 1.0f;
  };
}

// Independent of the planner: dense points over the footprint, each in a known
// free cell.
bool footprintFree(const LocalMap& map, const Pose2D& p, const Footprint& fp) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  for (double u = -0.5 * fp.length + 1e-6; u <= 0.5 * fp.length; u += 0.02) {
    for (double v = -0.5 * fp.width + 1e-6; v <= 0.5 * fp.width; v += 0.02) {
      int ix, iy;
      if (!map.worldToCell({p.x + c * u - s * v, p.y + s * u + c * v}, ix, iy)) return false;
      if (map.state(ix, iy) != CellState::kFree) return false;
    }
  }
  return true;
}

// Every state free for the footprint the plan was made with, consecutive states
// close together, the path starting at the start.
void expectValidPath(const LocalMap& map, const LocalPlanner::Plan& plan, const Pose2D& start,
                     const LocalPlannerConfig& config) {
  ASSERT_FALSE(plan.path.empty());
  EXPECT_NEAR(plan.path.front().x, start.x, 1e-9);
  EXPECT_NEAR(plan.path.front().y, start.y, 1e-9);
  const Footprint fp = config.footprint.inflated(plan.margin);
  for (size_t i = 0; i < plan.path.size(); ++i) {
    EXPECT_TRUE(footprintFree(map, plan.path[i], fp))
        << "state " << i << " at " << plan.path[i].x << ", " << plan.path[i].y;
    if (i > 0) {
      const double step = std::hypot(plan.path[i].x - plan.path[i - 1].x,
                                     plan.path[i].y - plan.path[i - 1].y);
      EXPECT_LE(step, config.path_spacing + 1e-6);
    }
  }
}

// The iteration bound alone ends each search, so that a loaded machine does
// not change the outcome.
LocalPlannerConfig reproducible() {
  LocalPlannerConfig config;
  config.time_budget = 10.0;
  return config;
}

double endDistance(const LocalPlanner::Plan& plan, const Eigen::Vector2d& goal) {
  return std::hypot(plan.path.back().x - goal.x(), plan.path.back().y - goal.y());
}

}  // namespace

TEST(LocalPlanner, PlansToTheGoalOnAnOpenMap) {
  const LocalMap map = makeMap([](double, double) { return 1.0f; });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-6.0, 0.0, 0.0};
  const Eigen::Vector2d goal(6.0, 1.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  ASSERT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  EXPECT_LE(endDistance(plan, goal), config.goal_tolerance + 1e-9);
  EXPECT_NEAR(plan.goal_distance, endDistance(plan, goal), 1e-12);
  EXPECT_EQ(plan.margin, config.safety_margin);
  // Nearly straight: the straight line is 12.04 m.
  EXPECT_LT(plan.length, 12.6);
  EXPECT_GT(plan.length, 11.7);
}

TEST(LocalPlanner, PassesAWallThroughItsGap) {
  const LocalMap map = makeMap(wall(2.0, 3.4));
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-5.0, -3.0, 0.0};
  const Eigen::Vector2d goal(5.0, -3.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  ASSERT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  int crossings = 0;
  for (size_t i = 1; i < plan.path.size(); ++i) {
    if ((plan.path[i - 1].x < 0.0) != (plan.path[i].x < 0.0)) {
      ++crossings;
      EXPECT_GT(plan.path[i].y, 2.0);
      EXPECT_LT(plan.path[i].y, 3.4);
    }
  }
  EXPECT_EQ(crossings, 1);
  std::printf("gap plan: %.1f ms, %u iterations, %.2f m\n", plan.planning_time * 1e3,
              plan.iterations, plan.length);
}

TEST(LocalPlanner, DoesNotPlanThroughAClosedWall) {
  const LocalMap map = makeMap(wall(100.0, 100.0));
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-5.0, -3.0, 0.0};
  const Eigen::Vector2d goal(5.0, -3.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  EXPECT_TRUE(plan.status == Status::kApproximate || plan.status == Status::kUnreachable)
      << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  for (const Pose2D& p : plan.path) EXPECT_LT(p.x, -0.15);
  EXPECT_GT(plan.goal_distance, 5.0);
  // The nearest reachable states are at the wall, facing it or alongside it.
  if (plan.status == Status::kApproximate) {
    EXPECT_LT(plan.goal_distance, 6.0);
  }
}

TEST(LocalPlanner, TreatsUnknownCellsAsNotFree) {
  // Known free for x < 2, unknown beyond; the goal lies in the unknown part.
  const LocalMap map = makeMap([](double x, double) { return x < 2.0 ? 1.0f : kUnknown; });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-5.0, 0.0, 0.0};
  const Eigen::Vector2d goal(5.0, 0.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  EXPECT_EQ(plan.status, Status::kApproximate) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  // The padded footprint stays on known cells: its centre at least 0.4 m from x = 2.
  EXPECT_GT(plan.goal_distance, 3.3);
  // It still gets as close as the known space allows.
  EXPECT_LT(plan.goal_distance, 4.0);
}

TEST(LocalPlanner, ApproachesAGoalBeyondTheMapEdge) {
  const LocalMap map = makeMap([](double, double) { return 1.0f; });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{0.0, 0.0, M_PI};  // facing away; pi is the edge of OMPL's yaw range
  const Eigen::Vector2d goal(30.0, 0.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  EXPECT_EQ(plan.status, Status::kApproximate) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  EXPECT_GT(plan.path.back().x, 8.5);
}

TEST(LocalPlanner, BacksOutOfADeadEnd) {
  // A 1.0 m wide corridor closed at x = 3: too narrow for the padded footprint
  // (0.8 m wide, 1.61 m across its diagonal) to turn, so it must reverse.
  const LocalMap map = makeMap([](double x, double y) {
    const bool corridor = x > -8.0 && x < 3.0 && std::abs(y) < 0.5;
    const bool hall = x <= -8.0;
    return corridor || hall ? 1.0f : 0.0f;
  });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{1.5, 0.0, 0.0};  // facing the closed end
  const Eigen::Vector2d goal(-9.0, 0.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  ASSERT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  int backwards = 0;
  for (size_t i = 1; i < plan.path.size(); ++i) {
    const Pose2D& a = plan.path[i - 1];
    const Pose2D& b = plan.path[i];
    if ((b.x - a.x) * std::cos(a.yaw) + (b.y - a.y) * std::sin(a.yaw) < 0.0) ++backwards;
  }
  EXPECT_GT(backwards, 0);
  std::printf("dead-end plan: %.1f ms, %u iterations, %.2f m, %d reverse steps\n",
              plan.planning_time * 1e3, plan.iterations, plan.length, backwards);
}

TEST(LocalPlanner, GivesTheSamePlanForTheSameInputs) {
  const LocalMap map = makeMap(wall(2.0, 3.4));
  LocalPlannerConfig config = reproducible();
  LocalPlanner first(config), second(config);
  const Pose2D start{-5.0, -3.0, 0.3};
  const Eigen::Vector2d goal(5.0, -2.0);
  const LocalPlanner::Plan a = first.plan(start, goal, map);
  const LocalPlanner::Plan again = first.plan(start, goal, map);
  const LocalPlanner::Plan b = second.plan(start, goal, map);
  for (const LocalPlanner::Plan* other : {&again, &b}) {
    ASSERT_EQ(a.path.size(), other->path.size());
    for (size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_EQ(a.path[i].x, other->path[i].x);
      EXPECT_EQ(a.path[i].y, other->path[i].y);
      EXPECT_EQ(a.path[i].yaw, other->path[i].yaw);
    }
  }
  config.seed = 7;
  LocalPlanner reseeded(config);
  const LocalPlanner::Plan c = reseeded.plan(start, goal, map);
  bool differs = c.path.size() != a.path.size();
  for (size_t i = 0; !differs && i < a.path.size(); ++i)
    differs = c.path[i].x != a.path[i].x || c.path[i].y != a.path[i].y;
  EXPECT_TRUE(differs) << "the seed does not reach the random streams";
}

TEST(LocalPlanner, ReportsReachedWithinTheGoalTolerance) {
  const LocalMap map = makeMap([](double, double) { return 1.0f; });
  LocalPlanner planner(reproducible());
  const LocalPlanner::Plan plan = planner.plan(Pose2D{1.0, 1.0, 0.0}, {1.1, 1.1}, map);
  EXPECT_EQ(plan.status, Status::kReached);
  ASSERT_EQ(plan.path.size(), 1u);
  EXPECT_EQ(plan.length, 0.0);
}

TEST(LocalPlanner, TakesUnknownCellsUnderTheRobotAsFree) {
  // The sensor leaves a blind patch under the robot's body.
  const LocalMap map = makeMap([](double x, double y) {
    return std::abs(x + 5.0) < 0.5 && std::abs(y) < 0.2 ? kUnknown : 1.0f;
  });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-5.0, 0.0, 0.0};
  const LocalPlanner::Plan plan = planner.plan(start, {3.0, 2.0}, map);
  EXPECT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  // Only the blind patch at the start may be unknown.
  for (size_t i = 0; i < plan.path.size(); ++i) {
    if (std::hypot(plan.path[i].x - start.x, plan.path[i].y - start.y) > 1.5) {
      EXPECT_TRUE(footprintFree(map, plan.path[i], config.footprint)) << i;
    }
  }
}

TEST(LocalPlanner, DropsTheMarginToLeaveAnObstacleCloseBy) {
  // An obstacle 0.05 m from the robot's side: inside the safety margin.
  const LocalMap map = makeMap([](double, double y) { return y > 0.3 && y < 1.0 ? 0.0f : 1.0f; });
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{-5.0, 0.0, 0.0};
  const Eigen::Vector2d goal(4.0, -2.0);
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  EXPECT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  EXPECT_EQ(plan.margin, 0.0);
  expectValidPath(map, plan, start, config);
}

TEST(LocalPlanner, ReportsUnreachableWhenTheStartIsInCollision) {
  const LocalMap map = makeMap([](double x, double) { return std::abs(x) < 0.2 ? 0.0f : 1.0f; });
  LocalPlanner planner(reproducible());
  const LocalPlanner::Plan plan = planner.plan(Pose2D{0.0, 0.0, 0.0}, {5.0, 0.0}, map);
  EXPECT_EQ(plan.status, Status::kUnreachable);
  ASSERT_EQ(plan.path.size(), 1u);
}

TEST(LocalPlanner, PlansOnARotatedMap) {
  const Pose2D origin{-3.0, -12.0, 0.5};  // the map's x axis points 29 degrees left of east
  const LocalMap map = makeMap(
      [](double x, double y) {
        const bool pillar = std::hypot(x - 4.0, y - 0.0) < 1.0;
        return pillar ? 0.0f : 1.0f;
      },
      origin);
  const LocalPlannerConfig config = reproducible();
  LocalPlanner planner(config);
  const Pose2D start{1.0, 0.0, 0.0};
  const Eigen::Vector2d goal(7.0, 0.0);
  ASSERT_TRUE(map.contains({start.x, start.y}));
  ASSERT_TRUE(map.contains(goal));
  const LocalPlanner::Plan plan = planner.plan(start, goal, map);
  ASSERT_EQ(plan.status, Status::kPlanned) << statusName(plan.status);
  expectValidPath(map, plan, start, config);
  EXPECT_LE(endDistance(plan, goal), config.goal_tolerance + 1e-9);
}

TEST(LocalPlanner, StopsAtTheTimeBudget) {
  const LocalMap map = makeMap(wall(100.0, 100.0));  // never solved: the search runs to its bound
  LocalPlannerConfig config;
  config.time_budget = 0.03;
  config.max_iterations = 1000000;
  // A clock that moves 1 ms on each reading: the budget is 30 readings, whatever the load.
  auto now = std::make_shared<std::chrono::steady_clock::time_point>();
  unsigned readings = 0;
  LocalPlanner planner(config, [now, &readings] {
    ++readings;
    return *now += std::chrono::milliseconds(1);
  });
  const LocalPlanner::Plan plan = planner.plan(Pose2D{-5.0, -3.0, 0.0}, {5.0, -3.0}, map);
  EXPECT_NE(plan.status, Status::kPlanned);
  EXPECT_GT(plan.iterations, 0u);
  EXPECT_LE(plan.iterations, 31u) << "the search ran past its budget";
  // planning_time is read on the same clock: from the first reading to the last.
  EXPECT_DOUBLE_EQ(plan.planning_time, 1e-3 * (readings - 1));
  EXPECT_GE(plan.planning_time, config.time_budget);
  EXPECT_LT(plan.planning_time, config.time_budget + 0.01);
}

TEST(LocalPlanner, MeasuresPlanningTimeOnTheSteadyClockByDefault) {
  LocalPlannerConfig config;
  config.time_budget = 0.03;
  config.max_iterations = 1000000;
  LocalPlanner planner(config);
  const LocalPlanner::Plan plan = planner.plan(Pose2D{-5.0, -3.0, 0.0}, {5.0, -3.0}, makeMap(wall(100.0, 100.0)));
  EXPECT_LT(plan.iterations, config.max_iterations);  // the wall-clock budget ended it
  EXPECT_GE(plan.planning_time, config.time_budget);
}

TEST(LocalPlanner, ReportsUnreachableOnAnEmptyMap) {
  LocalPlanner planner(reproducible());
  const LocalPlanner::Plan plan = planner.plan(Pose2D{0.0, 0.0, 0.0}, {5.0, 0.0}, LocalMap());
  EXPECT_EQ(plan.status, Status::kUnreachable);
  ASSERT_EQ(plan.path.size(), 1u);
}
