// The navigation-graph nodelet and its graph file, in a manager: the test writes
// the file the nodelet meets at start, loads the nodelet through the manager's
// load_nodelet service, feeds it local maps and checks what is on disk.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/SaveNavGraph.h>

#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/synthetic/synthetic_scene.h"

namespace fs = std::filesystem;

namespace {

const char* kManager = "/persistence_manager";
const char* kNodelet = "/navgraph";

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// This run's folders (removed at the end); the pid keeps a run of this test from
// another worktree at the same time apart.
fs::path runFolder() {
  return fs::temp_directory_path() / ("wildos_navgraph_persistence_" + std::to_string(::getpid()));
}

std::string freshDir(const std::string& name) {
  const fs::path dir = runFolder() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return fs::canonical(dir).string();
}

// The graph on disk is the graph the nodelet published: every field of every node and
// edge (the message carries radii and points as float, as the graph holds them).
void expectSameGraph(const wildos_msgs::NavGraph& published, const wildos::NavGraph& saved) {
  ASSERT_EQ(saved.numNodes(), published.nodes.size());
  EXPECT_EQ(saved.numEdges(), published.edges.size());
  for (const wildos_msgs::NavGraphNode& n : published.nodes) {
    SCOPED_TRACE(::testing::Message() << "node " << n.id);
    const wildos::NavNode* v = saved.node(n.id);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->position.x(), n.position.x);
    EXPECT_EQ(v->position.y(), n.position.y);
    EXPECT_EQ(v->free_radius, n.free_radius);
    EXPECT_EQ(v->explored_radius, n.explored_radius);
    EXPECT_EQ(v->isFrontier(), n.is_frontier);
    ASSERT_EQ(v->frontier_points.size(), n.frontier_points.size());
    for (size_t k = 0; k < n.frontier_points.size(); ++k) {
      EXPECT_EQ(v->frontier_points[k].x(), n.frontier_points[k].x) << "frontier point " << k;
      EXPECT_EQ(v->frontier_points[k].y(), n.frontier_points[k].y) << "frontier point " << k;
    }
  }
  for (const wildos_msgs::NavGraphEdge& e : published.edges) {
    SCOPED_TRACE(::testing::Message() << "edge " << e.source << " - " << e.target);
    const wildos::NavNode* v = saved.node(e.source);
    ASSERT_NE(v, nullptr);
    const auto it = std::find_if(v->edges.begin(), v->edges.end(),
                                 [&](const wildos::NavEdge& s) { return s.to == e.target; });
    ASSERT_NE(it, v->edges.end()) << "the saved graph lacks this edge";
    EXPECT_EQ(it->cost, e.cost);
  }
}

