#include "las_tiles.h"

#include <fstream>
#include <stdexcept>
#include <vector>

#include "aerial_lift/core/binary_reader.h"
#include "aerial_lift/pointcloud/las_header.h"
#include "aerial_lift/pointcloud/las_reader.h"

namespace aerial_lift::testing {

void splitLasFile(const std::filesystem::path& source, const std::filesystem::path& first_tile,
                  const std::filesystem::path& second_tile, const std::function<bool(const Eigen::Vector3d&)>& first) {
  LasReader reader(source);
  const LasHeader& header = reader.header();
  if (header.atLeast(1, 4)) throw std::runtime_error("splitLasFile: LAS 1.4 is not supported by this helper");
  std::ifstream in(source, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t length = header.point_record_length;
  struct Tile {
    LasHeader header;
    std::vector<char> records;
    bool empty = true;
  } tiles[2] = {{header, {}, true}, {header, {}, true}};
  std::vector<LasPointRecord> records;
  std::size_t index = 0;
  while (reader.readRecords(65536, records))
    for (const LasPointRecord& record : records) {
      Tile& tile = tiles[first(record.position) ? 0 : 1];
      const char* at = bytes.data() + header.point_data_offset + index++ * length;
      tile.records.insert(tile.records.end(), at, at + length);
      if (tile.empty) tile.header.min = tile.header.max = record.position;
      tile.header.min = tile.header.min.cwiseMin(record.position);
      tile.header.max = tile.header.max.cwiseMax(record.position);
      tile.empty = false;
    }
  const std::filesystem::path paths[2] = {first_tile, second_tile};
  for (int t = 0; t < 2; ++t) {
    Tile& tile = tiles[t];
    tile.header.legacy_point_count = static_cast<std::uint32_t>(tile.records.size() / length);
    for (auto& count : tile.header.legacy_points_by_return) count = 0;
    const std::vector<std::uint8_t> encoded = encodeLasHeader(tile.header);
    std::ofstream out(paths[t], std::ios::binary);
    out.write(reinterpret_cast<const char*>(encoded.data()), static_cast<std::streamsize>(encoded.size()));
    out.write(bytes.data() + encoded.size(), static_cast<std::streamsize>(header.point_data_offset - encoded.size()));
    out.write(tile.records.data(), static_cast<std::streamsize>(tile.records.size()));
  }
}

}  // namespace aerial_lift::testing
