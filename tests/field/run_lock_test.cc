// One writer per run folder: a second process is refused, naming the holder; holders within one
// process share the lock; the lock goes with the process that held it.
#include "aerial_lift/field/run_lock.h"

#include <gtest/gtest.h>

#include <optional>

#include <sys/wait.h>
#include <unistd.h>

#include "aerial_lift/core/error.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

// In a child process: 0 when it gets the lock, 1 when refused with the holder's pid in the message.
int lockInChild(const std::filesystem::path& folder, pid_t holder) {
  const pid_t child = ::fork();
  if (child == 0) {
    int code = 2;
    try {
      const RunLock lock(folder);
      code = 0;
    } catch (const Error& e) {
      const std::string text = e.what();
      code = text.find("in use by another aerial_lift process (pid " + std::to_string(holder) + ": ") != std::string::npos &&
                     text.find(folder.string()) == 0
                 ? 1
                 : 3;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunLock, ASecondProcessIsRefusedAndTheLockGoesWithItsHolder) {
  const testing::TempDir dir;
  {
    std::optional<RunLock> lock(dir.path());
    const RunLock nested(dir.path());  // the same process: shared
    EXPECT_EQ(lockInChild(dir.path(), ::getpid()), 1);
    lock.reset();
    EXPECT_EQ(lockInChild(dir.path(), ::getpid()), 1);  // still held by `nested`
  }
  EXPECT_EQ(lockInChild(dir.path(), ::getpid()), 0);
  EXPECT_NO_THROW(RunLock{dir.path()});
  EXPECT_THROW(RunLock{dir / "missing"}, Error);
}

}  // namespace
}  // namespace aerial_lift
