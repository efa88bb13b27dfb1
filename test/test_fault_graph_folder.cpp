// Fault: the graph folder read-only, then the disk full, at save time
// (test/fault_graph_folder.test). During each fault the autosave (every 2 s) and a
// ~save_graph call fail; the test asserts that the last good graph file and its .bak stay
// byte for byte as they were, no .tmp is left, one error line names each kind of failure
// (not one per save), the stage keeps building and publishing the graph, and once the
// folder can be written again the next autosave succeeds (one line says so) and the old
// good file becomes the .bak. Mechanisms that work as root and as an ordinary user:
// - read-only: chmod 0555 on the folder; the manager runs without CAP_DAC_OVERRIDE
//   (test/unprivileged_writer), so root's override does not write through it;
// - full: RLIMIT_FSIZE of the manager lowered to 16 bytes with prlimit(2) (it ignores
//   SIGXFSZ, so its writes fail with EFBIG as they fail with ENOSPC on a full disk).
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/SaveNavGraph.h>

#include "node_process.h"
#include "rosout_watch.h"
#include "spin_until.h"
#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/util/atomic_file.h"

namespace fs = std::filesystem;

namespace {

const char* kManager = "/wildos_manager";
const char* kSaveFailed = "of the navigation graph failed";
const char* kWorksAgain = "saving the navigation graph to";

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The nodes of a graph file, -1 while it does not load.
long loadedNodes(const std::string& file) {
  wildos::NavGraph graph;
  try {
    wildos::loadNavGraph(graph, file);
  } catch (const std::exception&) {
    return -1;
  }
  return static_cast<long>(graph.numNodes());
}

struct Watch {
  std::string outcome;
  size_t graphs = 0, nodes = 0;
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& g) {
    ++graphs;
    nodes = g->nodes.size();
  }
};

struct Fault {
  const char* name;
  const char* key;  // in the recorded figures
  const char* reason;  // strerror of the failed step, in the error line and the service's answer
  std::function<bool()> apply, clear;
};

