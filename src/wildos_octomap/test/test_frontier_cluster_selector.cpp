// FrontierClusterSelector: the chosen cluster follows the cost
// J = w_travel d_travel + w_goal ||v - goal||; blacklisted regions and
// unreachable clusters are skipped.
#include <gtest/gtest.h>

#include "wildos_octomap/frontier_cluster_selector.h"

using namespace wildos_octomap;

namespace {

// A free 40 m x 40 m field with the robot in the middle, and a box of
// obstacles around the cluster at (-15, 15) so that it cannot be reached.
struct Field {
  ProjectedGrid2D grid{Eigen::Vector2d(-20, -20), Eigen::Vector2d(19.99, 19.99), 0.2};
  Eigen::Vector2d robot{0.1, 0.1};
  std::vector<FrontierCluster> clusters;

  Field() {
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) grid.set(x, y, Cell::kFree);
    for (double t = -2.0; t <= 2.0; t += 0.1)
      for (const Eigen::Vector2d& p : {Eigen::Vector2d(-15 + t, 13), Eigen::Vector2d(-15 + t, 17),
                                       Eigen::Vector2d(-13, 15 + t), Eigen::Vector2d(-17, 15 + t)}) {
        int x, y;
        if (grid.cellOf(p, x, y)) grid.set(x, y, Cell::kOccupied);
      }
    add({5, 0});     // 0: near, away from the goal
    add({-12, -3});  // 1: far, toward the goal
    add({-15, 15});  // 2: walled in
  }
  void add(const Eigen::Vector2d& c) {
    FrontierCluster f;
    for (int i = -2; i <= 2; ++i) f.points.push_back(c + Eigen::Vector2d(0.0, 0.2 * i));
    f.centroid = c;
    f.keys.resize(f.points.size());
    clusters.push_back(f);
  }
};

}  // namespace

TEST(FrontierClusterSelector, ChoiceFollowsTheCost) {
  Field f;
  GridPlanner planner(f.grid, f.robot);
  const DistanceField field = planner.distancesFrom();
  const Eigen::Vector2d goal(-60, 0);
  std::vector<double> costs;

  FrontierSelectorParams explore;  // travel only: the nearest cluster
  explore.w_goal = 0.0;
  auto c = FrontierClusterSelector(explore).select(f.clusters, f.grid, field, goal, {}, 5.0, &costs);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cluster, 0u);
  EXPECT_NEAR(c->travel, 4.9, 0.3);

  auto g = FrontierClusterSelector().select(f.clusters, f.grid, field, goal, {}, 5.0, &costs);
  ASSERT_TRUE(g);  // goal-biased: 12 m of travel beat 60 m more to the goal
  EXPECT_EQ(g->cluster, 1u);
  EXPECT_NEAR(g->cost, costs[1], 1e-9);
  EXPECT_LT(costs[1], costs[0]);
  EXPECT_FALSE(std::isfinite(costs[2]));  // walled in
  EXPECT_NEAR(costs[0], 4.9 + 65.0, 0.5);  // about 4.9 m of travel, 65 m to the goal

  // Blacklisting the goal-ward cluster sends the robot to the other one.
  auto b = FrontierClusterSelector().select(f.clusters, f.grid, field, goal, {{-12.5, -3.0}}, 5.0);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->cluster, 0u);
  // And with everything blacklisted there is no choice.
  EXPECT_FALSE(FrontierClusterSelector().select(f.clusters, f.grid, field, goal,
                                                {{-12, -3}, {5, 0}}, 5.0));
}

TEST(FrontierClusterSelector, TheBestVoxelOfAClusterIsTheTarget) {
  Field f;
  f.clusters.resize(1);
  f.clusters[0].points = {{6, 0}, {6, 3}, {6, -3}};
  GridPlanner planner(f.grid, f.robot);
  const auto c = FrontierClusterSelector().select(f.clusters, f.grid, planner.distancesFrom(),
                                                  {6, 40}, {}, 5.0);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->target.isApprox(Eigen::Vector2d(6, 3)));  // the one toward the goal
}

TEST(FrontierClusterSelector, CommitsToThePreviousTargetWithinTheMargin) {
  Field f;
  GridPlanner planner(f.grid, f.robot);
  const DistanceField field = planner.distancesFrom();
  const Eigen::Vector2d goal(-60, 0);
  const FrontierClusterSelector selector;  // switch_margin 5
  std::vector<double> costs;
  ASSERT_EQ(selector.select(f.clusters, f.grid, field, goal, {}, 5.0, &costs)->cluster, 1u);
  // The previous target was cluster 0 (J about 70): cluster 1 (about 60.6) is
  // cheaper by more than the margin, so the choice switches ...
  EXPECT_EQ(selector.select(f.clusters, f.grid, field, goal, {}, 5.0, nullptr, Eigen::Vector2d(5, 0))->cluster, 1u);
  // ... but with a wider margin it stays.
  FrontierSelectorParams sticky;
  sticky.switch_margin = 20.0;
  const auto kept = FrontierClusterSelector(sticky).select(f.clusters, f.grid, field, goal, {}, 5.0, nullptr,
                                                           Eigen::Vector2d(5, 0));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->cluster, 0u);
  // A blacklisted previous target is not kept.
  const auto moved = FrontierClusterSelector(sticky).select(f.clusters, f.grid, field, goal, {{5, 0}}, 5.0,
                                                            nullptr, Eigen::Vector2d(5, 0));
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->cluster, 1u);
}
