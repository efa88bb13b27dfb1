// GraphFilePolicy: ~save_graph writes only inside the graph folder (no "..", no
// absolute path elsewhere, no symlink out of it), never over the saves' own
// .tmp/.bak files, and never over a graph file that was kept (it failed to load).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "wildos_navgraph/graph_file_policy.h"

using wildos_navgraph::GraphFilePolicy;
namespace fs = std::filesystem;

// This run's folders, removed when the tests end; the pid keeps a run of the same
// test from another worktree at the same time apart.
fs::path runFolder() {
  return fs::path(::testing::TempDir()) / ("graph_file_policy_" + std::to_string(::getpid()));
}
struct RemoveRunFolder : ::testing::Environment {
  void TearDown() override { fs::remove_all(runFolder()); }
};
const ::testing::Environment* const kRemoveRunFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveRunFolder);

namespace {
// A fresh folder, symlinks resolved (TempDir may itself be a symlink).
std::string freshDir(const std::string& name) {
  const fs::path dir = runFolder() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return fs::canonical(dir).string();
}

void expectRefused(const GraphFilePolicy& policy, const std::string& requested,
                   const std::string& why) {
  const GraphFilePolicy::Target t = policy.resolve(requested);
  EXPECT_FALSE(t.ok) << requested << " was allowed as " << t.path;
  EXPECT_NE(t.reason.find(why), std::string::npos) << requested << ": " << t.reason;
}
}  // namespace

TEST(GraphFilePolicy, AnEmptyRequestIsTheGraphFileAndARelativeOneIsInTheFolder) {
  const std::string dir = freshDir("default");
  const GraphFilePolicy policy(dir + "/graph.txt", "");
  EXPECT_EQ(policy.folder(), dir);
  GraphFilePolicy::Target t = policy.resolve("");
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.path, dir + "/graph.txt");
  t = policy.resolve("other.txt");
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.path, dir + "/other.txt");
  t = policy.resolve(dir + "/sub/../third.txt");
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.path, dir + "/third.txt");
  fs::create_directory(dir + "/runs");
  t = policy.resolve("runs/monday.txt");
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.path, dir + "/runs/monday.txt");
}

TEST(GraphFilePolicy, PathsOutsideTheFolderAreRefused) {
  const std::string dir = freshDir("outside");
  const std::string elsewhere = freshDir("outside_elsewhere");
  const GraphFilePolicy policy(dir + "/graph.txt", "");
  expectRefused(policy, "/etc/passwd", "outside the graph folder");
  expectRefused(policy, "../graph.txt", "outside the graph folder");
  expectRefused(policy, dir + "/../outside_elsewhere/graph.txt", "outside the graph folder");
  expectRefused(policy, dir + "_sibling/graph.txt", "outside the graph folder");  // a prefix only
  fs::create_directory_symlink(elsewhere, dir + "/link");
  expectRefused(policy, "link/graph.txt", "outside the graph folder");
  std::ofstream(elsewhere + "/target.txt") << "someone's file\n";
  fs::create_symlink(elsewhere + "/target.txt", dir + "/file_link.txt");
  expectRefused(policy, "file_link.txt", "outside the graph folder");
}

TEST(GraphFilePolicy, AnExplicitFolderWinsOverTheGraphFilesFolder) {
  const std::string dir = freshDir("explicit"), other = freshDir("explicit_other");
  const GraphFilePolicy policy(other + "/graph.txt", dir);
  EXPECT_TRUE(policy.resolve("graph.txt").ok);
  expectRefused(policy, "", "outside the graph folder");  // ~graph_file outside ~graph_dir
}

TEST(GraphFilePolicy, TheSavesOwnTemporaryAndBackupNamesAreRefused) {
  const std::string dir = freshDir("reserved");
  const GraphFilePolicy policy(dir + "/graph.txt", "");
  expectRefused(policy, "graph.txt.tmp", ".tmp");
  expectRefused(policy, "graph.txt.bak", ".bak");
  expectRefused(policy, dir, "outside the graph folder");  // the folder itself
}

TEST(GraphFilePolicy, AKeptFileIsNeverOverwrittenButAnotherPathIs) {
  const std::string dir = freshDir("kept");
  GraphFilePolicy policy(dir + "/graph.txt", "");
  policy.keep(dir + "/graph.txt");
  EXPECT_TRUE(policy.kept(dir + "/graph.txt"));
  EXPECT_TRUE(policy.kept("graph.txt"));
  expectRefused(policy, "", "refusing to overwrite " + dir + "/graph.txt");
  expectRefused(policy, "graph.txt", "refusing to overwrite");
  expectRefused(policy, dir + "/./graph.txt", "refusing to overwrite");
  const GraphFilePolicy::Target t = policy.resolve("recovered.txt");
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.path, dir + "/recovered.txt");
}

TEST(GraphFilePolicy, NothingMayBeSavedWithoutAFolder) {
  const GraphFilePolicy policy("", "");
  expectRefused(policy, "", "~graph_file is not set");
  expectRefused(policy, "/tmp/graph.txt", "no graph folder");
}
