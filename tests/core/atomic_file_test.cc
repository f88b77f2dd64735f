#include "aerial_lift/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "aerial_lift/core/error.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::TempDir;

int entriesIn(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, NothingAppearsBeforeCommit) {
  TempDir dir;
  const fs::path target = dir / "out.bin";
  {
    AtomicFile file(target);
    file.stream() << "hello";
    EXPECT_FALSE(fs::exists(target));
    file.commit();
  }
  EXPECT_EQ(testing::readFile(target), "hello");
  EXPECT_EQ(entriesIn(dir.path()), 1);
}

TEST(AtomicFile, AbandonedWriteLeavesNoFile) {
  TempDir dir;
  {
    AtomicFile file(dir / "out.bin");
    file.stream() << "partial";
  }
  EXPECT_EQ(entriesIn(dir.path()), 0);
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  TempDir dir;
  try {
    AtomicFile file(dir / "no" / "such" / "out.bin");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(WriteFileAtomically, ThrowingWriterLeavesNothing) {
  TempDir dir;
  EXPECT_THROW(writeFileAtomically(dir / "x.png",
                                   [](const fs::path& tmp) {
                                     EXPECT_EQ(tmp.extension(), ".png");
                                     std::ofstream(tmp) << "half";
                                     throw Error("boom");
                                   }),
               Error);
  EXPECT_EQ(entriesIn(dir.path()), 0);
}

TEST(WriteDirectoryAtomically, ReplacesThePreviousFolderWhole) {
  TempDir dir;
  const fs::path target = dir / "labels";
  fs::create_directories(target);
  std::ofstream(target / "old.txt") << "old";
  writeDirectoryAtomically(target, [](const fs::path& tmp) { std::ofstream(tmp / "new.txt") << "x"; });
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_EQ(entriesIn(dir.path()), 1);
  EXPECT_THROW(writeDirectoryAtomically(target, [](const fs::path&) { throw Error("fail"); }), Error);
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_EQ(entriesIn(dir.path()), 1);
}

// What kill -9 leaves: a writer that dies before its commit cannot remove its temporary. The next
// write into that folder removes it; the temporaries of a live process and of another machine (a
// shared file system) stay.
TEST(AtomicFile, TheTemporaryOfAKilledWriterIsRemovedByTheNextWriteInItsFolder) {
  TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile file(dir / "points.las");
    file.stream() << "half a file";
    file.stream().flush();
    _exit(0);  // no destructor runs, as after kill -9
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_EQ(entriesIn(dir.path()), 1) << "the dead writer's temporary";
  const std::string dead = fs::directory_iterator(dir.path())->path().filename().string();
  EXPECT_EQ(dead.rfind(".points.tmp-", 0), 0u) << dead;

  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const std::string live = ".inventory.tmp-" + std::string(host) + "-" + std::to_string(getppid()) + "-0.json";
  const std::string elsewhere = ".points.tmp-another-machine-" + std::to_string(child) + "-0.las";
  std::ofstream(dir / live) << "being written";
  std::ofstream(dir / elsewhere) << "being written";

  writeTextFileAtomically(dir / "report.html", "<html></html>");
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / elsewhere));
  EXPECT_EQ(testing::readFile(dir / "report.html"), "<html></html>");
}

}  // namespace
}  // namespace aerial_lift
