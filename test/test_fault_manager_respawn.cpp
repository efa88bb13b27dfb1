// Fault: the nodelet manager killed mid-mission (test/fault_manager_respawn.test). The
// test kills it with SIGKILL by the PID its XML-RPC getPid gives (no shutdown, no last
// save), reads the graph file it left (its last autosave) and asserts that the respawned
// manager (another PID) publishes a graph holding every node of that file at the same
// place, that the mission then succeeds, and how long the recovery took: kill -> first
// graph from the new manager. The stack is down meanwhile; the simulator's lockstep
// waits for it (and goes on alone after its ack_timeout).
#include <signal.h>
#include <sys/types.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <Eigen/Core>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <wildos_msgs/NavGraph.h>

#include "node_process.h"
#include "rosout_watch.h"
#include "spin_until.h"
#include "wildos_core/graph/nav_graph_io.h"

namespace fs = std::filesystem;

namespace {

const char* kManager = "/wildos_manager";

struct Watch {
  std::string outcome;
  wildos_msgs::NavGraph::ConstPtr graph;
  ros::WallTime graph_time;  // when `graph` came
  size_t graphs = 0;
  double clock = 0.0;  // sim time [s]
  ros::WallTime local_goal_time;  // when the planner's latest local goal came
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& g) {
    graph = g;
    graph_time = ros::WallTime::now();
    ++graphs;
  }
  void onClock(const rosgraph_msgs::Clock::ConstPtr& c) { clock = c->clock.toSec(); }
  void onLocalGoal(const geometry_msgs::PoseStamped::ConstPtr&) { local_goal_time = ros::WallTime::now(); }
};

struct Saved {
  std::map<uint32_t, Eigen::Vector2d> nodes;  // empty while the file does not load
  size_t edges = 0;
};

// The graph file as it is now.
Saved savedGraph(const std::string& file) {
  Saved saved;
  wildos::NavGraph graph{wildos::NavGraphParams()};
  try {
    wildos::loadNavGraph(graph, file);
  } catch (const std::exception&) {
    return saved;
  }
  graph.forEachNode([&](const wildos::NavNode& v) { saved.nodes[v.id] = v.position; });
  saved.edges = graph.numEdges();
  return saved;
}

// The counts of the manager's line "loaded navigation graph from F: N nodes, E edges (...)".
bool loadedCounts(const RosoutWatch& log, const std::string& file, size_t& nodes, size_t& edges) {
  const std::string head = "loaded navigation graph from " + file + ": ";
  for (const auto& l : log.lines()) {
    const size_t at = l.msg.find(head);
    if (at == std::string::npos) continue;
    return std::sscanf(l.msg.c_str() + at + head.size(), "%zu nodes, %zu edges", &nodes, &edges) == 2;
  }
  return false;
}