class NavGraphPersistence : public ::testing::Test {
 protected:
  void SetUp() override {
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("local_map", 10);
    graph_sub_ = nh_.subscribe<wildos_msgs::NavGraph>(
        "nav_graph", 10, [this](const wildos_msgs::NavGraph::ConstPtr& g) {
          graph_ = g;
          ++graphs_;
        });
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>(
        "/rosout", 200, [this](const rosgraph_msgs::Log::ConstPtr& l) {
          if (l->level >= rosgraph_msgs::Log::WARN) problems_.push_back(l->msg);
        });
    std::vector<geometry_msgs::TransformStamped> transforms;
    for (const char* child : {"odom", "base_link"}) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = std::string(child) == "odom" ? "map" : "odom";
      t.child_frame_id = child;
      t.transform.rotation.w = 1.0;
      transforms.push_back(t);
    }
    tf_.sendTransform(transforms);
    scene_.circles = {{{3.0, 1.0}, 0.6}, {{-2.0, -3.0}, 0.8}};
    ASSERT_TRUE(ros::service::waitForService(std::string(kManager) + "/load_nodelet", 30000));
    spin(1.0);  // the manager's log lines reach /rosout's subscriber from now on
  }

  void TearDown() override { unload(); }

  void spin(double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }

  template <class Done>
  bool spinUntil(Done done, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && !done() && ros::WallTime::now() < end) spin(0.02);
    return done();
  }

  // Loads the nodelet with these graph-file parameters (no bond: the test unloads it).
  void load(const std::string& graph_file, bool load_graph, double autosave_period) {
    ros::param::set(std::string(kNodelet) + "/graph_file", graph_file);
    ros::param::set(std::string(kNodelet) + "/load_graph", load_graph);
    ros::param::set(std::string(kNodelet) + "/autosave_period", autosave_period);
    nodelet::NodeletLoad srv;
    srv.request.name = kNodelet;
    srv.request.type = "wildos_navgraph/NavGraphNodelet";
    ASSERT_TRUE(ros::service::call(std::string(kManager) + "/load_nodelet", srv));
    ASSERT_TRUE(srv.response.success);
    loaded_ = true;
    ASSERT_TRUE(spinUntil([&] { return map_pub_.getNumSubscribers() > 0; }, 20.0));
  }

  void unload() {
    if (!loaded_) return;
    nodelet::NodeletUnload srv;
    srv.request.name = kNodelet;
    EXPECT_TRUE(ros::service::call(std::string(kManager) + "/unload_nodelet", srv));
    EXPECT_TRUE(srv.response.success);
    loaded_ = false;
    spinUntil([&] { return map_pub_.getNumSubscribers() == 0; }, 10.0);
  }

  nav_msgs::OccupancyGrid map(double x) const {
    const wildos::LocalMap m = scene_.sense({x, 0.0}, wildos::LocalMapSensor{});
    nav_msgs::OccupancyGrid grid;
    grid.header.stamp = ros::Time::now();
    grid.header.frame_id = "odom";
    grid.info.resolution = static_cast<float>(m.resolution());
    grid.info.width = m.width();
    grid.info.height = m.height();
    grid.info.origin.position.x = m.origin().x;
    grid.info.origin.position.y = m.origin().y;
    grid.info.origin.orientation.w = 1.0;
    grid.data = wildos::toOccupancy(m);
    return grid;
  }

  // Publishes a map and waits for the graph it gives.
  void feed(double x) {
    const int before = graphs_;
    map_pub_.publish(map(x));
    ASSERT_TRUE(spinUntil([&] { return graphs_ > before; }, 10.0)) << "a map gave no graph";
  }

  wildos_msgs::SaveNavGraph::Response save(const std::string& path) {
    wildos_msgs::SaveNavGraph srv;
    srv.request.path = path;
    EXPECT_TRUE(ros::service::call(std::string(kNodelet) + "/save_graph", srv));
    return srv.response;
  }

  size_t problemsContaining(const std::string& needle) const {
    size_t n = 0;
    for (const std::string& p : problems_) n += p.find(needle) != std::string::npos;
    return n;
  }

  ros::NodeHandle nh_;
  ros::Publisher map_pub_;
  ros::Subscriber graph_sub_, log_sub_;
  tf2_ros::StaticTransformBroadcaster tf_;
  wildos::SyntheticScene scene_;
  wildos_msgs::NavGraph::ConstPtr graph_;
  int graphs_ = 0;
  bool loaded_ = false;
  std::vector<std::string> problems_;
};

