#include "aerial_lift/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace fs = std::filesystem;

namespace {

void requireParentDirectory(const fs::path& destination) {
  const fs::path parent = destination.parent_path().empty() ? fs::path(".") : destination.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw fileError(destination, "cannot be written: folder " + parent.string() + " does not exist");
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

fs::path temporarySibling(const fs::path& destination) {
  static std::atomic<unsigned> counter{0};
  const std::string stem = destination.stem().string();
  const std::string name = "." + stem + ".tmp-" + std::to_string(getpid()) + "-" +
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
  if (!ok || stream_.fail()) throw fileError(destination_, "write failed (disk full?)");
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
  } catch (...) {
    fs::remove_all(temporary, ec);
    throw;
  }
  const fs::path previous = temporarySibling(destination);
  const bool had_previous = fs::exists(destination, ec);
  if (had_previous) renameInto(destination, previous);
  renameInto(temporary, destination);
  if (had_previous) fs::remove_all(previous, ec);
}

void writeTextFileAtomically(const fs::path& destination, const std::string& bytes) {
  AtomicFile file(destination);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace aerial_lift
