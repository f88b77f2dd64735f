#pragma once
// Test helper: a LAS file cut into tiles, record by record, with the header's counts and bounds
// set for each (the records, VLRs and everything else copied as they are), as a delivery in tiles.

#include <Eigen/Core>
#include <filesystem>
#include <functional>

namespace aerial_lift::testing {

// Writes the records of `source` whose position `first` accepts to `first_tile`, the others to
// `second_tile`. Uncompressed LAS 1.0-1.3 (legacy point counts) only.
void splitLasFile(const std::filesystem::path& source, const std::filesystem::path& first_tile,
                  const std::filesystem::path& second_tile, const std::function<bool(const Eigen::Vector3d&)>& first);

}  // namespace aerial_lift::testing
