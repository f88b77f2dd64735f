#pragma once
// Building LAS files for the reader tests: copies of the shared files with patched bytes, and small
// synthetic files assembled from a header, VLRs, hand-packed point records and EVLRs.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "aerial_lift/pointcloud/las_header.h"

namespace aerial_lift::testing {

using Bytes = std::vector<std::uint8_t>;

// ../shared/data/las/<folder>/<name>
std::filesystem::path sharedLas(const std::string& folder, const std::string& name);

Bytes readBytes(const std::filesystem::path& path);
void writeBytes(const std::filesystem::path& path, const Bytes& bytes);

template <typename T>
void patch(Bytes& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

// A complete file: fills in header size, offset to point data, VLR and EVLR counts and offsets and
// the point counts (legacy and, for LAS 1.4, 64-bit) from `records` and
// `header.point_record_length`.
Bytes assembleLas(LasHeader header, const std::vector<LasVlr>& vlrs, const Bytes& records,
                  const std::vector<LasVlr>& evlrs = {});

}  // namespace aerial_lift::testing
