// Integration test of the navigation-graph stage wired in a nodelet manager,
// fed by synthetic_drive (a walled corridor, rocks, a side opening at x = 20 m).
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <set>

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <wildos_msgs/NavGraph.h>

namespace {

struct Observer {
  wildos_msgs::NavGraph::ConstPtr graph;
  bool done = false;
  double resolution = 0.1;
  // For every world cell: its state in the latest local map that contained it.
  std::map<std::pair<long, long>, int8_t> latest;

  std::pair<long, long> cell(double x, double y) const {
    return {std::lround(std::floor(x / resolution)), std::lround(std::floor(y / resolution))};
  }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& g) { graph = g; }
  void onDone(const std_msgs::Bool::ConstPtr& d) { done = d->data; }
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& m) {
    resolution = m->info.resolution;
    for (uint32_t iy = 0; iy < m->info.height; ++iy) {
      for (uint32_t ix = 0; ix < m->info.width; ++ix) {
        latest[cell(m->info.origin.position.x + (ix + 0.5) * resolution,
                    m->info.origin.position.y + (iy + 0.5) * resolution)] =
            m->data[iy * m->info.width + ix];
      }
    }
  }
};

// Watches the whole drive once; every test then reads what it saw.
class NavGraphPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh;
    auto map_sub = nh.subscribe("local_map", 50, &Observer::onMap, &obs_);
    auto graph_sub = nh.subscribe("nav_graph", 5, &Observer::onGraph, &obs_);
    auto done_sub = nh.subscribe("synthetic_drive/done", 1, &Observer::onDone, &obs_);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(150.0);
    while (ros::ok() && !obs_.done && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
    for (int i = 0; i < 50; ++i) {  // let the last graph arrive
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }
  void SetUp() override {
    ASSERT_TRUE(obs_.done) << "synthetic_drive did not finish";
    ASSERT_TRUE(obs_.graph) << "no navigation graph was published";
  }
  static Observer obs_;
};
Observer NavGraphPipeline::obs_;

TEST_F(NavGraphPipeline, GraphStaysConnected) {
  const auto& g = *obs_.graph;
  ASSERT_GT(g.nodes.size(), 15u);
  std::map<uint32_t, std::vector<uint32_t>> adjacency;
  for (const auto& n : g.nodes) adjacency[n.id];
  for (const auto& e : g.edges) {
    ASSERT_TRUE(adjacency.count(e.source) && adjacency.count(e.target));
    adjacency[e.source].push_back(e.target);
    adjacency[e.target].push_back(e.source);
  }
  std::set<uint32_t> seen{g.nodes.front().id};
  std::queue<uint32_t> open;
  open.push(g.nodes.front().id);
  while (!open.empty()) {
    for (uint32_t m : adjacency[open.front()])
      if (seen.insert(m).second) open.push(m);
    open.pop();
  }
  EXPECT_EQ(seen.size(), g.nodes.size());
  ASSERT_TRUE(g.has_nearest_node);
  EXPECT_NEAR(g.robot_position.x, 40.0, 0.5);
}

TEST_F(NavGraphPipeline, FrontierNodesFaceTheUnknown) {
  size_t points = 0;
  for (const auto& n : obs_.graph->nodes) {
    EXPECT_EQ(n.is_frontier, !n.frontier_points.empty());
    for (const auto& p : n.frontier_points) {
      const auto it = obs_.latest.find(obs_.cell(p.x, p.y));
      ASSERT_NE(it, obs_.latest.end()) << "frontier point outside every map";
      EXPECT_EQ(it->second, -1) << "frontier point (" << p.x << ", " << p.y
                                << ") is known in the last map that saw it";
      ++points;
    }
  }
  EXPECT_GT(points, 50u);
}

// Behind the robot the corridor has been seen whole. What stays unknown there is
// the side opening (x = 20 m, left wall) and the far faces of the rocks
// (radius 0.35 m at x = 6, 15, 24, 33 m, alternating sides), which a robot
// driving on y = 0 never sees.
TEST_F(NavGraphPipeline, NoFrontierNodesInTheExploredCorridorBehindTheRobot) {
  const double robot_x = obs_.graph->robot_position.x;
  auto onRockBackFace = [](double x, double y) {
    for (double rx = 6.0; rx < 40.0; rx += 9.0) {
      const double ry = std::fmod(rx, 18.0) < 9.0 ? 2.5 : -2.5;
      if (std::hypot(x - rx, y - ry) < 0.5) return true;
    }
    return false;
  };
  size_t at_opening = 0;
  for (const auto& n : obs_.graph->nodes) {
    if (!n.is_frontier || n.position.x > robot_x - 10.5) continue;
    for (const auto& p : n.frontier_points) {
      const bool opening = std::hypot(p.x - 20.0, p.y - 5.0) < 9.0 && p.y > 3.0;
      EXPECT_TRUE(opening || onRockBackFace(p.x, p.y))
          << "frontier node " << n.id << " at (" << n.position.x << ", " << n.position.y
          << ") owns (" << p.x << ", " << p.y << ") inside the explored corridor";
      at_opening += opening;
    }
  }
  // The side opening stays remembered after the robot has passed it.
  EXPECT_GT(at_opening, 0u);
}

std::string run(const char* command) {
  FILE* pipe = popen(command, "r");
  std::string out;
  if (!pipe) return out;
  char buf[512];
  while (fgets(buf, sizeof(buf), pipe)) out += buf;
  pclose(pipe);
  return out;
}

TEST(PluginExports, RospackListsTheNavGraphNodelet) {
  const std::string out = run("rospack plugins --attrib=plugin nodelet 2>&1");
  EXPECT_NE(out.find("wildos_navgraph"), std::string::npos) << out;
  EXPECT_NE(out.find("nodelet_plugins.xml"), std::string::npos) << out;
}

// roslaunch finds a launch file by walking the package: the workspace links
// must not lead it back into the repository (it would find each file many times).
TEST(LaunchFiles, ResolveByPackageAndName) {
  const std::string out = run("roslaunch --files wildos navgraph_synthetic.launch 2>&1");
  EXPECT_EQ(out.find("multiple files"), std::string::npos) << out;
  EXPECT_NE(out.find("wildos.launch"), std::string::npos) << out;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_navgraph_pipeline");
  return RUN_ALL_TESTS();
}
