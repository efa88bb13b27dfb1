#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_core/planning/visual_cost_layer.h"
#include "wildos_core/synthetic/synthetic_scene.h"
#include "strip_graph.h"

using namespace wildos;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// z(s) of the paper with the parameter table's alpha = 20 and our epsilon = 1e-3,
// written out here so that the tests do not take it from the planner.
double zPaper(double s) { return 1.0 - 20.0 * std::log(s + 1e-3); }

std::vector<float> scoresWith(int bin, float s, float others = 0.1f) {
  std::vector<float> v(16, others);
  v[bin] = s;
  return v;
}

const FrontierEdge* edgeOf(const PlanResult& r, NodeId id) {
  for (const FrontierEdge& e : r.frontier_edges)
    if (e.id == id) return &e;
  return nullptr;
}

std::vector<Eigen::Vector2f> at(double x, double y) {
  return {Eigen::Vector2f(static_cast<float>(x), static_cast<float>(y))};
}

// Start S and two frontiers: A near, its points 29 m from the goal along a row;
// B farther, its point 30 sqrt(2) m from the goal along a diagonal. No explored
// space, so d~ is the exact grid distance. The goal lies beyond the grid's right
// border.
struct TwoFrontiers {
  PlanningGraph graph;
  Eigen::Vector2d robot{0.5, 0.5}, goal{40.5, 0.5};
  double local_a = 10.0, local_b = 30.0;
  double d_a = 29.0, d_b = 30.0 * std::sqrt(2.0);
  int bin_a = 0, bin_b = 14;  // (30, -29) from B: round(-1.96) = -2 = bin 14
  TwoFrontiers() {
    graph.addNode(0, {0.5, 0.5}, 0.0f, false);
    graph.addNode(1, {10.5, 0.5}, 0.0f, true, at(11.5, 0.5));
    graph.addNode(2, {10.5, 29.5}, 0.0f, true, at(10.5, 30.5));
    graph.addEdge(0, 1, static_cast<float>(local_a));
    graph.addEdge(0, 2, static_cast<float>(local_b));
  }
};

}  // namespace

TEST(ScoredGraphPlanner, AHighScoreOutweighsAShorterDistance) {
  TwoFrontiers t;
  t.graph.setScores(2, scoresWith(t.bin_b, 0.9f), 3.0f);  // A stays unscored: s_def
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);

  const double cost_a = t.local_a + zPaper(0.3) * t.d_a;  // 10 + 25.01 * 29   = 735.3
  const double cost_b = t.local_b + zPaper(0.9) * t.d_b;  // 30 + 3.085 * 42.4 = 160.9
  ASSERT_LT(t.d_a, t.d_b);
  ASSERT_LT(cost_b, cost_a);
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(2));
  EXPECT_NEAR(r.cost, cost_b, 1e-3);
  EXPECT_EQ(r.node_path, (std::vector<NodeId>{0, 2}));

  const FrontierEdge* a = edgeOf(r, 1);
  const FrontierEdge* b = edgeOf(r, 2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->bin, t.bin_a);
  EXPECT_EQ(b->bin, t.bin_b);
  EXPECT_DOUBLE_EQ(a->score, 0.3);
  EXPECT_NEAR(b->score, 0.9, 1e-6);
  EXPECT_NEAR(a->safe_distance, t.d_a, 1e-3);
  EXPECT_NEAR(b->safe_distance, t.d_b, 1e-3);
  EXPECT_NEAR(a->cost, cost_a - t.local_a, 1e-2);
  EXPECT_NEAR(b->cost, cost_b - t.local_b, 1e-2);
}

TEST(ScoredGraphPlanner, AModestScoreDoesNotOutweighAShorterDistance) {
  TwoFrontiers t;
  t.graph.setScores(2, scoresWith(t.bin_b, 0.35f), 3.0f);
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  const double cost_a = t.local_a + zPaper(0.3) * t.d_a;   // 735.3
  const double cost_b = t.local_b + zPaper(0.35) * t.d_b;  // 30 + 21.94 * 42.4 = 960.9
  ASSERT_LT(cost_a, cost_b);
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_NEAR(r.cost, cost_a, 1e-3);
  // The score of a bin that does not point at the goal is not used.
  t.graph.setScores(2, scoresWith(t.bin_b + 1, 1.0f, 0.35f), 3.0f);
  EXPECT_EQ(planner.plan(t.graph, t.robot, t.goal).chosen_frontier, NodeId(1));
}

TEST(ScoredGraphPlanner, VanillaGraphNavPicksTheFrontierNearestToTheGoalBySafeDistance) {
  // A wall of explored cells (x in [10, 11), y in [-30, 30)) hides the goal from
  // frontier A, which is the nearest in a straight line; B lies on the goal's side.
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 0.0f, false);
  g.addNode(1, {8.5, 0.5}, 0.0f, true, at(9.5, 0.5));
  g.addNode(2, {14.5, 19.5}, 0.0f, true, at(14.5, 20.5));
  g.addNode(3, {0.5, -39.5}, 0.0f, true, at(0.5, -40.5));
  for (int k = -30; k < 30; ++k) g.addNode(NodeId(100 + k), {10.5, k + 0.5}, 0.4f, false);
  for (NodeId f : {1, 2, 3}) g.addEdge(0, f, 10.0f);
  // Scores that favour A strongly: Vanilla GraphNav must ignore them.
  g.setScores(1, std::vector<float>(16, 1.0f), 1.0f);
  g.setScores(2, std::vector<float>(16, 0.0f), 1.0f);
  const Eigen::Vector2d robot(0.5, 0.5), goal(20.5, 0.5);

  ScoredGraphPlannerParams vanilla;
  vanilla.constant_z = 2.0;
  ScoredGraphPlanner planner(vanilla);
  const PlanResult r = planner.plan(g, robot, goal);

  CoarseGrid grid;
  grid.build(g);
  grid.computeDistances(goal);
  NodeId by_safe = 0, by_euclid = 0;
  double best_safe = kInf, best_euclid = kInf;
  for (NodeId f : {1, 2, 3}) {
    const NodeIndex i = *g.indexOf(f);
    const double d = grid.safeDistance(g, i);
    const double e = (g.node(i).frontier_points[0].cast<double>() - goal).norm();
    if (d < best_safe) best_safe = d, by_safe = f;
    if (e < best_euclid) best_euclid = e, by_euclid = f;
    ASSERT_NE(edgeOf(r, f), nullptr);
    EXPECT_DOUBLE_EQ(edgeOf(r, f)->z, 2.0);
    EXPECT_NEAR(edgeOf(r, f)->safe_distance, d, 1e-9);
  }
  ASSERT_EQ(by_euclid, NodeId(1));  // the premise: the straight line would pick A
  ASSERT_EQ(by_safe, NodeId(2));
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, by_safe);
  EXPECT_NEAR(r.cost, 10.0 + 2.0 * best_safe, 1e-6);

  // WildOS on the same graph follows the scores instead.
  ScoredGraphPlanner wildos;
  EXPECT_EQ(wildos.plan(g, robot, goal).chosen_frontier, NodeId(1));
}

