// Saving and loading the navigation graph: an exact round trip, an atomic save
// that never loses the previous file (full disk, .bak), and a loader that refuses
// truncated or corrupt files (with the line number) instead of loading a smaller
// graph or allocating what a corrupt count asks for.
#include <algorithm>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "resource_limits.h"
#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using namespace wildos;
namespace fs = std::filesystem;

namespace {
NavGraph builtGraph(double length = 5.0) {
  SyntheticScene scene;
  scene.circles = {{{3.0, 1.0}, 1.0}, {{-4.0, -2.0}, 0.7}};
  NavGraph graph;
  for (double x = 0; x < length; x += 1.0) graph.update(scene.sense({x, 0}, LocalMapSensor{}));
  return graph;
}

// This run's folders, removed when the tests end; the pid keeps a run of the same
// test from another worktree at the same time apart.
fs::path runFolder() {
  return fs::path(::testing::TempDir()) / ("nav_graph_io_" + std::to_string(::getpid()));
}
struct RemoveRunFolder : ::testing::Environment {
  void TearDown() override { fs::remove_all(runFolder()); }
};
const ::testing::Environment* const kRemoveRunFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveRunFolder);

// A fresh, empty folder per test: no file of another test (or run) interferes.
std::string freshDir(const std::string& name) {
  const fs::path dir = runFolder() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAll(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Every field of every node and edge, exactly: the format must lose nothing.
void expectSameGraph(const NavGraph& expected, const NavGraph& actual) {
  ASSERT_EQ(actual.numNodes(), expected.numNodes());
  EXPECT_EQ(actual.numEdges(), expected.numEdges());
  EXPECT_EQ(actual.nextId(), expected.nextId());
  EXPECT_EQ(actual.nodeIds(), expected.nodeIds());
  expected.forEachNode([&](const NavNode& v) {
    SCOPED_TRACE(::testing::Message() << "node " << v.id);
    const NavNode* u = actual.node(v.id);
    ASSERT_NE(u, nullptr);
    EXPECT_EQ(u->id, v.id);
    EXPECT_EQ(u->position.x(), v.position.x());
    EXPECT_EQ(u->position.y(), v.position.y());
    EXPECT_EQ(u->free_radius, v.free_radius);
    EXPECT_EQ(u->explored_radius, v.explored_radius);
    ASSERT_EQ(u->frontier_points.size(), v.frontier_points.size());
    for (size_t i = 0; i < v.frontier_points.size(); ++i) {
      EXPECT_EQ(u->frontier_points[i].x(), v.frontier_points[i].x()) << "frontier point " << i;
      EXPECT_EQ(u->frontier_points[i].y(), v.frontier_points[i].y()) << "frontier point " << i;
    }
    // The adjacency order is not part of the graph: compare edges sorted by neighbour.
    auto sorted = [](std::vector<NavEdge> edges) {
      std::sort(edges.begin(), edges.end(),
                [](const NavEdge& a, const NavEdge& b) { return a.to < b.to; });
      return edges;
    };
    const std::vector<NavEdge> ue = sorted(u->edges), ve = sorted(v.edges);
    ASSERT_EQ(ue.size(), ve.size());
    for (size_t i = 0; i < ve.size(); ++i) {
      EXPECT_EQ(ue[i].to, ve[i].to);
      EXPECT_EQ(ue[i].cost, ve[i].cost) << "edge " << v.id << " - " << ve[i].to;
    }
  });
}

// Expects loading `path` to throw a runtime_error naming `path:line:`, and the
// graph to stay as it was.
void expectRefusedAtLine(const std::string& path, int line) {
  NavGraph graph = builtGraph(2.0);
  const NavGraph before = graph;
  try {
    loadNavGraph(graph, path);
    ADD_FAILURE() << "loading " << path << " must fail at line " << line;
  } catch (const std::runtime_error& e) {
    const std::string where = path + ":" + std::to_string(line) + ":";
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos)
        << "expected '" << where << "' in: " << e.what();
  }
  expectSameGraph(before, graph);
}
}  // namespace