TEST_F(NavGraphPersistence, AGraphFileThatFailedToLoadIsNeverOverwritten) {
  const std::string dir = freshDir("unreadable");
  const std::string file = dir + "/graph.txt";
  // A save cut short: the first lines of a graph, the rest lost.
  const std::string unreadable = "wildos_navgraph 2\nnext_id 40\nnode 0 1.5 2.5 0.5 3 0\n";
  std::ofstream(file) << unreadable;
  load(file, true, 0.3);
  for (double x : {0.0, 0.5, 1.0}) feed(x);
  ASSERT_GT(graph_->nodes.size(), 3u);
  spin(1.5);  // five autosave periods with a changed graph
  EXPECT_EQ(readAll(file), unreadable) << "autosave overwrote a graph file that failed to load";

  wildos_msgs::SaveNavGraph::Response r = save("");
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("refusing to overwrite " + file), std::string::npos) << r.message;
  r = save(file);  // the same file named explicitly is no different path
  EXPECT_FALSE(r.success) << r.message;
  EXPECT_EQ(readAll(file), unreadable);

  // Another path in the graph folder takes the current graph.
  r = save("recovered.txt");
  EXPECT_TRUE(r.success) << r.message;
  wildos::NavGraph recovered;
  ASSERT_NO_THROW(wildos::loadNavGraph(recovered, dir + "/recovered.txt"));
  expectSameGraph(*graph_, recovered);

  // Outside the graph folder: refused with the reason.
  const std::string outside = freshDir("unreadable_outside") + "/graph.txt";
  r = save(outside);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("outside the graph folder"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(outside));
  r = save("../escaped.txt");
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(fs::exists(fs::path(dir).parent_path() / "escaped.txt"));

  feed(1.5);
  unload();  // the shutdown autosave must not write it either
  EXPECT_EQ(readAll(file), unreadable) << "the shutdown save overwrote it";
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  EXPECT_FALSE(fs::exists(file + ".bak"));
  spinUntil([&] { return problemsContaining("could not load the navigation graph") > 0; }, 5.0);
  EXPECT_EQ(problemsContaining("could not load the navigation graph"), 1u)
      << "one clear line when the graph file fails to load";
}

TEST_F(NavGraphPersistence, AutosaveWritesTheGraphPeriodicallyAndAtShutdown) {
  const std::string dir = freshDir("autosave");
  const std::string file = dir + "/graph.txt";
  load(file, true, 0.5);  // no file yet: the first mission
  for (double x : {0.0, 0.5}) feed(x);
  ASSERT_TRUE(spinUntil([&] { return fs::exists(file); }, 5.0)) << "no autosave within 5 s";
  wildos::NavGraph saved;
  ASSERT_TRUE(spinUntil(
      [&] {
        try {
          wildos::loadNavGraph(saved, file);
        } catch (const std::exception&) {
          return false;
        }
        return saved.numNodes() == graph_->nodes.size();
      },
      5.0))
      << "the autosaved graph has " << saved.numNodes() << " nodes, the nodelet "
      << graph_->nodes.size();
  expectSameGraph(*graph_, saved);
  const wildos_msgs::NavGraph::ConstPtr first_mission = graph_;
  unload();

  // A restart continues from the autosave; without periodic saves in the test's
  // time, the shutdown save alone must keep what was added.
  const size_t before = saved.numNodes();
  load(file, true, 600.0);
  feed(2.0);
  feed(4.0);
  ASSERT_GT(graph_->nodes.size(), before) << "the reloaded graph did not grow";
  const size_t grown = graph_->nodes.size();
  unload();
  wildos::NavGraph after;
  ASSERT_NO_THROW(wildos::loadNavGraph(after, file));
  EXPECT_EQ(after.numNodes(), grown);
  expectSameGraph(*graph_, after);
  wildos::NavGraph previous;
  ASSERT_NO_THROW(wildos::loadNavGraph(previous, file + ".bak"));
  EXPECT_EQ(previous.numNodes(), before);
  expectSameGraph(*first_mission, previous);
  EXPECT_FALSE(fs::exists(file + ".tmp"));
}

// A robot's first start: the graph's folder does not exist yet. The nodelet makes it,
// and the first autosave lands there (before, every save failed with ENOENT).
TEST_F(NavGraphPersistence, AFirstStartMakesTheGraphFolder) {
  const std::string dir = freshDir("first_start") + "/data/wildos";
  const std::string file = dir + "/graph.txt";
  load(file, true, 0.3);
  EXPECT_TRUE(fs::is_directory(dir));
  feed(0.0);
  ASSERT_TRUE(spinUntil([&] { return fs::exists(file); }, 5.0)) << "no autosave into " << dir;
  wildos::NavGraph saved;
  EXPECT_NO_THROW(wildos::loadNavGraph(saved, file));
  EXPECT_EQ(problemsContaining("graph"), 0u) << "a first start is no problem";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_navgraph_persistence");
  const int failed = RUN_ALL_TESTS();
  fs::remove_all(runFolder());
  return failed;
}
