// Watches a closed-loop WildOS mission with oracle vision: the outcome, and the
// scored graphs the planner receives (scores in [0, 1], N_bins per frontier node,
// some of them set from the cameras at a finite distance D).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/ScoredNavGraph.h>

#include "spin_until.h"

namespace {

struct Watch {
  std::string outcome;
  size_t scored_graphs = 0, visual_scores = 0, bad_scores = 0, frontier_nodes = 0, scored_nodes = 0;
  size_t statuses = 0, exits = 0;
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onScored(const wildos_msgs::ScoredNavGraph::ConstPtr& g) {
    ++scored_graphs;
    for (const auto& n : g->graph.nodes) frontier_nodes += n.is_frontier;
    scored_nodes += g->scores.size();
    for (const auto& s : g->scores) {
      if (s.scores.size() != g->n_bins) ++bad_scores;
      for (float v : s.scores)
        if (!(v >= 0.0f && v <= 1.0f)) ++bad_scores;
      if (std::isfinite(s.distance)) ++visual_scores;
    }
  }
  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& s) {
    ++statuses;
    exits += s->status == "exact_solution" || s->status == "approximate_solution";
  }
};

TEST(ScoredMission, SucceedsOnScoresFromTheCameras) {
  ros::NodeHandle nh;
  Watch watch;
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("scored_nav_graph", 10, &Watch::onScored, &watch);
  auto c = nh.subscribe("planner_status", 10, &Watch::onStatus, &watch);
  spinUntil([&] { return !watch.outcome.empty(); }, 280.0);
  EXPECT_EQ(watch.outcome, "success");
  ASSERT_GT(watch.scored_graphs, 50u);
  EXPECT_EQ(watch.bad_scores, 0u);
  // Every frontier node of every graph carries scores (from the cameras or s_def) ...
  EXPECT_EQ(watch.scored_nodes, watch.frontier_nodes);
  // ... and a good share of them were seen by a camera.
  EXPECT_GT(watch.visual_scores, watch.scored_nodes / 10);
  EXPECT_GT(watch.exits, watch.statuses / 2);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_scored_mission");
  return RUN_ALL_TESTS();
}
