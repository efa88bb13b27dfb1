// Loads every exported GlobalPlanner plugin through pluginlib and checks that it
// plans: the frontier nearest the goal is chosen on a hand-built graph, a graph
// with nothing left to explore is "exhausted", and a NaN goal is refused.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include "wildos_planner/global_planner.h"

using namespace wildos_planner;

namespace {

// Three nodes on a line; frontier nodes at both ends, each owning one point.
PlanningProblem corridor(bool frontiers) {
  PlanningProblem p;
  p.graph.addNode(1, {0, 0}, 3.0f, false);
  p.graph.addNode(2, {-6, 0}, 3.0f, frontiers, {Eigen::Vector2f(-9.5f, 0.0f)});
  p.graph.addNode(3, {6, 0}, 3.0f, frontiers, {Eigen::Vector2f(9.5f, 0.0f)});
  p.graph.addEdge(1, 2, 6.0f);
  p.graph.addEdge(1, 3, 6.0f);
  p.robot = {0.2, 0.0};
  p.goal = {60.0, 5.0};
  return p;
}

std::string run(const char* command) {
  FILE* pipe = popen(command, "r");
  std::string out;
  char buf[512];
  while (pipe && fgets(buf, sizeof(buf), pipe)) out += buf;
  if (pipe) pclose(pipe);
  return out;
}

}  // namespace

TEST(PlannerPlugins, RospackListsThem) {
  const std::string out = run("rospack plugins --attrib=plugin wildos_planner 2>&1");
  EXPECT_NE(out.find("planner_plugins.xml"), std::string::npos) << out;
}

// What every planner must do, whatever it plans on.
TEST(PlannerPlugins, EachDeclaredPluginLoadsAndHonoursTheContract) {
  pluginlib::ClassLoader<GlobalPlanner> loader("wildos_planner", "wildos_planner::GlobalPlanner");
  const auto classes = loader.getDeclaredClasses();
  ASSERT_GE(classes.size(), 2u);
  for (const std::string& name : classes) {
    // Plugins of other packages (e.g. wildos_octomap's, which plan on their own
    // map, not on this graph) are tested in their packages.
    if (loader.getClassPackage(name) != "wildos_planner") continue;
    SCOPED_TRACE(name);
    boost::shared_ptr<GlobalPlanner> planner = loader.createInstance(name);
    planner->initialize(name, ros::NodeHandle("~"));

    PlanningProblem nan_goal = corridor(true);
    nan_goal.goal = {NAN, 0.0};
    planner->setProblem(nan_goal);
    EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kInvalidProblem);

    planner->setProblem(corridor(true));
    EXPECT_EQ(planner->solve([] { return true; }), PlannerStatus::kTimeout);

    planner->setProblem(corridor(true));
    const PlannerStatus status = planner->solve([] { return false; });
    EXPECT_TRUE(status == PlannerStatus::kApproximateSolution || status == PlannerStatus::kExactSolution)
        << statusName(status);
    ASSERT_FALSE(planner->solutionPath().empty());
    EXPECT_TRUE(planner->solutionPath().front().isApprox(corridor(true).robot));
    // The local goal is at most d_local (5 m) from the robot and closer to the goal.
    const PlanningProblem p = corridor(true);
    EXPECT_LE((planner->localGoal() - p.robot).norm(), 5.0 + 1e-6);
    EXPECT_LT((planner->localGoal() - p.goal).norm(), (p.robot - p.goal).norm());
  }
}

TEST(PlannerPlugins, ScoredGraphPlannerChoosesTheFrontierTowardTheGoal) {
  pluginlib::ClassLoader<GlobalPlanner> loader("wildos_planner", "wildos_planner::GlobalPlanner");
  boost::shared_ptr<GlobalPlanner> planner = loader.createInstance("wildos_planner/ScoredGraphPlanner");
  planner->initialize("wildos_planner/ScoredGraphPlanner", ros::NodeHandle("~"));
  planner->setProblem(corridor(true));
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  const PlannerData data = planner->plannerData();
  ASSERT_TRUE(data.has_chosen_frontier);
  EXPECT_EQ(data.chosen_frontier, 3u);  // the one toward the goal
  EXPECT_EQ(data.goal_edges.size(), 2u);
  // The carrot: d_local beyond the robot's point on the path (the start node at 0
  // lies 0.2 m behind it), not 0.2 m back and 4.8 m on.
  EXPECT_NEAR(planner->localGoal().x(), 5.2, 1e-6);

  planner->setProblem(corridor(false));
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kExhausted);
}

TEST(PlannerPlugins, LrnHeadsForTheGoalWithoutVisionAndSendsTheGoalWhenNear) {
  pluginlib::ClassLoader<GlobalPlanner> loader("wildos_planner", "wildos_planner::GlobalPlanner");
  boost::shared_ptr<GlobalPlanner> planner = loader.createInstance("wildos_planner/LrnPlanner");
  planner->initialize("wildos_planner/LrnPlanner", ros::NodeHandle("~"));
  PlanningProblem p = corridor(false);  // LRN ignores the graph
  p.goal = {0.2, 40.0};
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  EXPECT_NEAR(planner->localGoal().x(), 0.2, 1e-6);
  EXPECT_NEAR(planner->localGoal().y(), 5.0, 1e-6);
  p.goal = {3.0, 2.0};
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kExactSolution);
  EXPECT_TRUE(planner->localGoal().isApprox(p.goal));
  p.goal = p.robot;
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kGoalReached);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_plugins");
  return RUN_ALL_TESTS();
}