TEST(ScoredGraphPlanner, ReachesTheGoalExactlyThroughANodeWithinTheGoalRadius) {
  PlanningGraph g;
  g.addNode(0, {0, 0}, 0.0f, false);
  g.addNode(1, {5, 0}, 0.0f, false);
  g.addNode(2, {10, 0}, 1.5f, false);  // free 1.5 m around it: the goal 2 m off joins
  g.addNode(3, {0, 5}, 0.0f, true, at(0, 6));
  g.addEdge(0, 1, 5.0f);
  g.addEdge(1, 2, 5.0f);
  g.addEdge(0, 3, 5.0f);
  g.setScores(3, std::vector<float>(16, 1.0f), 1.0f);
  ScoredGraphPlanner planner;
  const Eigen::Vector2d robot(-1, 0), goal(12, 0);
  const PlanResult r = planner.plan(g, robot, goal);
  ASSERT_EQ(r.status, PlanStatus::kExactSolution);
  EXPECT_FALSE(r.chosen_frontier.has_value());
  EXPECT_EQ(r.start_node, NodeId(0));
  EXPECT_EQ(r.node_path, (std::vector<NodeId>{0, 1, 2}));
  EXPECT_NEAR(r.cost, 5.0 + 5.0 + 2.0, 1e-9);
  ASSERT_EQ(r.path.size(), 5u);
  EXPECT_EQ(r.path.front(), robot);
  EXPECT_EQ(r.path.back(), goal);
  // The frontier was offered, at its own cost, and lost.
  ASSERT_NE(edgeOf(r, 3), nullptr);
  EXPECT_GT(5.0 + edgeOf(r, 3)->cost, r.cost);

  // A frontier node within the goal radius joins the goal exactly, even when
  // its frontier edge would be cheaper (a point next to the goal, z(1) < 1).
  PlanningGraph f;
  f.addNode(0, {0, 0}, 0.0f, false);
  f.addNode(1, {5, 0}, 2.0f, true, at(7.6, 0.1));
  f.addEdge(0, 1, 5.0f);
  f.setScores(1, std::vector<float>(16, 1.0f), 1.0f);
  const PlanResult near = planner.plan(f, {0, 0}, {7.5, 0.5});
  ASSERT_LT(edgeOf(near, 1)->cost, 2.55);
  EXPECT_EQ(near.status, PlanStatus::kExactSolution);
  EXPECT_NEAR(near.cost, 5.0 + std::hypot(2.5, 0.5), 1e-9);
}

TEST(ScoredGraphPlanner, ANodeJoinsTheGoalOnlyWhereItsFreeDiscReachesNearIt) {
  // The node stands 1.2 m from a wall (its free disc 1.2 m); the goal is 2.7 m away,
  // behind the wall. Joined directly, the robot would be sent at the wall; instead the
  // frontier leads round it.
  PlanningGraph g;
  g.addNode(0, {0, 0}, 3.0f, false);
  g.addNode(1, {0, 4.5}, 1.2f, false);
  g.addNode(2, {9, 3}, 1.0f, true, at(10, 3));
  g.addEdge(0, 1, 4.5f);
  g.addEdge(0, 2, 9.5f);
  const Eigen::Vector2d behind_wall(0, 7.2);
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(g, {0, 0}, behind_wall);
  EXPECT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(2));
  // With a free disc that reaches within 1 m of the goal (an object's centre beside
  // open ground), the node joins it.
  PlanningGraph open = g;
  open.addNode(3, {0.5, 4.5}, 1.8f, false);
  open.addEdge(0, 3, 4.6f);
  EXPECT_EQ(planner.plan(open, {0, 0}, {0.5, 7.2}).status, PlanStatus::kExactSolution);
  // +inf clearance: every node within goal_radius joins (the behaviour before).
  ScoredGraphPlannerParams any;
  any.goal_join_clearance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ScoredGraphPlanner(any).plan(g, {0, 0}, behind_wall).status, PlanStatus::kExactSolution);
}

TEST(ScoredGraphPlanner, KeepsExploringTowardAGoalInsideExploredSpace) {
  // The goal lies in S's explored disc but beyond goal_radius of every node (an
  // object seen from afar): the frontiers still get a finite d~.
  PlanningGraph g;
  g.addNode(0, {0, 0}, 5.0f, false);
  g.addNode(1, {-6, 0}, 1.0f, true, at(-7, 0));
  g.addEdge(0, 1, 6.0f);
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(g, {0, 0}, {3.5, 0.2});
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_TRUE(std::isfinite(r.cost));
  EXPECT_GE(edgeOf(r, 1)->safe_distance, 10.5);
}

TEST(ScoredGraphPlanner, IsExhaustedWhenNoFrontierRemainsAndTheGoalIsNotNearTheGraph) {
  PlanningGraph g;
  g.addNode(0, {0, 0}, 2.0f, false);
  g.addNode(1, {4, 0}, 2.0f, false);
  g.addEdge(0, 1, 4.0f);
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(g, {0.2, 0.1}, {100, 0});
  EXPECT_EQ(r.status, PlanStatus::kExhausted);
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.node_path.empty());
  EXPECT_EQ(r.local_goal, Eigen::Vector2d(0.2, 0.1));

  // The goal near a node the robot cannot reach: not exhausted, no solution.
  g.addNode(2, {100, 1}, 2.0f, false);
  EXPECT_EQ(planner.plan(g, {0.2, 0.1}, {100, 0}).status, PlanStatus::kNoSolution);
}

TEST(ScoredGraphPlanner, FindsNoSolutionWhenEveryFrontierIsBlacklisted) {
  TwoFrontiers t;
  ScoredGraphPlannerParams params;
  params.blacklist = {1, 2};
  ScoredGraphPlanner planner(params);
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(r.status, PlanStatus::kNoSolution);
  EXPECT_TRUE(r.path.empty());
  ASSERT_EQ(r.frontier_edges.size(), 2u);
  for (const FrontierEdge& e : r.frontier_edges) {
    EXPECT_TRUE(e.blacklisted);
    EXPECT_TRUE(std::isinf(e.cost));
    EXPECT_TRUE(std::isfinite(e.safe_distance));  // still shown
  }
}

TEST(ScoredGraphPlanner, NeverChoosesABlacklistedNode) {
  TwoFrontiers t;
  t.graph.setScores(2, scoresWith(t.bin_b, 0.9f), 3.0f);
  ScoredGraphPlanner planner;
  ASSERT_EQ(planner.plan(t.graph, t.robot, t.goal).chosen_frontier, NodeId(2));
  planner.setBlacklist({2});
  EXPECT_TRUE(planner.isBlacklisted(2));
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_TRUE(edgeOf(r, 2)->blacklisted);

  // A blacklisted node near the goal does not join it either.
  PlanningGraph g;
  g.addNode(0, {0, 0}, 0.0f, false);
  g.addNode(1, {5, 0}, 0.0f, false);
  g.addEdge(0, 1, 5.0f);
  ScoredGraphPlannerParams params;
  params.blacklist = {1};
  ScoredGraphPlanner strict(params);
  EXPECT_EQ(strict.plan(g, {0, 0}, {6, 0}).status, PlanStatus::kNoSolution);
  EXPECT_EQ(ScoredGraphPlanner().plan(g, {0, 0}, {6, 0}).status, PlanStatus::kExactSolution);
}

TEST(ScoredGraphPlanner, IgnoresFrontiersInAnotherComponent) {
  PlanningGraph g;
  g.addNode(0, {0, 0}, 0.0f, false);
  g.addNode(1, {5, 0}, 0.0f, true, at(5, -1));
  g.addEdge(0, 1, 5.0f);
  // The other component: closer to the goal and well scored.
  g.addNode(10, {6, 8}, 0.0f, false);
  g.addNode(11, {18, 8}, 0.0f, true, at(19, 8));
  g.addEdge(10, 11, 12.0f);
  g.setScores(11, std::vector<float>(16, 1.0f), 1.0f);
  ScoredGraphPlanner planner;
  const Eigen::Vector2d robot(0.5, 0.0), goal(30, 8);
  const PlanResult r = planner.plan(g, robot, goal);
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_LT(edgeOf(r, 11)->cost, edgeOf(r, 1)->cost);  // cheaper, but out of reach
  // Without a frontier of its own, the robot's component has no solution.
  PlanningGraph lonely;
  lonely.addNode(0, {0, 0}, 0.0f, false);
  lonely.addNode(11, {18, 8}, 0.0f, true, at(19, 8));
  EXPECT_EQ(planner.plan(lonely, robot, goal).status, PlanStatus::kNoSolution);
}

