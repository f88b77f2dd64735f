#pragma once
// What one block's fields say about the dense points in its box (core and margin), for the join
// (seam_join.h): each point's index in the cloud, its class, confidence and the block's own building
// id (ids are local to the block until joined). RUN/blocks/<id>/points/labels.bin.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace aerial_lift {

struct BlockLabels {
  std::vector<std::uint64_t> indices;  // ascending positions in the scene's dense cloud
  std::vector<std::uint8_t> classes;   // 0 = unlabelled (unseen or off the surface)
  std::vector<std::uint32_t> building_ids;
  std::vector<std::uint8_t> confidences;

  std::size_t size() const { return indices.size(); }
};

// Little-endian: the line "aerial_lift block labels 1\n", the uint64 count, then the four arrays.
// Written atomically; reading checks the header, the size and that the indices ascend.
void writeBlockLabels(const std::filesystem::path& path, const BlockLabels& labels);
BlockLabels readBlockLabels(const std::filesystem::path& path);

}  // namespace aerial_lift
