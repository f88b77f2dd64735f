#include "aerial_lift/field/run_lock.h"

#include <map>
#include <mutex>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

struct RunLock::Held {
  int fd = -1;
  pid_t pid = ::getpid();  // a child made by fork() shares the registry, not the lock
  ~Held() {
    if (pid == ::getpid()) ::close(fd);  // releases the flock
  }
};

namespace {

std::mutex held_mutex;
std::map<std::string, std::weak_ptr<RunLock::Held>> held_by_folder;

// This process's command line, its arguments separated by spaces (Linux: /proc/self/cmdline).
std::string commandLine() {
  std::string line;
  const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return line;
  char buffer[4096];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  ::close(fd);
  for (ssize_t i = 0; i < n; ++i) line.push_back(buffer[i] == '\0' ? ' ' : buffer[i]);
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

std::string contentsOf(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::pread(fd, buffer, sizeof buffer, static_cast<off_t>(text.size()))) > 0) text.append(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

RunLock::RunLock(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / ".lock";
  const std::string key = std::filesystem::weakly_canonical(path).string();
  const std::lock_guard<std::mutex> guard(held_mutex);
  held_ = held_by_folder[key].lock();
  if (held_ && held_->pid == ::getpid()) return;
  held_.reset();
  auto held = std::make_shared<Held>();
  held->fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (held->fd < 0) throw fileError(folder, "cannot create its lock file .lock");
  if (::flock(held->fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = contentsOf(held->fd);
    throw fileError(folder, "in use by another aerial_lift process (" + (holder.empty() ? std::string("unknown") : holder) +
                                "); wait for it to finish or stop it");
  }
  const std::string me = "pid " + std::to_string(::getpid()) + ": " + commandLine() + "\n";
  if (::ftruncate(held->fd, 0) != 0 || ::pwrite(held->fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw fileError(folder, "cannot write its lock file .lock");
  held_by_folder[key] = held;
  held_ = std::move(held);
}

}  // namespace aerial_lift