TEST(ScoredGraphPlanner, RejectsAGoalThatIsNotFinite) {
  TwoFrontiers t;
  ScoredGraphPlanner planner;
  EXPECT_EQ(planner.plan(t.graph, t.robot, {std::nan(""), 0.0}).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(planner.plan(t.graph, t.robot, {0.0, kInf}).status, PlanStatus::kInvalidGoal);
}

TEST(ScoredGraphPlanner, HasNoStartWhenTheRobotIsFarFromEveryNode) {
  TwoFrontiers t;
  ScoredGraphPlanner planner;
  EXPECT_EQ(planner.plan(t.graph, {-5.0, 30.0}, t.goal).status, PlanStatus::kNoStart);
  EXPECT_EQ(planner.plan(t.graph, {std::nan(""), 0.0}, t.goal).status, PlanStatus::kNoStart);
  EXPECT_EQ(planner.plan(PlanningGraph(), {0, 0}, t.goal).status, PlanStatus::kNoStart);
  const PlanResult near = planner.plan(t.graph, {0.5, 9.0}, t.goal);  // 8.5 m from S
  EXPECT_EQ(near.start_node, NodeId(0));
  EXPECT_NE(near.status, PlanStatus::kNoStart);
}

TEST(ScoredGraphPlanner, ReportsTheGoalReachedWithinDReach) {
  TwoFrontiers t;
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(t.graph, t.goal + Eigen::Vector2d(0.3, 0.3), t.goal);
  EXPECT_EQ(r.status, PlanStatus::kGoalReached);
  EXPECT_EQ(r.local_goal, t.goal);
  EXPECT_NE(planner.plan(t.graph, t.goal + Eigen::Vector2d(0.4, 0.4), t.goal).status,
            PlanStatus::kGoalReached);
}

TEST(ScoredGraphPlanner, PutsTheLocalGoalDLocalAlongThePathThatEndsAtTheFrontier) {
  PlanningGraph g;
  g.addNode(0, {0, 0}, 0.0f, false);
  g.addNode(1, {2, 0}, 0.0f, false);
  g.addNode(2, {2, 10}, 0.0f, true, {Eigen::Vector2f(2, 11), Eigen::Vector2f(4, 11)});
  g.addEdge(0, 1, 2.0f);
  g.addEdge(1, 2, 10.0f);
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(g, {-1, 0}, {3, 40});
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  const std::vector<Eigen::Vector2d> expected = {{-1, 0}, {0, 0}, {2, 0}, {2, 10}, {3, 11}};
  ASSERT_EQ(r.path.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_TRUE(r.path[k].isApprox(expected[k]));
  // 1 m to S, 2 m to the next node, then 2 m up.
  EXPECT_TRUE(r.local_goal.isApprox(Eigen::Vector2d(2, 2))) << r.local_goal.transpose();

  ScoredGraphPlannerParams far;
  far.d_local = 100.0;
  EXPECT_TRUE(ScoredGraphPlanner(far)
                  .plan(g, {-1, 0}, {3, 40})
                  .local_goal.isApprox(Eigen::Vector2d(3, 11)));
}

TEST(ScoredGraphPlanner, PointAlongPathWalksTheSegments) {
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {3, 0}, {3, 0}, {3, 4}};
  EXPECT_TRUE(pointAlongPath(path, 0.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(pointAlongPath(path, -1.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(pointAlongPath(path, 1.5).isApprox(Eigen::Vector2d(1.5, 0)));
  EXPECT_TRUE(pointAlongPath(path, 5.0).isApprox(Eigen::Vector2d(3, 2)));
  EXPECT_TRUE(pointAlongPath(path, 50.0).isApprox(Eigen::Vector2d(3, 4)));
  EXPECT_TRUE(pointAlongPath({{1, 1}}, 2.0).isApprox(Eigen::Vector2d(1, 1)));
}

TEST(ScoredGraphPlanner, TheCarrotDoesNotFallBackOntoTheRobot) {
  // The start node 2.5 m behind the robot, the path then passes the robot: walking
  // 5 m from the robot would end on the robot itself.
  const std::vector<Eigen::Vector2d> back = {{0, 0}, {-2.5, 0}, {8, 0}};
  EXPECT_TRUE(pointAlongPath(back, 5.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(carrotAlongPath(back, 5.0).isApprox(Eigen::Vector2d(5, 0)));
  // The start node ahead: the way to it is the way ahead.
  const std::vector<Eigen::Vector2d> ahead = {{0, 0}, {2, 0}, {2, 10}};
  EXPECT_TRUE(carrotAlongPath(ahead, 5.0).isApprox(Eigen::Vector2d(2, 3)));
  // A path round a fence that comes back 1 m beside the robot 30 m later keeps its way.
  const std::vector<Eigen::Vector2d> round = {{0, 0}, {-2, -1}, {15, -1}, {15, 1}, {0, 1}, {-5, 1}};
  // (1 m off the path: 4 m on from the nearest point, so within 5 m of the robot.)
  EXPECT_TRUE(carrotAlongPath(round, 5.0).isApprox(Eigen::Vector2d(4, -1)));
  // Short paths.
  EXPECT_TRUE(carrotAlongPath({{0, 0}, {3, 0}}, 5.0).isApprox(Eigen::Vector2d(3, 0)));
}

TEST(ScoredGraphPlanner, UnscoredAndNaNScoresUseTheDefaultScore) {
  TwoFrontiers t;
  std::vector<float> s(16, std::numeric_limits<float>::quiet_NaN());
  EXPECT_THROW(t.graph.setScores(2, s, 1.0f), std::invalid_argument);  // refused: node 2 stays unscored
  ScoredGraphPlanner planner;
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  EXPECT_DOUBLE_EQ(edgeOf(r, 1)->score, 0.3);
  EXPECT_DOUBLE_EQ(edgeOf(r, 2)->score, 0.3);
  EXPECT_NEAR(edgeOf(r, 1)->z, zPaper(0.3), 1e-9);
}

TEST(ScoredGraphPlanner, AZeroScoreIsALastResortUnlessEpsilonIsZero) {
  TwoFrontiers t;
  t.graph.setScores(1, std::vector<float>(16, 0.0f), 1.0f);
  ScoredGraphPlannerParams params;
  params.blacklist = {2};
  ScoredGraphPlanner planner(params);
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_NEAR(edgeOf(r, 1)->z, zPaper(0.0), 1e-9);  // 1 + 20 ln 1000 = 139.2

  params.epsilon = 0.0;  // the authors' z: a zero score is an infinite cost
  ScoredGraphPlanner authors(params);
  const PlanResult a = authors.plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(a.status, PlanStatus::kNoSolution);
  EXPECT_TRUE(std::isinf(edgeOf(a, 1)->z));
  EXPECT_TRUE(std::isinf(edgeOf(a, 1)->cost));
}

// The plain statement of the search: the auxiliary costs from their definition,
// and an O(V^2) Dijkstra without a heap over the graph plus the goal node.
TEST(ScoredGraphPlanner, AScoreHorizonKeepsASmallScoreDifferenceFromOutweighingTheWay) {
  TwoFrontiers t;
  t.graph.setScores(1, scoresWith(t.bin_a, 0.8f), 3.0f);
  t.graph.setScores(2, scoresWith(t.bin_b, 0.95f), 3.0f);
  // Algorithm 9: z d~ over the whole way; B's better score wins over 13 m more way.
  ScoredGraphPlanner paper;
  const double paper_a = t.local_a + zPaper(0.8) * t.d_a;    // 10 + 5.46 * 29  = 168.3
  const double paper_b = t.local_b + zPaper(0.95) * t.d_b;   // 30 + 2.03 * 42.4 = 116.2
  ASSERT_LT(paper_b, paper_a);
  EXPECT_EQ(paper.plan(t.graph, t.robot, t.goal).chosen_frontier, NodeId(2));
  // H = 5 m: the scores weigh the first 5 m only, and the shorter way wins.
  ScoredGraphPlannerParams params;
  params.score_horizon = 5.0;
  ScoredGraphPlanner bounded(params);
  const double cost_a = t.local_a + t.d_a + (zPaper(0.8) - 1.0) * 5.0;    // 61.3
  const double cost_b = t.local_b + t.d_b + (zPaper(0.95) - 1.0) * 5.0;   // 77.6
  const PlanResult r = bounded.plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(r.chosen_frontier, NodeId(1));
  EXPECT_NEAR(r.cost, cost_a, 1e-2);
  const FrontierEdge* b = edgeOf(r, 2);
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->cost, cost_b - t.local_b, 1e-2);
  // d~ shorter than H: z d~ as in the paper.
  params.score_horizon = 1000.0;
  EXPECT_NEAR(ScoredGraphPlanner(params).plan(t.graph, t.robot, t.goal).cost, paper_b, 1e-2);
  // w = 2: the way weighs as in Vanilla GraphNav (z = 2), the scores add to it.
  params.score_horizon = 5.0;
  params.distance_weight = 2.0;
  const PlanResult w2 = ScoredGraphPlanner(params).plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(w2.chosen_frontier, NodeId(1));
  EXPECT_NEAR(w2.cost, t.local_a + 2.0 * t.d_a + (zPaper(0.8) - 1.0) * 5.0, 1e-2);
  // Perfect scores (z = 1): exactly Vanilla GraphNav's costs.
  t.graph.setScores(1, std::vector<float>(16, 1.0f), 3.0f);
  t.graph.setScores(2, std::vector<float>(16, 1.0f), 3.0f);
  params.epsilon = 0.0;
  ScoredGraphPlannerParams vanilla;
  vanilla.constant_z = 2.0;
  EXPECT_NEAR(ScoredGraphPlanner(params).plan(t.graph, t.robot, t.goal).cost,
              ScoredGraphPlanner(vanilla).plan(t.graph, t.robot, t.goal).cost, 1e-6);
}

TEST(ScoredGraphPlanner, ABinLookaheadScoresTheWayRoundABarrierNotTheStraightHeading) {
  // A wall of explored cells x in [0, 1), y in [-20, 7) between the frontier F and
  // the goal east of it: d~ leaves F northward, to the wall's top end.
  PlanningGraph g;
  for (int k = -20; k <= 6; ++k) g.addNode(NodeId(k + 20), {0.5, k + 0.5}, 0.4f, false);
  const Eigen::Vector2d f(-5.5, 0.5), goal(6.5, 0.5);
  g.addNode(100, f, 0.0f, true, at(f.x(), f.y()));
  // Open ground every way but east, where the wall is: bin 0 is low.
  g.setScores(100, scoresWith(0, 0.05f, 0.9f), 1.0f);
  ScoredGraphPlanner straight;
  const PlanResult paper = straight.plan(g, f, goal);
  const FrontierEdge* e = edgeOf(paper, 100);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->bin, 0);
  EXPECT_NEAR(e->score, 0.05, 1e-6);
  ScoredGraphPlannerParams params;
  params.bin_lookahead = 4.0;
  ScoredGraphPlanner along(params);
  const PlanResult r = along.plan(g, f, goal);
  e = edgeOf(r, 100);
  ASSERT_TRUE(e);
  EXPECT_GE(e->bin, 1);  // north-east to north-west: toward the wall's end
  EXPECT_LE(e->bin, 6);
  EXPECT_NEAR(e->score, 0.9, 1e-6);
  EXPECT_EQ(r.chosen_frontier, NodeId(100));
}

// The planner takes d~ and the route point of every frontier in one pass of the grid
// (CoarseGrid::way). Its auxiliary edges, and so its choice, must be exactly those of
// the separate safeDistance / routePoint calls it made before, on graphs of the soak's
// kind, for goals inside and outside the grid, with and without a bin lookahead.
TEST(ScoredGraphPlanner, ItsFrontierEdgesAreExactlyTheGridsSafeDistanceAndRouteOnStripGraphs) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int edges = 0, finite = 0, bent = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const double length = 40.0 + 160.0 * unit(rng);
    PlanningGraph g = stripGraph(stripLayout(length, 100u + trial));
    scoreStrip(g, 200u + trial);
    ScoredGraphPlannerParams params;
    params.bin_lookahead = trial % 3 == 0 ? 0.0 : 10.0;
    params.score_horizon = 10.0;
    params.distance_weight = 2.0;
    params.start_radius = 2.0;
    params.exhaustive = true;  // an edge for every frontier (test_scored_graph_planner_lazy: the lazy ones)
    // Ahead beyond the strip, beside it, or inside it.
    const Eigen::Vector2d goal = trial % 4 == 0 ? Eigen::Vector2d(length * unit(rng), 40.0 * unit(rng) - 20.0)
                                                : Eigen::Vector2d(length + 300.0 * unit(rng), 200.0 * unit(rng) - 100.0);
    ScoredGraphPlanner planner(params);
    const PlanResult r = planner.plan(g, Eigen::Vector2d(length - 2.0, 0.0), goal);
    ASSERT_EQ(r.frontier_edges.size(), g.numFrontierNodes());
    const CoarseGrid& grid = planner.coarseGrid();
    ASSERT_TRUE(grid.hasDistances());
    for (const FrontierEdge& e : r.frontier_edges) {
      const NodeIndex i = *g.indexOf(e.id);
      const PlanningNode& v = g.node(i);
      Eigen::Vector2d heading = goal - v.position;
      if (params.bin_lookahead > 0.0 && !v.frontier_points.empty())
        if (const auto along = grid.routePoint(v.frontier_points, params.bin_lookahead))
          if ((*along - v.position).norm() > 1e-6) heading = *along - v.position;
      const int bin = g.headingBin(heading);
      bent += bin != g.headingBin(goal - v.position);
      const double d = grid.safeDistance(g, i);
      EXPECT_EQ(e.bin, bin) << "trial " << trial << " node " << e.id;
      EXPECT_EQ(e.safe_distance, d) << "trial " << trial << " node " << e.id;
      const float* s = g.scores(i);
      const double score = s ? std::clamp(double(s[bin]), 0.0, 1.0) : params.s_def;
      EXPECT_EQ(e.score, score);
      const double z = 1.0 - params.alpha * std::log(score + params.epsilon);
      if (std::isfinite(d)) {
        EXPECT_DOUBLE_EQ(e.cost, 2.0 * d + (z - 1.0) * std::min(d, 10.0));
        ++finite;
      }
      ++edges;
    }
    EXPECT_TRUE(r.status == PlanStatus::kApproximateSolution || r.status == PlanStatus::kExactSolution)
        << toString(r.status);
  }
  EXPECT_GT(edges, 1000);
  EXPECT_GT(finite, 1000);
  EXPECT_GT(bent, 20);  // the route point mattered for some bins
}

TEST(ScoredGraphPlanner, AgreesWithANaiveDijkstraOnRandomGraphs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int exact = 0, approximate = 0, none = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 20 + static_cast<int>(unit(rng) * 80);
    PlanningGraph g;
    std::vector<Eigen::Vector2d> pos;
    for (int i = 0; i < n; ++i) {
      pos.emplace_back(60.0 * unit(rng) - 30.0, 60.0 * unit(rng) - 30.0);
      std::vector<Eigen::Vector2f> points;
      const bool frontier = unit(rng) < 0.3;
      if (frontier)
        for (int k = 0, m = 1 + int(unit(rng) * 4); k < m; ++k)
          points.push_back(
              (pos.back() + Eigen::Vector2d(4 * unit(rng) - 2, 4 * unit(rng) - 2)).cast<float>());
      g.addNode(NodeId(1000 + 7 * i), pos.back(), static_cast<float>(4.0 * unit(rng)), frontier,
                points);
      if (frontier && unit(rng) < 0.6) {
        std::vector<float> s(16);
        for (float& v : s) v = static_cast<float>(unit(rng));
        g.setScores(NodeId(1000 + 7 * i), s, 5.0f);
      }
    }
    std::vector<std::vector<double>> w(n, std::vector<double>(n, kInf));
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if ((pos[i] - pos[j]).norm() < 9.0 && unit(rng) < 0.5) {
          const float c = static_cast<float>((pos[i] - pos[j]).norm() * (1.0 + unit(rng)));
          g.addEdge(NodeId(1000 + 7 * i), NodeId(1000 + 7 * j), c);
          w[i][j] = w[j][i] = std::min(w[i][j], double(c));
        }
      }
    }
    ScoredGraphPlannerParams params;
    for (int i = 0; i < n; ++i)
      if (unit(rng) < 0.05) params.blacklist.push_back(NodeId(1000 + 7 * i));
    const std::set<NodeId> black(params.blacklist.begin(), params.blacklist.end());
    const Eigen::Vector2d goal(120.0 * unit(rng) - 60.0, 120.0 * unit(rng) - 60.0);
    const int robot_node = static_cast<int>(unit(rng) * n);
    const Eigen::Vector2d robot = pos[robot_node] + Eigen::Vector2d(0.1, -0.1);

    // Auxiliary costs from their definition.
    CoarseGrid grid;
    grid.build(g);
    grid.computeDistances(goal);
    std::vector<double> aux(n, kInf);
    std::vector<bool> aux_exact(n, false);
    for (int i = 0; i < n; ++i) {
      const PlanningNode& v = g.node(i);
      if (black.count(v.id)) continue;
      const double d = (v.position - goal).norm();
      if (d <= params.goal_radius && d <= v.explored_radius + params.goal_join_clearance) {
        aux[i] = (v.position - goal).norm();
        aux_exact[i] = true;
      } else if (v.is_frontier) {
        const int bin = PlanningGraph::headingBin(goal - v.position, 16);
        const double s = g.hasScores(i) ? g.scores(i)[bin] : 0.3;
        aux[i] = zPaper(s) * grid.safeDistance(g, i);
      }
    }
    // Start: the nearest node, by brute force.
    int start = 0;
    for (int i = 1; i < n; ++i)
      if ((pos[i] - robot).norm() < (pos[start] - robot).norm()) start = i;
    std::vector<double> dist(n, kInf);
    std::vector<bool> done(n, false);
    dist[start] = 0.0;
    for (int round = 0; round < n; ++round) {
      int u = -1;
      for (int i = 0; i < n; ++i)
        if (!done[i] && (u < 0 || dist[i] < dist[u])) u = i;
      if (u < 0 || std::isinf(dist[u])) break;
      done[u] = true;
      for (int v = 0; v < n; ++v) dist[v] = std::min(dist[v], dist[u] + w[u][v]);
    }
    double best = kInf;
    for (int i = 0; i < n; ++i) best = std::min(best, dist[i] + aux[i]);

    ScoredGraphPlanner planner(params);
    const PlanResult r = planner.plan(g, robot, goal);
    if (std::isinf(best)) {
      bool near_goal = false;
      for (int i = 0; i < n; ++i) near_goal |= (pos[i] - goal).norm() <= params.goal_radius;
      const PlanStatus expected = g.numFrontierNodes() == 0 && !near_goal ? PlanStatus::kExhausted
                                                                          : PlanStatus::kNoSolution;
      EXPECT_EQ(r.status, expected) << "trial " << trial;
      ++none;
      continue;
    }
    ASSERT_TRUE(r.status == PlanStatus::kExactSolution ||
                r.status == PlanStatus::kApproximateSolution)
        << "trial " << trial << " " << toString(r.status);
    EXPECT_NEAR(r.cost, best, 1e-6 * (1.0 + best)) << "trial " << trial;
    // The path is a walk along graph edges whose cost adds up to the total.
    ASSERT_FALSE(r.node_path.empty());
    EXPECT_EQ(r.node_path.front(), g.node(start).id);
    double walked = 0.0;
    for (size_t k = 1; k < r.node_path.size(); ++k) {
      const int a = (r.node_path[k - 1] - 1000) / 7, b = (r.node_path[k] - 1000) / 7;
      ASSERT_TRUE(std::isfinite(w[a][b])) << "trial " << trial;
      walked += w[a][b];
    }
    const int exit = (r.node_path.back() - 1000) / 7;
    EXPECT_NEAR(walked + aux[exit], best, 1e-6 * (1.0 + best)) << "trial " << trial;
    EXPECT_EQ(r.status == PlanStatus::kExactSolution, bool(aux_exact[exit]));
    EXPECT_EQ(r.chosen_frontier.has_value(), !aux_exact[exit]);
    (aux_exact[exit] ? exact : approximate)++;
  }
  // Every outcome was exercised.
  EXPECT_GT(exact, 5);
  EXPECT_GT(approximate, 50);
  EXPECT_GT(none, 2);
}