TEST(NavGraphIO, SavedGraphLoadsBackIdentical) {
  const NavGraph graph = builtGraph();
  ASSERT_GT(graph.numEdges(), 3u);
  size_t frontier_points = 0;
  graph.forEachNode([&](const NavNode& v) { frontier_points += v.frontier_points.size(); });
  ASSERT_GT(frontier_points, 0u);
  const std::string path = freshDir("round_trip") + "/graph.txt";
  saveNavGraph(graph, path);
  NavGraph loaded;
  loadNavGraph(loaded, path);
  expectSameGraph(graph, loaded);
}

TEST(NavGraphIO, LoadedGraphKeepsGrowingWithFreshIds) {
  NavGraph graph = builtGraph();
  const std::string path = freshDir("grow") + "/graph.txt";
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
  const std::string path = freshDir("malformed") + "/bad_graph.txt";
  writeAll(path, "wildos_navgraph 1\nnext_id 3\nnode 0 1 2 0.5 3 0\nedge 0 2 1.0\n");
  expectRefusedAtLine(path, 4);
}

TEST(NavGraphIO, MissingOrForeignFilesAreRefused) {
  NavGraph graph;
  const std::string dir = freshDir("foreign");
  EXPECT_THROW(loadNavGraph(graph, dir + "/does_not_exist.txt"), std::runtime_error);
  writeAll(dir + "/foreign.txt", "P6 640 480\n");
  EXPECT_THROW(loadNavGraph(graph, dir + "/foreign.txt"), std::runtime_error);
  writeAll(dir + "/empty.txt", "");
  EXPECT_THROW(loadNavGraph(graph, dir + "/empty.txt"), std::runtime_error);
}

// Disk full while saving: the write fails (here at the kernel's file size limit,
// which fails write() exactly as ENOSPC does). The good file must survive as it
// was, and no temporary file may be left behind.
TEST(NavGraphIO, SaveOnAFullDiskKeepsTheOldFileAndLeavesNoTemp) {
  const std::string dir = freshDir("full_disk");
  const std::string path = dir + "/graph.txt";
  saveNavGraph(builtGraph(2.0), path);
  const std::string old_bytes = readAll(path);
  ASSERT_FALSE(old_bytes.empty());
  const NavGraph bigger = builtGraph(6.0);
  for (rlim_t limit : {rlim_t(0), rlim_t(100), rlim_t(old_bytes.size())}) {
    SCOPED_TRACE(::testing::Message() << "file size limit " << limit << " bytes");
    {
      test::FileSizeLimit full(limit);
      ASSERT_TRUE(full.ok());
      try {
        saveNavGraph(bigger, path);
        ADD_FAILURE() << "a save that could not be written must throw";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      }
    }
    EXPECT_EQ(readAll(path), old_bytes) << "the previous graph file was damaged";
    EXPECT_FALSE(fs::exists(path + ".tmp")) << "a failed save left its temporary file";
  }
  NavGraph loaded;
  EXPECT_NO_THROW(loadNavGraph(loaded, path));
}

// The rename itself fails (a folder stands where the file should go): the error
// is reported and the temporary file removed.
TEST(NavGraphIO, SaveThatCannotReplaceTheFileLeavesNoTemp) {
  const std::string dir = freshDir("cannot_replace");
  const std::string path = dir + "/graph.txt";
  fs::create_directory(path);
  fs::create_directory(path + "/inside");  // not empty: rename(2) cannot replace it
  EXPECT_THROW(saveNavGraph(builtGraph(2.0), path), std::runtime_error);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
}

