#include "aerial_lift/core/atomic_file.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace aerial_lift