namespace {

// Two frontiers symmetric about the goal's row, A two hops away (20 m) and B one
// hop (10 m), so that their scores alone decide and A is not settled when the
// search has found B.
struct Fork {
  PlanningGraph graph;
  Eigen::Vector2d robot{0.5, 0.5}, goal{40.5, 0.5};
  int bin_a = 15, bin_b = 1;  // (40, -10) and (40, 10): round(-0.62) and round(0.62)
  explicit Fork(float second_hop_to_a = 10.0f) {
    graph.addNode(0, {0.5, 0.5}, 0.0f, false);
    graph.addNode(5, {0.5, 5.5}, 0.0f, false);
    graph.addNode(1, {0.5, 10.5}, 0.0f, true, at(0.5, 11.5));
    graph.addNode(2, {0.5, -9.5}, 0.0f, true, at(0.5, -10.5));
    graph.addEdge(0, 5, 10.0f);
    graph.addEdge(5, 1, second_hop_to_a);
    graph.addEdge(0, 2, 10.0f);
  }
  void score(float a, float b) {
    graph.setScores(1, scoresWith(bin_a, a), 1.0f);
    graph.setScores(2, scoresWith(bin_b, b), 1.0f);
  }
};

// The Fork once A has been explored: A is no longer a frontier, B still is.
PlanningGraph exploredFork() {
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 0.0f, false);
  g.addNode(5, {0.5, 5.5}, 0.0f, false);
  g.addNode(1, {0.5, 10.5}, 0.0f, false);
  g.addNode(2, {0.5, -9.5}, 0.0f, true, at(0.5, -10.5));
  g.addEdge(0, 5, 10.0f);
  g.addEdge(5, 1, 10.0f);
  g.addEdge(0, 2, 10.0f);
  return g;
}

}  // namespace