TEST(NavGraphIO, SaveKeepsThePreviousFileAsBak) {
  const std::string path = freshDir("bak") + "/graph.txt";
  const NavGraph first = builtGraph(2.0), second = builtGraph(6.0);
  ASSERT_NE(first.numNodes(), second.numNodes());
  saveNavGraph(first, path);
  EXPECT_FALSE(fs::exists(path + ".bak")) << "nothing to back up on the first save";
  saveNavGraph(second, path);
  ASSERT_TRUE(fs::exists(path + ".bak"));
  NavGraph now, previous;
  loadNavGraph(now, path);
  loadNavGraph(previous, path + ".bak");
  expectSameGraph(second, now);
  expectSameGraph(first, previous);
  saveNavGraph(first, path);  // the .bak moves on to the one before
  loadNavGraph(previous, path + ".bak");
  expectSameGraph(second, previous);
}

// A file cut at a line boundary (a crash or a copy that stopped) must not load
// as a smaller graph: the loader names the last line it read.
TEST(NavGraphIO, FileCutAtALineBoundaryIsRefusedWithTheLineNumber) {
  const std::string dir = freshDir("cut_at_line");
  const std::string path = dir + "/graph.txt";
  saveNavGraph(builtGraph(), path);
  const std::vector<std::string> lines = linesOf(readAll(path));
  ASSERT_GT(lines.size(), 6u);
  const size_t first_edge = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
                              return l.rfind("edge ", 0) == 0;
                            }) - lines.begin();
  ASSERT_LT(first_edge, lines.size());
  for (size_t kept : {size_t(1), size_t(2), size_t(3), first_edge, first_edge + 1,
                      lines.size() - 1}) {
    SCOPED_TRACE(::testing::Message() << "first " << kept << " of " << lines.size() << " lines");
    std::string text;
    for (size_t i = 0; i < kept; ++i) text += lines[i] + '\n';
    const std::string cut = dir + "/cut.txt";
    writeAll(cut, text);
    expectRefusedAtLine(cut, static_cast<int>(kept));
  }
}

// A file cut inside a line: the partial line may even parse (an edge cost "1.2"
// of "1.25"), so it is refused for having no end of line.
TEST(NavGraphIO, FileCutMidLineIsRefusedWithTheLineNumber) {
  const std::string dir = freshDir("cut_mid_line");
  const std::string path = dir + "/graph.txt";
  saveNavGraph(builtGraph(), path);
  const std::vector<std::string> lines = linesOf(readAll(path));
  ASSERT_GT(lines.size(), 6u);
  for (size_t line : {size_t(2), size_t(3), lines.size() - 2, lines.size() - 1, lines.size()}) {
    std::string text;
    for (size_t i = 0; i + 1 < line; ++i) text += lines[i] + '\n';
    const std::string& partial = lines[line - 1];
    for (size_t keep : {partial.size() / 2, partial.size() - 1, partial.size()}) {
      SCOPED_TRACE(::testing::Message() << "line " << line << " cut to " << keep << " of "
                                        << partial.size() << " characters");
      const std::string cut = dir + "/cut.txt";
      writeAll(cut, text + partial.substr(0, keep));
      expectRefusedAtLine(cut, static_cast<int>(line));
    }
  }
}

// Counts in a corrupt file must not drive allocations: each is bounded by the
// file's size before anything is allocated. The address space is capped so that
// a loader that trusts them fails with bad_alloc instead of wakening the OOM killer.
TEST(NavGraphIO, HugeCountsAreRefusedWithoutAllocating) {
  const std::string dir = freshDir("huge_counts");
  struct Case {
    const char* text;
    int line;
  };
  const Case cases[] = {
      {"wildos_navgraph 1\nnext_id 4000000000\nnode 0 1 2 0.5 3 0\n", 2},
      {"wildos_navgraph 1\nnext_id 50000000\nnode 0 1 2 0.5 3 0\n", 2},
      {"wildos_navgraph 1\nnext_id 99999999999999999999\n", 2},
      {"wildos_navgraph 1\nnext_id 2\nnode 0 1 2 0.5 3 4000000000000\n", 3},
      {"wildos_navgraph 1\nnext_id 2\nnode 0 1 2 0.5 3 2000000000 1 2\n", 3},
      {"wildos_navgraph 1\nnext_id 2\nnode 0 1 2 0.5 3 100000 1 2 3 4\n", 3},
  };
  test::AddressSpaceLimit cap(512ull << 20);
  ASSERT_TRUE(cap.ok());
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string path = dir + "/huge" + std::to_string(i++) + ".txt";
    writeAll(path, c.text);
    expectRefusedAtLine(path, c.line);
  }
}