TEST(FaultManagerRespawn, TheMissionGoesOnWithTheAutosavedGraph) {
  ros::NodeHandle nh, pnh("~");
  std::string file;
  ASSERT_TRUE(pnh.getParam("graph_file", file));
  Watch watch;
  RosoutWatch log(nh, kManager), sim_log(nh, "/wildos_sim");
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("nav_graph", 1, &Watch::onGraph, &watch);
  auto c = nh.subscribe("/clock", 1, &Watch::onClock, &watch);
  auto d = nh.subscribe("local_goal", 1, &Watch::onLocalGoal, &watch);

  // Mid-mission, after a few autosaves: a graph of some size is on disk.
  ASSERT_TRUE(spinUntil([&] { return savedGraph(file).nodes.size() >= 15 && watch.graphs >= 20; }, 240.0))
      << "no autosaved graph of 15 nodes at " << file;
  ASSERT_TRUE(watch.outcome.empty()) << "the mission ended before the fault: " << watch.outcome;
  const int before = wildos_test::nodePid(kManager);
  ASSERT_GT(before, 0);

  ASSERT_EQ(::kill(before, SIGKILL), 0);
  const ros::WallTime killed = ros::WallTime::now();
  const double clock_at_kill = watch.clock;
  const size_t nodes_at_kill = watch.graph ? watch.graph->nodes.size() : 0;
  const size_t edges_at_kill = watch.graph ? watch.graph->edges.size() : 0;
  ASSERT_TRUE(spinUntil([&] { return !wildos_test::processAlive(before); }, 10.0, 0.001));
  // What the dead manager left: its last autosave (the new one has not started yet).
  const Saved saved_graph = savedGraph(file);
  const std::map<uint32_t, Eigen::Vector2d>& saved = saved_graph.nodes;
  ASSERT_FALSE(saved.empty()) << file << " does not load after the kill";
  const ros::WallTime gone = ros::WallTime::now();

  // The phases of the recovery: a new manager process, the graph stage loaded into it
  // with the autosave, its first graph, the planner's first local goal.
  pid_t after = -1;
  ASSERT_TRUE(spinUntil([&] { return (after = wildos_test::nodePid(kManager)) > 0 && after != before; }, 60.0, 0.02))
      << "the manager was not started again";
  const double manager_up_s = (ros::WallTime::now() - killed).toSec();
  size_t loaded_nodes = 0, loaded_edges = 0;
  ASSERT_TRUE(spinUntil([&] { return loadedCounts(log, file, loaded_nodes, loaded_edges); }, 60.0))
      << "the new manager did not load " << file;
  const double graph_loaded_s = (ros::WallTime::now() - killed).toSec();
  // The whole autosave came back: every node and edge of the file.
  EXPECT_EQ(loaded_nodes, saved.size());
  EXPECT_EQ(loaded_edges, saved_graph.edges);

  ASSERT_TRUE(spinUntil([&] { return watch.graph && watch.graph_time > gone; }, 120.0))
      << "no graph from a new manager within 120 s of the kill";
  const double recovery_s = (watch.graph_time - killed).toSec();
  const double clock_at_recovery = watch.clock;
  const wildos_msgs::NavGraph::ConstPtr first = watch.graph;
  // The whole stack is back when the planner answers again.
  ASSERT_TRUE(spinUntil([&] { return watch.local_goal_time > gone; }, 60.0)) << "no local goal since";
  const double planner_recovery_s = (watch.local_goal_time - killed).toSec();
  EXPECT_EQ(wildos_test::nodePid(kManager), after) << "the new manager died too";

  // No autosaved node lost: each is in the new manager's first graph, at the same place.
  std::map<uint32_t, Eigen::Vector2d> now;
  for (const auto& n : first->nodes) now[n.id] = {n.position.x, n.position.y};
  size_t lost = 0;
  for (const auto& [id, p] : saved) {
    const auto it = now.find(id);
    if (it == now.end() || (it->second - p).norm() > 1e-6) ++lost;
  }
  EXPECT_EQ(lost, 0u) << lost << " of the " << saved.size() << " autosaved nodes are missing";
  EXPECT_GE(first->nodes.size(), saved.size());

  ASSERT_TRUE(spinUntil([&] { return !watch.outcome.empty(); }, 300.0)) << "the mission did not end";
  EXPECT_EQ(watch.outcome, "success");

  // One line says the graph came back; the first start (no file yet) was no error.
  EXPECT_EQ(log.count({"loaded navigation graph from " + file}), 1u);
  EXPECT_EQ(log.count({"could not load the navigation graph"}), 0u);
  EXPECT_EQ(log.count({"navigation graph failed"}, rosgraph_msgs::Log::ERROR), 0u) << "a save failed";
  // Lockstep: the simulator waited for the stack (its clock stood still) unless the
  // recovery outlasted its ack_timeout; then it went on alone and said so.
  const size_t lockstep_timeouts = sim_log.count({"answered the sensors"});
  auto record = [](const char* key, double v) { ::testing::Test::RecordProperty(key, std::to_string(v)); };
  record("manager_up_s", manager_up_s);  // kill -> the new manager answers getPid [s wall]
  record("graph_loaded_s", graph_loaded_s);  // kill -> its "loaded navigation graph" line
  record("recovery_s", recovery_s);  // kill -> first graph from the new manager [s wall]
  record("planner_recovery_s", planner_recovery_s);  // kill -> first local goal again
  record("sim_clock_at_kill", clock_at_kill);
  record("sim_clock_at_recovery", clock_at_recovery);
  record("lockstep_timeouts", static_cast<double>(lockstep_timeouts));
  record("nodes_at_kill", static_cast<double>(nodes_at_kill));  // the last graph before the kill
  record("edges_at_kill", static_cast<double>(edges_at_kill));
  record("autosaved_nodes", static_cast<double>(saved.size()));
  record("autosaved_edges", static_cast<double>(saved_graph.edges));
  record("loaded_nodes", static_cast<double>(loaded_nodes));
  record("loaded_edges", static_cast<double>(loaded_edges));
  record("lost_autosaved_nodes", static_cast<double>(lost));
  record("nodes_after_recovery", static_cast<double>(first->nodes.size()));
  record("edges_after_recovery", static_cast<double>(first->edges.size()));
  fs::remove_all(fs::path(file).parent_path());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fault_manager_respawn");
  return RUN_ALL_TESTS();
}