TEST(ScoredGraphPlanner, CommitmentKeepsThePreviousFrontierWhileItCostsLittleMore) {
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.cost_ratio = 1.2;
  ScoredGraphPlanner committed(params);
  ScoredGraphPlanner free_planner;
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(committed.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  ASSERT_EQ(free_planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  EXPECT_EQ(committed.commitment().held(), NodeId(1));

  // B becomes slightly better: within 1.2 of A's cost.
  f.score(0.5f, 0.53f);
  const PlanResult first = free_planner.plan(f.graph, f.robot, f.goal);
  ASSERT_EQ(first.chosen_frontier, NodeId(2));
  const double cost_a = 20.0 + edgeOf(first, 1)->cost, cost_b = first.cost;
  ASSERT_GT(cost_a, cost_b);
  ASSERT_LE(cost_a, 1.2 * cost_b);
  const PlanResult held = committed.plan(f.graph, f.robot, f.goal);
  EXPECT_EQ(held.chosen_frontier, NodeId(1));
  EXPECT_TRUE(held.held_by_commitment);
  EXPECT_NEAR(held.cost, cost_a, 1e-6);
  EXPECT_EQ(held.node_path, (std::vector<NodeId>{0, 5, 1}));

  // B becomes much better: the commitment lets go.
  f.score(0.5f, 0.95f);
  const PlanResult switched = committed.plan(f.graph, f.robot, f.goal);
  EXPECT_EQ(switched.chosen_frontier, NodeId(2));
  EXPECT_FALSE(switched.held_by_commitment);
  EXPECT_EQ(committed.commitment().held(), NodeId(2));

  // The same when A is as near as B, so that the search has settled it already.
  ScoredGraphPlanner near_planner(params);
  Fork near(0.0f);
  near.score(0.9f, 0.5f);
  ASSERT_EQ(near_planner.plan(near.graph, near.robot, near.goal).chosen_frontier, NodeId(1));
  near.score(0.5f, 0.95f);
  EXPECT_EQ(near_planner.plan(near.graph, near.robot, near.goal).chosen_frontier, NodeId(2));
}

TEST(ScoredGraphPlanner, CommitmentLetsGoOfAFrontierThatIsGoneOrBlacklisted) {
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  ScoredGraphPlanner planner(params);
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  f.score(0.5f, 0.53f);
  planner.setBlacklist({1});
  EXPECT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(2));

  // A node that is no longer a frontier is not held either.
  ScoredGraphPlanner again(params);
  f.score(0.9f, 0.5f);
  ASSERT_EQ(again.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  PlanningGraph explored = exploredFork();
  EXPECT_EQ(again.plan(explored, f.robot, f.goal).chosen_frontier, NodeId(2));

  // A way to the goal itself always wins over a held frontier, even one that
  // costs less than cost_ratio times as much: exploration is over.
  ScoredGraphPlanner exact(params);
  ASSERT_EQ(exact.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  const Eigen::Vector2d near_goal(0.5, 14.5);  // 4 m from A, 3 m from A's point
  f.graph.setScores(1, std::vector<float>(16, 1.0f), 1.0f);
  f.graph.addNode(9, {2.5, 14.5}, 1.5f, false);
  f.graph.addEdge(5, 9, 9.0f);
  const double via_9 = 10.0 + 9.0 + 2.0;
  const double via_a = 20.0 + zPaper(1.0) * 3.0;
  ASSERT_LT(via_9, via_a);
  ASSERT_LE(via_a, 1.2 * via_9);
  const PlanResult r = exact.plan(f.graph, f.robot, near_goal);
  EXPECT_EQ(r.status, PlanStatus::kExactSolution);
  EXPECT_NEAR(r.cost, via_9, 1e-6);
  EXPECT_NEAR(20.0 + edgeOf(r, 1)->cost, via_a, 1e-4);
  EXPECT_FALSE(r.held_by_commitment);
}

TEST(ScoredGraphPlanner, CommitmentPassesToTheFrontierThatCarriesOnTheHeldOne) {
  // A is explored (no longer a frontier) and a new frontier node A' appears 4 m beyond
  // it; B is slightly better than A'. With a radius, A' inherits the commitment.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  ScoredGraphPlanner planner(params);
  ScoredGraphPlanner literal([] {
    ScoredGraphPlannerParams p;
    p.commitment.enabled = true;  // radius 0: only the held node itself
    return p;
  }());
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  ASSERT_EQ(literal.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  PlanningGraph explored = exploredFork();
  explored.addNode(3, {0.5, 14.5}, 0.0f, true, at(0.5, 15.5));
  explored.addEdge(1, 3, 4.0f);
  explored.setScores(3, std::vector<float>(16, 0.5f), 1.0f);
  explored.setScores(2, std::vector<float>(16, 0.51f), 1.0f);
  const PlanResult carried = planner.plan(explored, f.robot, f.goal);
  EXPECT_EQ(carried.chosen_frontier, NodeId(3));
  EXPECT_TRUE(carried.held_by_commitment);
  EXPECT_EQ(planner.commitment().held(), NodeId(3));
  ASSERT_TRUE(carried.runner_up);
  EXPECT_EQ(carried.runner_up->id, NodeId(2));
  EXPECT_LT(carried.runner_up->cost, carried.cost);
  EXPECT_EQ(literal.plan(explored, f.robot, f.goal).chosen_frontier, NodeId(2));
}

TEST(ScoredGraphPlanner, CommitmentPassesToANeighbourWhenTheHeldFrontierGetsDear) {
  // A stays a frontier but its score drops (its d~ or score jumped as the map changed
  // under it); A', 4 m beyond it, carries the frontier on and costs a little more than B.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  ScoredGraphPlanner planner(params);
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  f.graph.addNode(3, {0.5, 14.5}, 0.0f, true, at(0.5, 15.5));
  f.graph.addEdge(1, 3, 4.0f);
  f.graph.setScores(1, std::vector<float>(16, 0.05f), 1.0f);
  f.graph.setScores(3, std::vector<float>(16, 0.5f), 1.0f);
  f.graph.setScores(2, std::vector<float>(16, 0.51f), 1.0f);
  const PlanResult r = planner.plan(f.graph, f.robot, f.goal);
  EXPECT_EQ(r.chosen_frontier, NodeId(3));
  EXPECT_TRUE(r.held_by_commitment);
  ASSERT_TRUE(r.runner_up);
  EXPECT_EQ(r.runner_up->id, NodeId(2));
}

TEST(ScoredGraphPlanner, CommitmentHoldsTheHeldNodeAgainstANeighbourOnTheRobotsOtherSide) {
  // Two frontier nodes 9 m apart (one frontier, within the radius), the robot between
  // them: A 7 m west, B 2 m east, the goal far north. A is held; B becomes a little
  // cheaper. Taking B turns the robot round; A is kept until it is within d_local.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.cost_ratio = 1.2;
  params.d_local = 5.0;
  auto graph = [](float s_a, float s_b, double a_x) {
    PlanningGraph g;
    g.addNode(0, {0.5, 0.5}, 0.0f, false);
    g.addNode(1, {a_x, 0.5}, 0.0f, true, at(a_x, 1.5));
    g.addNode(2, {2.5, 0.5}, 0.0f, true, at(2.5, 1.5));
    g.addEdge(0, 1, static_cast<float>(0.5 - a_x));
    g.addEdge(0, 2, 2.0f);
    g.setScores(1, std::vector<float>(16, s_a), 1.0f);
    g.setScores(2, std::vector<float>(16, s_b), 1.0f);
    return g;
  };
  const Eigen::Vector2d robot(0.5, 0.5), goal(0.5, 60.5);
  ScoredGraphPlanner planner(params);
  ASSERT_EQ(planner.plan(graph(0.9f, 0.5f, -6.5), robot, goal).chosen_frontier, NodeId(1));
  // B a little better than A: A is kept, and the robot goes on west.
  ScoredGraphPlanner free_planner;
  const PlanningGraph close_call = graph(0.5f, 0.52f, -6.5);
  const PlanResult best = free_planner.plan(close_call, robot, goal);
  ASSERT_EQ(best.chosen_frontier, NodeId(2));
  ASSERT_LE(7.0 + edgeOf(best, 1)->cost, 1.2 * best.cost);
  const PlanResult held = planner.plan(close_call, robot, goal);
  EXPECT_EQ(held.chosen_frontier, NodeId(1));
  EXPECT_TRUE(held.held_by_commitment);
  EXPECT_LT(held.local_goal.x(), robot.x());
  // B much better: the commitment lets go.
  EXPECT_EQ(planner.plan(graph(0.5f, 0.95f, -6.5), robot, goal).chosen_frontier, NodeId(2));
}

TEST(ScoredGraphPlanner, WithinDLocalTheHeldNodeHoldsAgainstANeighbourBehindTheRobotOnly) {
  // A start among a few nodes, all within d_local: A 4 m west is held, B 2 m east becomes
  // a little cheaper. Taking B turns the robot round (fence_gate traded A and B five times
  // in 1.4 s), so A holds; a neighbour C beyond A, on the robot's side of it, carries the
  // frontier on; at A itself (within d_reach) the hold ends.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.cost_ratio = 1.2;
  params.d_local = 5.0;
  params.d_reach = 0.5;
  auto graph = [](float s_a, float s_b, std::optional<float> s_c) {
    PlanningGraph g;
    g.addNode(0, {0.5, 0.5}, 0.0f, false);
    g.addNode(1, {-3.5, 0.5}, 0.0f, true, at(-3.5, 1.5));
    g.addNode(2, {2.5, 0.5}, 0.0f, true, at(2.5, 1.5));
    g.addEdge(0, 1, 4.0f);
    g.addEdge(0, 2, 2.0f);
    g.setScores(1, std::vector<float>(16, s_a), 1.0f);
    g.setScores(2, std::vector<float>(16, s_b), 1.0f);
    if (s_c) {
      g.addNode(3, {-4.5, 2.5}, 0.0f, true, at(-4.5, 3.5));
      g.addEdge(1, 3, 2.3f);
      g.setScores(3, std::vector<float>(16, *s_c), 1.0f);
    }
    return g;
  };
  const Eigen::Vector2d robot(0.5, 0.5), goal(0.5, 60.5);
  const PlanningGraph close_call = graph(0.5f, 0.52f, std::nullopt);
  ScoredGraphPlanner free_planner;
  ASSERT_EQ(free_planner.plan(close_call, robot, goal).chosen_frontier, NodeId(2));

  ScoredGraphPlanner planner(params);
  ASSERT_EQ(planner.plan(graph(0.9f, 0.5f, std::nullopt), robot, goal).chosen_frontier, NodeId(1));
  for (int k = 0; k < 3; ++k) {
    const PlanResult held = planner.plan(close_call, robot, goal);
    EXPECT_EQ(held.chosen_frontier, NodeId(1)) << k;
    EXPECT_TRUE(held.held_by_commitment);
    EXPECT_LT(held.local_goal.x(), robot.x());
  }
  // C, beyond A on the same side, costs less than A: it carries the frontier on.
  const PlanningGraph ahead = graph(0.5f, 0.52f, 0.9f);
  ASSERT_EQ(free_planner.plan(ahead, robot, goal).chosen_frontier, NodeId(3));
  EXPECT_EQ(planner.plan(ahead, robot, goal).chosen_frontier, NodeId(3));

  // The robot at A: the hold ends and B is taken.
  ScoredGraphPlanner arrived(params);
  const Eigen::Vector2d at_a(-3.3, 0.5);
  ASSERT_EQ(free_planner.plan(close_call, at_a, goal).chosen_frontier, NodeId(2));
  ASSERT_EQ(arrived.plan(graph(0.9f, 0.5f, std::nullopt), at_a, goal).chosen_frontier, NodeId(1));
  EXPECT_EQ(arrived.plan(close_call, at_a, goal).chosen_frontier, NodeId(2));
}

TEST(ScoredGraphPlanner, ANeighbourBehindTheRobotDoesNotCarryTheExploredHeldFrontierOn) {
  // A, 10 m north, is held; the robot reaches it and A is explored. B, 7 m back south and
  // within the commitment radius of A, costs a little more than C far east (within the
  // ratio). B used to take A's commitment over and turn the robot round; now the grace
  // keeps the last path north, and then C, the best, is taken.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.cost_ratio = 1.2;
  params.commitment.grace_plans = 2;
  auto graph = [](bool a_frontier, float s_c) {
    PlanningGraph g;
    g.addNode(0, {0.5, 0.5}, 0.0f, false);
    g.addNode(1, {0.5, 10.5}, 0.0f, a_frontier, a_frontier ? at(0.5, 11.5) : std::vector<Eigen::Vector2f>{});
    g.addNode(2, {0.5, 2.5}, 0.0f, true, at(-0.5, 2.5));
    g.addNode(3, {20.5, 10.5}, 0.0f, true, at(21.5, 10.5));
    g.addEdge(0, 1, 10.0f);
    g.addEdge(0, 2, 2.0f);
    g.addEdge(1, 2, 8.0f);
    g.addEdge(1, 3, 20.0f);
    if (a_frontier) g.setScores(1, std::vector<float>(16, 0.9f), 1.0f);
    g.setScores(2, std::vector<float>(16, 0.9f), 1.0f);
    g.setScores(3, std::vector<float>(16, s_c), 1.0f);
    return g;
  };
  const Eigen::Vector2d goal(0.5, 60.5), at_a(0.5, 9.5);
  // C's score such that, without a commitment, C is best and B within the ratio of it.
  ScoredGraphPlanner free_planner;
  std::optional<float> s_c;
  for (float s = 0.99f; s > 0.3f && !s_c; s -= 0.01f) {
    const PlanResult r = free_planner.plan(graph(false, s), at_a, goal);
    if (r.chosen_frontier == NodeId(3) && r.runner_up && r.runner_up->id == NodeId(2) &&
        r.runner_up->cost <= 1.15 * r.cost)
      s_c = s;
  }
  ASSERT_TRUE(s_c) << "no score of C makes it best with B within the ratio";
  ScoredGraphPlanner planner(params);
  ASSERT_EQ(planner.plan(graph(true, *s_c), Eigen::Vector2d(0.5, 0.5), goal).chosen_frontier, NodeId(1));
  const PlanningGraph explored = graph(false, *s_c);
  for (int k = 0; k < 2; ++k) {
    const PlanResult r = planner.plan(explored, at_a, goal);
    EXPECT_NE(r.chosen_frontier, NodeId(2)) << k;
    EXPECT_GE(r.local_goal.y(), at_a.y()) << k;  // not turned round
  }
  EXPECT_EQ(planner.plan(explored, at_a, goal).chosen_frontier, NodeId(3));  // grace over
}

TEST(ScoredGraphPlanner, GraceDoesNotReplayThePathOfAGraphTheHeldNodeIsNotIn) {
  // A new graph (after a reset, or another source's) without the held node: the last path
  // lies on the old one, so the plan is the new graph's own from the first cycle.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.grace_plans = 8;
  ScoredGraphPlanner planner(params);
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  PlanningGraph other;
  other.addNode(20, {0.5, 0.5}, 0.0f, false);
  other.addNode(21, {-9.5, 0.5}, 0.0f, true, at(-10.5, 0.5));
  other.addEdge(20, 21, 10.0f);
  other.setScores(21, std::vector<float>(16, 0.5f), 1.0f);
  const PlanResult r = planner.plan(other, f.robot, f.goal);
  EXPECT_EQ(r.chosen_frontier, NodeId(21));
  EXPECT_FALSE(r.held_by_commitment);
  EXPECT_LT(r.local_goal.x(), f.robot.x());
}

TEST(ScoredGraphPlanner, GraceKeepsTheLastPathUntilTheNextFrontierAppears) {
  // A is explored and no frontier has appeared near it yet: without grace the planner
  // turns round to B at once; with grace it keeps on A's path for grace_plans plans.
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.grace_plans = 2;
  ScoredGraphPlanner planner(params);
  Fork f;
  f.score(0.9f, 0.5f);
  const PlanResult first = planner.plan(f.graph, f.robot, f.goal);
  ASSERT_EQ(first.chosen_frontier, NodeId(1));
  PlanningGraph explored = exploredFork();
  const Eigen::Vector2d robot(0.5, 6.5);
  for (int k = 0; k < 2; ++k) {
    const PlanResult kept = planner.plan(explored, robot, f.goal);
    EXPECT_EQ(kept.chosen_frontier, NodeId(1)) << k;
    EXPECT_TRUE(kept.held_by_commitment);
    EXPECT_EQ(kept.path.back(), first.path.back());
    EXPECT_GT(kept.local_goal.y(), robot.y());  // still ahead, not back to B
  }
  EXPECT_EQ(planner.plan(explored, robot, f.goal).chosen_frontier, NodeId(2));  // grace over
}

TEST(ScoredGraphPlanner, GraceDebouncesASwitchAwayFromAFrontierThatGotDearForAMoment) {
  ScoredGraphPlannerParams params;
  params.commitment.enabled = true;
  params.commitment.radius = 10.0;
  params.commitment.grace_plans = 2;
  ScoredGraphPlanner planner(params);
  Fork f;
  f.score(0.9f, 0.5f);
  ASSERT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  f.score(0.05f, 0.5f);  // A's score drops for a moment: B is far cheaper
  for (int k = 0; k < 2; ++k) {
    const PlanResult kept = planner.plan(f.graph, f.robot, f.goal);
    EXPECT_EQ(kept.chosen_frontier, NodeId(1)) << k;
    EXPECT_TRUE(kept.held_by_commitment);
  }
  f.score(0.9f, 0.5f);  // back: A again, and the grace is full again
  EXPECT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  f.score(0.05f, 0.5f);
  planner.plan(f.graph, f.robot, f.goal);
  planner.plan(f.graph, f.robot, f.goal);
  EXPECT_EQ(planner.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(2));  // it lasted
  // A blacklisted frontier is let go at once.
  ScoredGraphPlanner other(params);
  f.score(0.9f, 0.5f);
  ASSERT_EQ(other.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(1));
  other.setBlacklist({1});
  EXPECT_EQ(other.plan(f.graph, f.robot, f.goal).chosen_frontier, NodeId(2));
}

TEST(ScoredGraphPlanner, ReportsTheChosenFrontiersTermsAndTheRunnerUp) {
  ScoredGraphPlanner planner;
  Fork f;
  f.score(0.9f, 0.5f);
  const PlanResult r = planner.plan(f.graph, f.robot, f.goal);
  ASSERT_EQ(r.chosen_frontier, NodeId(1));
  ASSERT_TRUE(r.chosen);
  const FrontierEdge* a = edgeOf(r, 1);
  EXPECT_EQ(r.chosen->id, NodeId(1));
  EXPECT_EQ(r.chosen->bin, a->bin);
  EXPECT_FLOAT_EQ(r.chosen->score, 0.9f);
  EXPECT_NEAR(r.chosen->z, zPaper(0.9), 1e-5);  // s is a float
  EXPECT_NEAR(r.chosen->safe_distance, a->safe_distance, 1e-9);
  EXPECT_NEAR(r.chosen->path_cost, 20.0, 1e-6);
  EXPECT_NEAR(r.chosen->cost, r.cost, 1e-9);
  // B, 20 m from A, is the runner-up if it costs at most twice as much.
  const double cost_b = 10.0 + edgeOf(r, 2)->cost;
  if (cost_b <= 2.0 * r.cost) {
    ASSERT_TRUE(r.runner_up);
    EXPECT_EQ(r.runner_up->id, NodeId(2));
    EXPECT_NEAR(r.runner_up->cost, cost_b, 1e-6);
  } else {
    EXPECT_FALSE(r.runner_up);
  }
  // Nothing 10 m away from A but B: with B far worse there is no runner-up.
  f.score(0.9f, 0.0f);
  const PlanResult lone = planner.plan(f.graph, f.robot, f.goal);
  ASSERT_GT(10.0 + edgeOf(lone, 2)->cost, 2.0 * lone.cost);
  EXPECT_FALSE(lone.runner_up);
}

TEST(ScoredGraphPlanner, SearchAroundAReachedGoalExploresItsNearestFrontiers) {
  // The robot stands on the goal: kReach says reached; kSearchAround drives to the
  // frontier nearest to it, not to the one nearest the robot's way.
  PlanningGraph g;
  g.addNode(0, {0.5, 0.5}, 3.0f, false);
  g.addNode(1, {6.5, 0.5}, 2.0f, true, at(8.5, 0.5));     // 8 m from the goal
  g.addNode(2, {-3.5, 0.5}, 2.0f, true, at(-5.5, 0.5));   // 6 m from the goal
  g.addEdge(0, 1, 6.0f);
  g.addEdge(0, 2, 4.0f);
  ScoredGraphPlanner planner;
  const Eigen::Vector2d goal(0.5, 0.5);
  EXPECT_EQ(planner.plan(g, goal, goal).status, PlanStatus::kGoalReached);
  const PlanResult r = planner.plan(g, goal, goal, GoalMode::kSearchAround);
  EXPECT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.chosen_frontier, NodeId(2));
  // Nothing left to explore: exhausted, never "reached".
  PlanningGraph done;
  done.addNode(0, {0.5, 0.5}, 3.0f, false);
  EXPECT_EQ(planner.plan(done, goal, goal, GoalMode::kSearchAround).status, PlanStatus::kExhausted);
}

TEST(ScoredGraphPlanner, FallsBackToGeometryWhenTheVisualLayerLeavesNoWay) {
  // A closed visual ring around the goal (seen three times): no frontier has a way in.
  TwoFrontiers t;
  VisualCostLayer layer;
  std::vector<GroundSample> ring;
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180.0;
    ring.push_back({t.goal + 6.0 * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.0f});
  }
  layer.recenter(t.goal);
  for (int k = 0; k < 3; ++k) layer.integrate(ring);
  ScoredGraphPlanner planner;
  const PlanResult plain = planner.plan(t.graph, t.robot, t.goal);
  planner.setVisualCostLayer(&layer);
  const PlanResult r = planner.plan(t.graph, t.robot, t.goal);
  EXPECT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_TRUE(r.visual_layer_ignored);
  EXPECT_EQ(r.chosen_frontier, plain.chosen_frontier);
  EXPECT_NEAR(r.cost, plain.cost, 1e-6);
  EXPECT_FALSE(plain.visual_layer_ignored);
}

TEST(ScoredGraphPlanner, AStartRadiusKeepsTheWayOutFromFlippingWithTheNearestNode) {
  // A hedge between A and B, 1 m apart: from A the way to the frontier goes west, from
  // B east, 0.3 m shorter. The robot jitters 4 cm either side of the middle.
  PlanningGraph g;
  g.addNode(1, {-0.5, 0.0}, 0.4f, false);
  g.addNode(2, {0.5, 0.0}, 0.4f, false);
  g.addNode(3, {-10.0, 10.0}, 1.0f, false);
  g.addNode(4, {10.0, 10.0}, 1.0f, false);
  g.addNode(5, {0.0, 20.0}, 1.0f, true, at(0.0, 21.0));
  g.addEdge(1, 3, 14.2f);
  g.addEdge(3, 5, 14.2f);
  g.addEdge(2, 4, 14.05f);
  g.addEdge(4, 5, 14.05f);
  const Eigen::Vector2d goal(0.0, 40.0), west(-0.02, 0.0), east(0.02, 0.0);
  ScoredGraphPlanner nearest_only;
  EXPECT_EQ(nearest_only.plan(g, west, goal).node_path.front(), NodeId(1));
  EXPECT_EQ(nearest_only.plan(g, east, goal).node_path.front(), NodeId(2));
  ScoredGraphPlannerParams p;
  p.start_radius = 2.0;
  ScoredGraphPlanner planner(p);
  EXPECT_EQ(planner.plan(g, west, goal).node_path, (std::vector<NodeId>{2, 4, 5}));
  EXPECT_EQ(planner.plan(g, east, goal).node_path, (std::vector<NodeId>{2, 4, 5}));
}

TEST(ScoredGraphPlanner, RejectsParametersOutsideTheirDomain) {
  {
    ScoredGraphPlannerParams p;
    p.score_horizon = 0.0;
    EXPECT_THROW(ScoredGraphPlanner{p}, std::invalid_argument);
    p = ScoredGraphPlannerParams();
    p.bin_lookahead = -1.0;
    EXPECT_THROW(ScoredGraphPlanner{p}, std::invalid_argument);
    p = ScoredGraphPlannerParams();
    p.distance_weight = 0.0;
    EXPECT_THROW(ScoredGraphPlanner{p}, std::invalid_argument);
  }
  auto bad = [](auto change) {
    ScoredGraphPlannerParams p;
    change(p);
    return p;
  };
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.alpha = 0.0; })), std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.epsilon = -1.0; })), std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.s_def = 1.5; })), std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.constant_z = 0.0; })), std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.goal_join_clearance = -0.1; })),
               std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.commitment.cost_ratio = 0.9; })),
               std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.commitment.radius = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(ScoredGraphPlanner(bad([](auto& p) { p.coarse_grid.cell_size = 0.0; })),
               std::invalid_argument);
  TwoFrontiers t;
  ScoredGraphPlanner eight(bad([](auto& p) { p.n_bins = 8; }));
  EXPECT_THROW(eight.plan(t.graph, t.robot, t.goal), std::invalid_argument);
}

