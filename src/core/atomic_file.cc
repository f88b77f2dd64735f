#include "aerial_lift/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <regex>
#include <set>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace fs = std::filesystem;

namespace {

// This machine's name as it appears in temporaries: several machines may write into one shared
// folder (a cluster's file system), and a process id means something on its own machine only.
const std::string& hostName() {
  static const std::string name = [] {
    char buffer[256] = {};
    if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return std::string("localhost");
    return std::string(buffer);
  }();
  return name;
}

// True for a temporary written on this machine by a process that no longer runs (killed before
// it could rename or remove it). A live process, or one whose id is in use again, keeps its
// temporaries.
bool isStaleTemporary(const std::string& name) {
  const std::optional<TemporaryWriter> writer = temporaryWriter(name);
  if (!writer || writer->host != hostName() || writer->pid <= 0 || writer->pid == getpid()) return false;
  return kill(static_cast<pid_t>(writer->pid), 0) != 0 && errno == ESRCH;
}

// Removes the stale temporaries (files and folders) of `folder`, once per folder and process.
void sweepStaleTemporaries(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  static std::mutex mutex;
  static std::set<std::string> swept;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(fs::absolute(folder).lexically_normal().string()).second) return;
  }
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code ignored;
    if (isStaleTemporary(it->path().filename().string())) fs::remove_all(it->path(), ignored);
  }
}

void requireParentDirectory(const fs::path& destination) {
  const fs::path parent = destination.parent_path().empty() ? fs::path(".") : destination.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw fileError(destination, "cannot be written: folder " + parent.string() + " does not exist");
}

// Why writing `temporary` (still there, holding what was written) failed, as far as one can tell.
std::string writeFailure(const fs::path& temporary) {
  struct statvfs space {};
  const fs::path folder = temporary.parent_path().empty() ? fs::path(".") : temporary.parent_path();
  if (statvfs(folder.c_str(), &space) == 0 && space.f_bavail == 0) return "cannot be written: no space left on the device";
  return "write failed";
}

void renameInto(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) {
    fs::remove_all(from, ec);
    throw fileError(to, "cannot be written: " + ec.message());
  }
}

}  // namespace

std::optional<TemporaryWriter> temporaryWriter(const std::string& file_name) {
  static const std::regex pattern(R"(^\..*\.tmp-(.+)-([0-9]{1,18})-[0-9]+(\..*)?$)");
  std::smatch match;
  if (!std::regex_match(file_name, match, pattern)) return std::nullopt;
  return TemporaryWriter{match[1].str(), std::stol(match[2].str())};
}

fs::path temporarySibling(const fs::path& destination) {
  sweepStaleTemporaries(destination.parent_path().empty() ? fs::path(".") : destination.parent_path());
  static std::atomic<unsigned> counter{0};
  const std::string stem = destination.stem().string();
  const std::string name = "." + stem + ".tmp-" + hostName() + "-" + std::to_string(getpid()) + "-" +
                           std::to_string(counter++) + destination.extension().string();
  return destination.parent_path() / name;
}

AtomicFile::AtomicFile(fs::path destination)
    : destination_(std::move(destination)), temporary_(temporarySibling(destination_)) {
  requireParentDirectory(destination_);
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_)
    throw fileError(destination_, std::string("cannot be written: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void AtomicFile::commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail()) throw fileError(destination_, writeFailure(temporary_));
  renameInto(temporary_, destination_);
  committed_ = true;
}

void writeFileAtomically(const fs::path& destination,
                         const std::function<void(const fs::path&)>& write) {
  requireParentDirectory(destination);
  const fs::path temporary = temporarySibling(destination);
  try {
    write(temporary);
  } catch (...) {
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
  std::error_code ec;
  if (!fs::exists(temporary, ec)) throw fileError(destination, "writer produced no file");
  renameInto(temporary, destination);
}

void writeDirectoryAtomically(const fs::path& destination,
                              const std::function<void(const fs::path&)>& write) {
  requireParentDirectory(destination);
  const fs::path temporary = temporarySibling(destination);
  std::error_code ec;
  fs::create_directories(temporary, ec);
  if (ec) throw fileError(destination, "cannot be created: " + ec.message());
  try {
    write(temporary);
  } catch (const Error& e) {
    // The files inside are named by their final folder: the temporary one would mean nothing.
    std::string message = e.what();
    const std::string inside = temporary.string();
    for (std::size_t at; (at = message.find(inside)) != std::string::npos;) message.replace(at, inside.size(), destination.string());
    fs::remove_all(temporary, ec);
    throw Error(message);
  } catch (...) {
    fs::remove_all(temporary, ec);
    throw;
  }
  if (!fs::exists(destination, ec)) {
    renameInto(temporary, destination);
    return;
  }
  // One atomic swap: the destination is at every moment the old folder or the new one. Where the
  // file system cannot swap, the old folder is moved aside first (absent for a moment, never torn).
  if (renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, destination.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(temporary, ec);
    return;
  }
  const fs::path previous = temporarySibling(destination);
  renameInto(destination, previous);
  renameInto(temporary, destination);
  fs::remove_all(previous, ec);
}

void writeTextFileAtomically(const fs::path& destination, const std::string& bytes) {
  AtomicFile file(destination);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace aerial_lift
