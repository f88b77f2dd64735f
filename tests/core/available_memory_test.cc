// availableMemoryBytes: some, and no more than the machine has (MemTotal).
#include "aerial_lift/core/available_memory.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace aerial_lift {
namespace {

std::uint64_t totalMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
    if (line.rfind("MemTotal:", 0) == 0) return std::stoull(line.substr(9)) * 1024;  // "MemTotal:  N kB"
  return 0;
}

TEST(AvailableMemory, IsSomeOfTheMachinesMemory) {
  const std::optional<std::uint64_t> available = availableMemoryBytes();
  ASSERT_TRUE(available.has_value());
  const std::uint64_t total = totalMemoryBytes();
  ASSERT_GT(total, 0u);
  EXPECT_GT(*available, 0u);
  EXPECT_LE(*available, total);
}

}  // namespace
}  // namespace aerial_lift
