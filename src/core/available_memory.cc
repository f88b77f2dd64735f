#include "aerial_lift/core/available_memory.h"

#include <algorithm>
#include <exception>
#include <fstream>
#include <string>

namespace aerial_lift {
namespace {

// "MemAvailable:   123456 kB" in /proc/meminfo.
std::optional<std::uint64_t> kernelAvailable() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key, unit;
  std::uint64_t kilobytes = 0;
  while (meminfo >> key >> kilobytes) {
    std::getline(meminfo, unit);
    if (key == "MemAvailable:") return kilobytes * 1024;
  }
  return std::nullopt;
}

// A cgroup file holding one number; "max" (v2) or a huge value (v1) mean no limit.
std::optional<std::uint64_t> cgroupValue(const std::string& path) {
  constexpr std::uint64_t kNoLimit = std::uint64_t(1) << 62;
  std::ifstream file(path);
  std::string text;
  if (!(file >> text) || text == "max") return std::nullopt;
  try {
    const std::uint64_t value = std::stoull(text);
    return value < kNoLimit ? std::optional<std::uint64_t>(value) : std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The limit of this process's memory cgroup less what the group uses, from /proc/self/cgroup:
// "0::/path" (v2: memory.max, memory.current) or "N:memory:/path" (v1: memory.limit_in_bytes,
// memory.usage_in_bytes).
std::optional<std::uint64_t> cgroupRoom() {
  std::ifstream groups("/proc/self/cgroup");
  for (std::string line; std::getline(groups, line);) {
    std::string folder, limit_file, usage_file;
    if (line.rfind("0::", 0) == 0) {
      folder = "/sys/fs/cgroup" + line.substr(3);
      limit_file = "/memory.max", usage_file = "/memory.current";
    } else if (const auto at = line.find(":memory:"); at != std::string::npos) {
      folder = "/sys/fs/cgroup/memory" + line.substr(at + 8);
      limit_file = "/memory.limit_in_bytes", usage_file = "/memory.usage_in_bytes";
    } else {
      continue;
    }
    const auto limit = cgroupValue(folder + limit_file);
    if (!limit) continue;
    const std::uint64_t used = cgroupValue(folder + usage_file).value_or(0);
    return *limit > used ? *limit - used : 0;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::uint64_t> availableMemoryBytes() {
  const std::optional<std::uint64_t> kernel = kernelAvailable(), room = cgroupRoom();
  if (kernel && room) return std::min(*kernel, *room);
  return kernel ? kernel : room;
}

}  // namespace aerial_lift