TEST(ScoredGraphPlanner, PlansOnAGrownNavigationGraph) {
  SyntheticScene scene;
  scene.circles = {{{4.0, 2.0}, 0.8}, {{-3.0, -4.0}, 1.2}, {{6.0, -5.0}, 0.5}};
  NavGraph nav;
  nav.update(scene.sense({0, 0}, LocalMapSensor{}));
  nav.update(scene.sense({2, 0}, LocalMapSensor{}));
  const PlanningGraph g = PlanningGraph::fromNavGraph(nav);
  ASSERT_GT(g.numFrontierNodes(), 0u);
  ScoredGraphPlanner planner;
  const Eigen::Vector2d robot(2, 0), goal(60, 25);
  const PlanResult r = planner.plan(g, robot, goal);
  ASSERT_EQ(r.status, PlanStatus::kApproximateSolution);
  EXPECT_EQ(r.frontier_edges.size(), g.numFrontierNodes());
  for (const FrontierEdge& e : r.frontier_edges) {
    const PlanningNode& v = g.node(*g.indexOf(e.id));
    double nearest = kInf;
    for (const auto& p : v.frontier_points)
      nearest = std::min(nearest, (p.cast<double>() - goal).norm());
    EXPECT_GE(e.safe_distance, nearest - 1e-4) << e.id;
    EXPECT_TRUE(std::isfinite(e.cost)) << e.id;
  }
  for (size_t k = 1; k < r.node_path.size(); ++k) {
    const NavNode* a = nav.node(r.node_path[k - 1]);
    bool linked = false;
    for (const NavEdge& e : a->edges) linked |= e.to == r.node_path[k];
    EXPECT_TRUE(linked) << r.node_path[k - 1] << " - " << r.node_path[k];
  }
  EXPECT_LE((r.local_goal - robot).norm(), 5.0 + 1e-9);
}