TEST(FaultGraphFolder, SavesFailCleanlyAndResumeWhenTheFolderCanBeWrittenAgain) {
  ros::NodeHandle nh, pnh("~");
  std::string file;
  ASSERT_TRUE(pnh.getParam("graph_file", file));
  const std::string dir = fs::path(file).parent_path().string(), bak = wildos::backupPath(file);
  Watch watch;
  RosoutWatch log(nh, kManager);
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("nav_graph", 1, &Watch::onGraph, &watch);

  pid_t manager = -1;
  ASSERT_TRUE(spinUntil([&] { return (manager = wildos_test::nodePid(kManager)) > 0; }, 60.0));
  // The faults bind the manager only without root's override and with SIGXFSZ ignored.
  const unsigned long long caps = std::stoull(wildos_test::processStatus(manager, "CapEff"), nullptr, 16);
  EXPECT_EQ(caps & (1ull << 1), 0u) << "the manager may write through a read-only folder "
                                       "(CAP_DAC_OVERRIDE): is it run by test/unprivileged_writer?";
  const unsigned long long ignored = std::stoull(wildos_test::processStatus(manager, "SigIgn"), nullptr, 16);
  ASSERT_NE(ignored & (1ull << (SIGXFSZ - 1)), 0u) << "SIGXFSZ would kill the manager";

  // A previous good graph file and its .bak exist (two autosaves or more).
  ASSERT_TRUE(spinUntil([&] { return loadedNodes(file) >= 10 && fs::exists(bak); }, 240.0))
      << "no autosaved graph of 10 nodes and its .bak at " << file;
  ASSERT_TRUE(watch.outcome.empty()) << "the mission ended before the faults: " << watch.outcome;

  rlimit unlimited{};
  ASSERT_EQ(::prlimit(manager, RLIMIT_FSIZE, nullptr, &unlimited), 0);
  const rlimit full{16, unlimited.rlim_max};
  const Fault faults[] = {
      {"read-only folder", "read_only", "Permission denied", [&] { return ::chmod(dir.c_str(), 0555) == 0; },
       [&] { return ::chmod(dir.c_str(), 0755) == 0; }},
      {"full disk", "full", "File too large", [&] { return ::prlimit(manager, RLIMIT_FSIZE, &full, nullptr) == 0; },
       [&] { return ::prlimit(manager, RLIMIT_FSIZE, &unlimited, nullptr) == 0; }},
  };
  size_t recovered = 0;
  for (const Fault& fault : faults) {
    SCOPED_TRACE(fault.name);
    ASSERT_TRUE(fault.apply());
    const ros::WallTime start = ros::WallTime::now();
    ASSERT_TRUE(spinUntil([&] { return log.count({kSaveFailed, fault.reason}) > 0; }, 30.0))
        << "no error line for the failed autosave";
    const double detected_s = (ros::WallTime::now() - start).toSec();
    // The files as the first failed save left them (one save at a time: none is under way).
    const std::string good = readAll(file), good_bak = readAll(bak);
    const long good_nodes = loadedNodes(file);
    ASSERT_GT(good_nodes, 0);
    const size_t graphs = watch.graphs;

    wildos_msgs::SaveNavGraph srv;
    ASSERT_TRUE(ros::service::call("/navgraph/save_graph", srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find(fault.reason), std::string::npos) << srv.response.message;
    spinUntil([] { return false; }, 8.0);  // four more autosave periods with a changing graph

    EXPECT_GT(watch.graphs, graphs + 3) << "the graph stage stopped publishing";
    EXPECT_GE(static_cast<long>(watch.nodes), good_nodes) << "the graph lost nodes";
    EXPECT_EQ(readAll(file), good) << "the last good graph file changed";
    EXPECT_EQ(readAll(bak), good_bak) << "its .bak changed";
    EXPECT_FALSE(fs::exists(wildos::atomicTempPath(file))) << "a .tmp was left";
    EXPECT_FALSE(fs::exists(wildos::atomicTempPath(bak))) << "a .bak.tmp was left";
    EXPECT_EQ(log.count({kSaveFailed, fault.reason}, rosgraph_msgs::Log::ERROR), 1u)
        << "one line per kind of failure, not one per save";

    ASSERT_TRUE(fault.clear());
    const ros::WallTime cleared = ros::WallTime::now();
    ASSERT_TRUE(spinUntil([&] { return log.count({kWorksAgain, "works again"}) > recovered; }, 30.0))
        << "no autosave succeeded after the folder could be written again";
    const double recovery_s = (ros::WallTime::now() - cleared).toSec();
    ++recovered;
    const long nodes_after = loadedNodes(file);
    EXPECT_GE(nodes_after, good_nodes);
    EXPECT_NE(readAll(file), good) << "the graph built during the fault was not saved";
    EXPECT_EQ(readAll(bak), good) << "the last good file did not become the .bak";
    const std::string key = fault.key;
    auto record = [&](const std::string& what, double v) {
      ::testing::Test::RecordProperty(key + "_" + what, std::to_string(v));
    };
    record("detected_s", detected_s);  // fault -> its error line [s wall]
    record("graphs_during", static_cast<double>(watch.graphs - graphs));
    record("good_file_nodes", static_cast<double>(good_nodes));
    record("nodes_at_end", static_cast<double>(watch.nodes));
    record("recovery_s", recovery_s);  // folder writable again -> the next autosave succeeded
    record("saved_nodes_after", static_cast<double>(nodes_after));
  }

  ASSERT_TRUE(spinUntil([&] { return !watch.outcome.empty(); }, 300.0)) << "the mission did not end";
  EXPECT_EQ(watch.outcome, "success");
  EXPECT_EQ(log.count({kSaveFailed}, rosgraph_msgs::Log::ERROR), 2u) << "one error line per fault kind";
  EXPECT_EQ(log.count({"works again"}), 2u);
  // The manager's save lines as /rosout had them, for the record (its own stdout may be a
  // file that the size limit stopped too).
  for (const auto& l : log.lines())
    if (l.msg.find("navigation graph") != std::string::npos && l.msg.find("save") != std::string::npos)
      std::printf("manager [%s]: %s\n", l.level >= rosgraph_msgs::Log::ERROR ? "ERROR" : "INFO", l.msg.c_str());
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fault_graph_folder");
  return RUN_ALL_TESTS();
}
