// Watches a closed-loop WildOS mission into which the simulator injects one fault (its
// ~fault, test/fault_*.test) and checks that the stack rides it out: the mission succeeds,
// the graph and the planner's local goals come back after the fault (time to recover: the
// fault's end -> the first output stamped after it, in simulated seconds) and the graph keeps
// growing; the stages noticed (each expected line on /rosout at least once) without flooding.
// It prints one "fault result" line, the row of the reliability table.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/String.h>
#include <wildos_msgs/NavGraph.h>

#include "spin_until.h"

namespace {

struct FaultParams {
  std::string name;
  double start = 0.0, end = 0.0;  // [s] mission time
  double clock_back_by = 0.0;     // [s] a clock_back fault: the jump
  std::vector<std::string> expect_logs;
  int max_stack_warnings = 30;
  std::vector<int> expect_max;  // times each expected line may be said (default once: one clear line)
  double max_recovery = 5.0;  // [s] simulated
  std::string graph_file;     // the navgraph's autosave
  // The stack's clock when the fault is over: for a jump back, just after the jump.
  double endOnStackClock() const { return clock_back_by > 0.0 ? start - clock_back_by : end; }
};

struct Watch {
  FaultParams fault;
  std::string outcome;
  double clock = 0.0;
  bool jumped = false, over = false;
  size_t nodes_at_fault_end = 0, nodes_last = 0;
  size_t nodes_before_fault = 0, nodes_after_fault = 0;  // the last graph before, the first after
  bool any_after = false;
  std::string mission_line;  // the simulator's "mission success after ..., m driven" line
  int graphs_in_fault = 0, goals_in_fault = 0;
  double graph_recovery = NAN, goal_recovery = NAN;  // [s] simulated
  std::vector<int> expected_seen;
  int stack_warnings = 0;
  std::vector<std::string> warnings;

  bool inFault() const { return clock >= fault.start && !over; }
  void onClock(const rosgraph_msgs::Clock::ConstPtr& c) {
    const double t = c->clock.toSec();
    if (t < clock - 0.5) jumped = true;
    clock = t;
    if (!over && clock >= fault.endOnStackClock() && (fault.clock_back_by <= 0.0 || jumped)) over = true;
  }
  // An output after the fault, stamped at or after its end on the stack's clock.
  double recovery(const ros::Time& stamp) const {
    const double end = fault.endOnStackClock();
    return over && stamp.toSec() >= end - 1e-6 ? stamp.toSec() - end : NAN;
  }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& g) {
    nodes_last = g->nodes.size();
    if (inFault()) ++graphs_in_fault;
    if (!over) nodes_at_fault_end = g->nodes.size();
    if (!inFault() && !over) nodes_before_fault = g->nodes.size();
    if (over && !any_after) {
      any_after = true;
      nodes_after_fault = g->nodes.size();
    }
    if (std::isnan(graph_recovery)) graph_recovery = recovery(g->header.stamp);
  }
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& g) {
    if (inFault()) ++goals_in_fault;
    if (std::isnan(goal_recovery)) goal_recovery = recovery(g->header.stamp);
  }
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  // WARN and worse from the stack's nodes (the manager), not the simulator's own fault lines.
  void onLog(const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->name == "/wildos_sim" && m->msg.rfind("wildos_sim: mission ", 0) == 0) mission_line = m->msg;
    if (m->level < rosgraph_msgs::Log::WARN) return;
    if (m->name == "/wildos_sim" || m->name == ros::this_node::getName()) return;
    ++stack_warnings;
    warnings.push_back(m->name + ": " + m->msg.substr(0, 200));
    for (size_t i = 0; i < fault.expect_logs.size(); ++i)
      if (m->msg.find(fault.expect_logs[i]) != std::string::npos) ++expected_seen[i];
  }
};

// The node count on the end line of a graph file ("end <nodes> <edges>"); -1 without one.
long savedNodes(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("end ", 0) == 0) last = line;
  return last.empty() ? -1 : std::stol(last.substr(4));
}