// Files written before the end line existed (format version 1) still load.
TEST(NavGraphIO, OldFormatFileStillLoads) {
  const std::string path = freshDir("old_format") + "/graph_v1.txt";
  writeAll(path,
           "wildos_navgraph 1\n"
           "next_id 4\n"
           "node 0 1.5 -2.25 0.75 3.5 2 1.25 -0.5 2.5 0.125\n"
           "node 1 4 0 2 6.5 0\n"
           "node 3 0 5 1 1 1 0.5 5.5\n"
           "edge 0 1 3.25\n"
           "edge 1 3 7\n");
  NavGraph graph;
  loadNavGraph(graph, path);
  EXPECT_EQ(graph.numNodes(), 3u);
  EXPECT_EQ(graph.numEdges(), 2u);
  EXPECT_EQ(graph.nextId(), 4u);
  EXPECT_EQ(graph.node(2), nullptr);
  const NavNode* v = graph.node(0);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->position, Eigen::Vector2d(1.5, -2.25));
  EXPECT_EQ(v->free_radius, 0.75f);
  EXPECT_EQ(v->explored_radius, 3.5f);
  ASSERT_EQ(v->frontier_points.size(), 2u);
  EXPECT_EQ(v->frontier_points[1], Eigen::Vector2f(2.5f, 0.125f));
  ASSERT_EQ(v->edges.size(), 1u);
  EXPECT_EQ(v->edges[0].to, 1u);
  EXPECT_EQ(v->edges[0].cost, 3.25f);
  EXPECT_EQ(graph.node(1)->edges.size(), 2u);
  EXPECT_EQ(graph.node(3)->frontier_points.size(), 1u);
}

// The end line's counts must match the file's records.
TEST(NavGraphIO, EndLineCountsMustMatchAndEndTheFile) {
  const std::string dir = freshDir("end_line");
  const std::string path = dir + "/graph.txt";
  saveNavGraph(builtGraph(), path);
  std::vector<std::string> lines = linesOf(readAll(path));
  const std::string end = lines.back();
  ASSERT_EQ(end.rfind("end ", 0), 0u) << "the last line is the end line: " << end;
  const int end_line = static_cast<int>(lines.size());
  auto withEnd = [&](const std::string& last, const std::string& after = "") {
    std::string text;
    for (size_t i = 0; i + 1 < lines.size(); ++i) text += lines[i] + '\n';
    writeAll(dir + "/edited.txt", text + last + '\n' + after);
    return dir + "/edited.txt";
  };
  std::istringstream counts(end.substr(4));
  size_t nodes = 0, edges = 0;
  ASSERT_TRUE(counts >> nodes >> edges);
  expectRefusedAtLine(withEnd("end " + std::to_string(nodes + 1) + " " + std::to_string(edges)),
                      end_line);
  expectRefusedAtLine(withEnd("end " + std::to_string(nodes) + " " + std::to_string(edges - 1)),
                      end_line);
  expectRefusedAtLine(withEnd("end " + std::to_string(nodes)), end_line);
  expectRefusedAtLine(withEnd(end, "edge 0 1 1.0\n"), end_line + 1);
  NavGraph graph;
  EXPECT_NO_THROW(loadNavGraph(graph, withEnd(end)));
  EXPECT_EQ(graph.numNodes(), nodes);
}
