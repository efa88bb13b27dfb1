// writeFileAtomically: the file is replaced whole or not at all. A write error
// (full disk), an error at the last flush (what std::ofstream's close hides), an
// exception from the writer or a temporary name taken by a folder each leave the
// old file as it was and no temporary file behind; the .bak is the replaced file.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "resource_limits.h"
#include "wildos_core/util/atomic_file.h"

using namespace wildos;
namespace fs = std::filesystem;

// This run's folders, removed when the tests end; the pid keeps a run of the same
// test from another worktree at the same time apart.
fs::path runFolder() {
  return fs::path(::testing::TempDir()) / ("atomic_file_" + std::to_string(::getpid()));
}
struct RemoveRunFolder : ::testing::Environment {
  void TearDown() override { fs::remove_all(runFolder()); }
};
const ::testing::Environment* const kRemoveRunFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveRunFolder);

namespace {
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

void writeText(const std::string& path, const std::string& text,
               const AtomicWriteOptions& options = AtomicWriteOptions()) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; }, options);
}

// Expects the write to throw a runtime_error containing `needle` and to leave
// `path` holding `old` and no temporary file.
void expectFailsKeeping(const std::function<void()>& write, const std::string& path,
                        const std::string& old, const std::string& needle) {
  try {
    write();
    ADD_FAILURE() << "the write must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_EQ(readAll(path), old);
  EXPECT_FALSE(fs::exists(atomicTempPath(path)));
}
}  // namespace

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemp) {
  const std::string path = freshDir("replace") + "/file.txt";
  writeText(path, "first\n");
  EXPECT_EQ(readAll(path), "first\n");
  writeText(path, "second\n");
  EXPECT_EQ(readAll(path), "second\n");
  EXPECT_FALSE(fs::exists(atomicTempPath(path)));
  EXPECT_FALSE(fs::exists(backupPath(path))) << "no .bak unless asked";
}

TEST(AtomicFile, KeepsThePermissionsOfTheReplacedFile) {
  const std::string path = freshDir("mode") + "/file.txt";
  writeText(path, "first\n");
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  writeText(path, "second\n");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

// Larger than the stream's buffer: the error comes from a write in the middle.
TEST(AtomicFile, FullDiskDuringTheWriteKeepsTheOldFile) {
  const std::string path = freshDir("full_mid") + "/file.txt";
  writeText(path, "the good file\n");
  const std::string big(1 << 20, 'x');
  test::FileSizeLimit full(1000);
  ASSERT_TRUE(full.ok());
  expectFailsKeeping([&] { writeText(path, big); }, path, "the good file\n", "File too large");
}

// Smaller than the buffer: nothing reaches the disk before the last flush, the
// step whose error a std::ofstream checked before its close never sees.
TEST(AtomicFile, FullDiskAtTheLastFlushKeepsTheOldFile) {
  const std::string path = freshDir("full_flush") + "/file.txt";
  writeText(path, "the good file\n");
  test::FileSizeLimit full(4);
  ASSERT_TRUE(full.ok());
  expectFailsKeeping([&] { writeText(path, "a new and longer file\n"); }, path, "the good file\n",
                     path);
}

TEST(AtomicFile, AnExceptionFromTheWriterIsPassedOnAndTheTempRemoved) {
  const std::string path = freshDir("writer_throws") + "/file.txt";
  writeText(path, "the good file\n");
  expectFailsKeeping(
      [&] {
        writeFileAtomically(path, [](std::ostream& out) {
          out << "half of it";
          throw std::runtime_error("the writer gave up");
        });
      },
      path, "the good file\n", "the writer gave up");
}

TEST(AtomicFile, KeepsTheReplacedFileAsBak) {
  const std::string path = freshDir("bak") + "/file.txt";
  AtomicWriteOptions keep;
  keep.keep_backup = true;
  writeText(path, "one\n", keep);
  EXPECT_FALSE(fs::exists(backupPath(path)));
  writeText(path, "two\n", keep);
  EXPECT_EQ(readAll(backupPath(path)), "one\n");
  writeText(path, "three\n", keep);
  EXPECT_EQ(readAll(path), "three\n");
  EXPECT_EQ(readAll(backupPath(path)), "two\n");
  EXPECT_FALSE(fs::exists(atomicTempPath(backupPath(path))));
}

// The backup is made only once the new file is complete: a failed write leaves
// both the file and its .bak as they were.
TEST(AtomicFile, AFailedWriteKeepsTheBakToo) {
  const std::string path = freshDir("bak_full") + "/file.txt";
  AtomicWriteOptions keep;
  keep.keep_backup = true;
  writeText(path, "one\n", keep);
  writeText(path, "two\n", keep);
  {
    test::FileSizeLimit full(2);
    ASSERT_TRUE(full.ok());
    expectFailsKeeping([&] { writeText(path, "three, longer\n", keep); }, path, "two\n", path);
  }
  EXPECT_EQ(readAll(backupPath(path)), "one\n");
}

TEST(AtomicFile, MissingFolderIsReported) {
  const std::string path = freshDir("no_folder") + "/not/there/file.txt";
  try {
    writeText(path, "x");
    FAIL() << "writing into a missing folder must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
}

// Whatever stands at <path>.tmp is removed on failure: it must be our own file.
TEST(AtomicFile, ATempNameTakenByAFolderIsLeftAlone) {
  const std::string path = freshDir("temp_is_folder") + "/file.txt";
  writeText(path, "the good file\n");
  fs::create_directory(atomicTempPath(path));
  try {
    writeText(path, "new\n");
    FAIL() << "must refuse";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(atomicTempPath(path)));
  EXPECT_EQ(readAll(path), "the good file\n");
}
