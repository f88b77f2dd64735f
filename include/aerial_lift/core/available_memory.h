#pragma once
// How much more memory this process may take: the kernel's estimate of the memory available
// without swapping (MemAvailable in /proc/meminfo), bounded by the memory limit of the process's
// cgroup (v1 or v2) where one is set — a container's or a Slurm job's. For the stages that must
// hold a whole data set at once, so that they refuse up front instead of being killed half-way.

#include <cstdint>
#include <optional>

namespace aerial_lift {

// std::nullopt where the system says nothing (no /proc/meminfo).
std::optional<std::uint64_t> availableMemoryBytes();

}  // namespace aerial_lift
