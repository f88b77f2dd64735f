#pragma once
// One writer per run folder. A process that changes a run holds RUN/.lock: an exclusive flock that
// the system releases when the process ends, however it ends (a killed process leaves no stale
// lock behind). A second process asking for it gets an Error naming the folder and the holder (its
// pid and command line, written into the lock file) instead of both writing. Within one process the
// lock is shared: holders of the same folder, nested or not, reuse the one lock.

#include <filesystem>
#include <memory>

namespace aerial_lift {

class RunLock {
 public:
  // `folder` must exist. Error "RUN: in use by another aerial_lift process (pid N: COMMAND); ...".
  explicit RunLock(const std::filesystem::path& folder);

  struct Held;  // the open lock file of one folder (run_lock.cc)

 private:
  std::shared_ptr<Held> held_;
};

}  // namespace aerial_lift
