#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;

namespace {
NavGraph builtGraph() {
  SyntheticScene scene;
  scene.circles = {{{3.0, 1.0}, 1.0}, {{-4.0, -2.0}, 0.7}};
  NavGraph graph;
  for (double x = 0; x < 5; x += 1.0) graph.update(scene.sense({x, 0}, LocalMapSensor{}));
  return graph;
}
std::string tempPath(const char* name) { return ::testing::TempDir() + name; }
}  // namespace

TEST(NavGraphIO, SavedGraphLoadsBackIdentical) {
  const NavGraph graph = builtGraph();
  const std::string path = tempPath("graph.txt");
  saveNavGraph(graph, path);
  NavGraph loaded;
  loadNavGraph(loaded, path);
  ASSERT_EQ(loaded.numNodes(), graph.numNodes());
  EXPECT_EQ(loaded.numEdges(), graph.numEdges());
  EXPECT_EQ(loaded.nextId(), graph.nextId());
  graph.forEachNode([&](const NavNode& v) {
    const NavNode* u = loaded.node(v.id);
    ASSERT_NE(u, nullptr);
    EXPECT_NEAR((u->position - v.position).norm(), 0.0, 1e-6);
    EXPECT_FLOAT_EQ(u->explored_radius, v.explored_radius);
    EXPECT_EQ(u->frontier_points.size(), v.frontier_points.size());
    EXPECT_EQ(u->edges.size(), v.edges.size());
  });
}

TEST(NavGraphIO, LoadedGraphKeepsGrowingWithFreshIds) {
  NavGraph graph = builtGraph();
  const std::string path = tempPath("graph_grow.txt");
  saveNavGraph(graph, path);
  NavGraph loaded;
  loadNavGraph(loaded, path);
  const NodeId first_new = loaded.nextId();
  SyntheticScene empty;
  loaded.update(empty.sense({30.0, 0.0}, LocalMapSensor{}));
  EXPECT_GT(loaded.nextId(), first_new);
  EXPECT_NE(loaded.node(0), nullptr);
}

TEST(NavGraphIO, MalformedFileNamesTheLineAndLeavesTheGraphUnchanged) {
  const std::string path = tempPath("bad_graph.txt");
  {
    std::ofstream out(path);
    out << "wildos_navgraph 1\nnext_id 3\nnode 0 1 2 0.5 3 0\nedge 0 2 1.0\n";
  }
  NavGraph graph = builtGraph();
  const size_t before = graph.numNodes();
  try {
    loadNavGraph(graph, path);
    FAIL() << "loading a bad file must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(graph.numNodes(), before);
}

TEST(NavGraphIO, MissingOrForeignFilesAreRefused) {
  NavGraph graph;
  EXPECT_THROW(loadNavGraph(graph, tempPath("does_not_exist.txt")), std::runtime_error);
  const std::string path = tempPath("foreign.txt");
  std::ofstream(path) << "P6 640 480\n";
  EXPECT_THROW(loadNavGraph(graph, path), std::runtime_error);
}
