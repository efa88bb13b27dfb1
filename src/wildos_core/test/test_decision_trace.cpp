#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wildos_core/planning/decision_trace.h"

using namespace wildos;

namespace {

std::vector<Eigen::Vector2f> at(double x, double y) {
  return {Eigen::Vector2f(static_cast<float>(x), static_cast<float>(y))};
}

// A corridor: frontier A ahead (north), frontier B behind (south); the goal east.
PlanningGraph corridor(float score_a, float score_b) {
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 0.0f, false);
  g.addNode(1, {0.5, 15.5}, 0.0f, true, at(0.5, 16.5));
  g.addNode(2, {0.5, -14.5}, 0.0f, true, at(0.5, -15.5));
  g.addEdge(0, 1, 15.0f);
  g.addEdge(0, 2, 15.0f);
  g.setScores(1, std::vector<float>(16, score_a), 1.0f);
  g.setScores(2, std::vector<float>(16, score_b), 1.0f);
  return g;
}

DecisionRecord recordOf(const PlanResult& r, double stamp, const std::string& source,
                        const Eigen::Vector2d& goal) {
  DecisionRecord d;
  d.stamp = stamp;
  d.robot = r.path.empty() ? Eigen::Vector2d::Zero() : r.path.front();
  d.goal = goal;
  d.local_goal = r.local_goal;
  d.goal_source = source;
  d.status = toString(r.status);
  d.chosen = r.chosen;
  d.runner_up = r.runner_up;
  d.held_by_commitment = r.held_by_commitment;
  return d;
}

}  // namespace

TEST(DecisionTrace, RecordsTheChoiceItsTermsAndTheTurningPoints) {
  ScoredGraphPlanner planner;
  DecisionTrace trace;
  const Eigen::Vector2d robot(0.5, 0.5), goal(40.5, 0.5);
  const PlanResult first = planner.plan(corridor(0.6f, 0.5f), robot, goal);
  ASSERT_EQ(first.chosen_frontier, NodeId(1));
  DecisionRecord a = recordOf(first, 1.0, "g0", goal);
  trace.add(a);
  EXPECT_TRUE(a.first);
  EXPECT_FALSE(a.reversal);

  const nlohmann::json j = nlohmann::json::parse(toJsonLine(a));
  EXPECT_EQ(j["goal_source"], "g0");
  EXPECT_EQ(j["status"], "approximate solution");
  EXPECT_EQ(j["chosen"]["id"], 1);
  EXPECT_EQ(j["chosen"]["bin"], first.chosen->bin);
  EXPECT_NEAR(j["chosen"]["s"].get<double>(), 0.6, 1e-6);
  EXPECT_NEAR(j["chosen"]["z"].get<double>(), first.chosen->z, 1e-9);
  EXPECT_NEAR(j["chosen"]["d_safe"].get<double>(), first.chosen->safe_distance, 1e-9);
  EXPECT_NEAR(j["chosen"]["path_cost"].get<double>(), 15.0, 1e-6);
  EXPECT_NEAR(j["chosen"]["cost"].get<double>(), first.cost, 1e-6);
  ASSERT_TRUE(j["runner_up"].is_object());
  EXPECT_EQ(j["runner_up"]["id"], 2);
  EXPECT_EQ(j["first"], true);

  // B scores higher now: the planner turns round — a frontier switch and a reversal.
  const PlanResult second = planner.plan(corridor(0.3f, 0.9f), robot, goal);
  ASSERT_EQ(second.chosen_frontier, NodeId(2));
  DecisionRecord b = recordOf(second, 2.0, "g0", goal);
  trace.add(b);
  EXPECT_TRUE(b.frontier_switch);
  EXPECT_TRUE(b.reversal);
  EXPECT_FALSE(b.goal_switch);
  EXPECT_NE(b.why.find("frontier 1 -> 2"), std::string::npos) << b.why;
  EXPECT_EQ(trace.reversals(), 1u);

  // The goal estimate arrives: a goal switch with the caller's cause.
  const Eigen::Vector2d estimate(0.5, -30.5);
  DecisionRecord c = recordOf(planner.plan(corridor(0.3f, 0.9f), robot, estimate), 3.0,
                              "triangulation", estimate);
  c.goal_event = "goal estimate from triangulation on 4 inlier views";
  trace.add(c);
  EXPECT_TRUE(c.goal_switch);
  EXPECT_FALSE(c.reversal);
  EXPECT_EQ(c.why, c.goal_event);
  EXPECT_TRUE(c.turningPoint());
}

TEST(DecisionTrace, WritesNullForNonFiniteValues) {
  DecisionRecord r;
  r.goal_source = "g0";
  r.goal = Eigen::Vector2d(NAN, 1.0);
  r.planning_time_ms = INFINITY;
  const nlohmann::json j = nlohmann::json::parse(toJsonLine(r));
  EXPECT_TRUE(j["goal"][0].is_null());
  EXPECT_TRUE(j["planning_time_ms"].is_null());
  EXPECT_TRUE(j["chosen"].is_null());
}