TEST(FaultMission, StackRidesOutTheFault) {
  ros::NodeHandle nh, pnh("~");
  Watch w;
  FaultParams& f = w.fault;
  ASSERT_TRUE(pnh.getParam("fault_name", f.name));
  ASSERT_TRUE(pnh.getParam("fault_start", f.start));
  pnh.param("fault_end", f.end, f.start);
  pnh.param("clock_back_by", f.clock_back_by, 0.0);
  pnh.param("expect_logs", f.expect_logs, f.expect_logs);
  pnh.param("max_stack_warnings", f.max_stack_warnings, f.max_stack_warnings);
  pnh.param("expect_max", f.expect_max, f.expect_max);
  f.expect_max.resize(f.expect_logs.size(), 1);
  pnh.param("max_recovery", f.max_recovery, f.max_recovery);
  pnh.param<std::string>("graph_file", f.graph_file, "");
  w.expected_seen.assign(f.expect_logs.size(), 0);

  auto a = nh.subscribe("/clock", 100, &Watch::onClock, &w);
  auto b = nh.subscribe("nav_graph", 10, &Watch::onGraph, &w);
  auto c = nh.subscribe("local_goal", 10, &Watch::onGoal, &w);
  auto d = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &w);
  auto e = nh.subscribe("/rosout", 1000, &Watch::onLog, &w);  // every node publishes there
  spinUntil([&] { return !w.outcome.empty(); }, 170.0);  // a fault test stays under 3 min
  spinUntil([] { return false; }, 1.0);  // the last log lines

  std::printf("fault result %s: outcome %s; fault over %s; graph back after %.2f s, local goal after %.2f s "
              "(simulated); during the fault %d graphs and %d local goals; graph %zu nodes at the fault's "
              "end, %zu at the mission's; %d WARN/ERROR lines from the stack\n",
              f.name.c_str(), w.outcome.c_str(), w.over ? "yes" : "no", w.graph_recovery, w.goal_recovery,
              w.graphs_in_fault, w.goals_in_fault, w.nodes_at_fault_end, w.nodes_last, w.stack_warnings);
  const long saved = savedNodes(f.graph_file);
  for (const char* ext : {"", ".bak", ".tmp"}) std::remove((f.graph_file + ext).c_str());  // the test's own files
  std::printf("  %s\n  graph %zu nodes before the fault, %zu in the first graph after it; %ld in its autosave\n",
              w.mission_line.c_str(), w.nodes_before_fault, w.nodes_after_fault, saved);
  for (const std::string& line : w.warnings) std::printf("  %s\n", line.c_str());
  ::testing::Test::RecordProperty("graph_recovery_s", std::to_string(w.graph_recovery));
  ::testing::Test::RecordProperty("local_goal_recovery_s", std::to_string(w.goal_recovery));
  ::testing::Test::RecordProperty("stack_warnings", w.stack_warnings);
  ::testing::Test::RecordProperty("graphs_during_fault", w.graphs_in_fault);
  ::testing::Test::RecordProperty("local_goals_during_fault", w.goals_in_fault);
  ::testing::Test::RecordProperty("nodes_at_fault_end", std::to_string(w.nodes_at_fault_end));
  ::testing::Test::RecordProperty("nodes_at_mission_end", std::to_string(w.nodes_last));
  ::testing::Test::RecordProperty("outcome", w.outcome);
  ::testing::Test::RecordProperty("mission", w.mission_line);
  ::testing::Test::RecordProperty("nodes_before_fault", std::to_string(w.nodes_before_fault));
  ::testing::Test::RecordProperty("nodes_after_fault", std::to_string(w.nodes_after_fault));
  ::testing::Test::RecordProperty("nodes_autosaved", std::to_string(saved));
  std::string lines;
  for (const std::string& line : w.warnings) lines += line + "\n";
  ::testing::Test::RecordProperty("stack_warning_lines", lines);

  EXPECT_EQ(w.outcome, "success");
  ASSERT_TRUE(w.over) << "the mission ended before the fault did";
  // NaN (never back) fails these too.
  EXPECT_LE(w.graph_recovery, f.max_recovery);
  EXPECT_LE(w.goal_recovery, f.max_recovery);
  EXPECT_GT(w.nodes_last, w.nodes_at_fault_end) << "the graph stopped growing after the fault";
  // Nothing the graph held is lost to the fault (a few nodes may be merged or pruned as the
  // robot moves on: 10 %).
  EXPECT_GE(w.nodes_after_fault, 0.9 * w.nodes_before_fault) << "the fault cost the graph nodes";
  // ... nor what was saved: the autosave (every 30 s of wall time) holds at least that graph.
  if (!f.graph_file.empty())
    EXPECT_GE(saved, static_cast<long>(0.9 * w.nodes_before_fault)) << "autosave " << f.graph_file;
  // One clear line per fault kind: each expected line said, and not over and over.
  for (size_t i = 0; i < f.expect_logs.size(); ++i) {
    EXPECT_GE(w.expected_seen[i], 1) << "no stage said '" << f.expect_logs[i] << "'";
    EXPECT_LE(w.expected_seen[i], f.expect_max[i]) << "'" << f.expect_logs[i] << "' said over and over";
  }
  EXPECT_LE(w.stack_warnings, f.max_stack_warnings) << "a flood of log lines";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fault_mission");
  return RUN_ALL_TESTS();
}
