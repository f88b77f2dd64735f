#include "aerial_lift/exporters/copc_point_data.h"

#include <algorithm>

#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/laz_record_writer.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kEntrySize = 32;  // a hierarchy entry: key (4 x int32), offset, size, count

std::vector<Eigen::Vector3d> positionsOf(const LasHeader& header, const std::vector<std::uint8_t>& records) {
  const std::size_t length = header.point_record_length;
  std::vector<Eigen::Vector3d> positions(records.size() / length);
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int a = 0; a < 3; ++a)
      positions[i][a] = loadLe<std::int32_t>(records.data() + i * length + 4 * a) * header.scale[a] +
                        header.offset[a];
  return positions;
}

// One page with every node; an empty cloud gets the root as an empty node.
std::vector<std::uint8_t> hierarchyPage(const CopcOctree& tree, const std::vector<LazChunk>& chunks) {
  std::vector<std::uint8_t> page(std::max<std::size_t>(tree.nodes.size(), 1) * kEntrySize, 0);
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    std::uint8_t* entry = page.data() + n * kEntrySize;
    const CopcVoxelKey& key = tree.nodes[n].key;
    storeLe(entry, key.level);
    storeLe(entry + 4, key.x);
    storeLe(entry + 8, key.y);
    storeLe(entry + 12, key.z);
    storeLe(entry + 16, chunks[n].offset);
    storeLe(entry + 24, static_cast<std::int32_t>(chunks[n].bytes));
    storeLe(entry + 28, static_cast<std::int32_t>(chunks[n].points));
  }
  return page;
}

}  // namespace

LasVlr copcInfoVlr(const CopcInfo& info) {
  LasVlr vlr;
  vlr.user_id = CopcInfo::kUserId;
  vlr.record_id = CopcInfo::kInfoRecordId;
  vlr.description = "COPC info";
  vlr.payload.assign(CopcInfo::kInfoSize, 0);  // the reserved words stay 0
  std::uint8_t* b = vlr.payload.data();
  for (int a = 0; a < 3; ++a) storeLe(b + 8 * a, info.center[a]);
  storeLe(b + 24, info.halfsize);
  storeLe(b + 32, info.spacing);
  storeLe(b + 40, info.root_hierarchy_offset);
  storeLe(b + 48, info.root_hierarchy_size);
  storeLe(b + 56, info.gps_time_min);
  storeLe(b + 64, info.gps_time_max);
  return vlr;
}

CopcPointData writeCopcPointData(std::ostream& out, const LasHeader& header,
                                 const std::vector<std::uint8_t>& records,
                                 const CopcOctreeOptions& options) {
  const std::size_t length = header.point_record_length;
  const CopcOctree tree = buildCopcOctree(positionsOf(header, records), options);
  CopcPointData result;
  result.info.center = tree.center;
  result.info.halfsize = tree.halfsize;
  result.info.spacing = tree.spacing;
  result.nodes = tree.nodes.size();

  const LazParameters laz = LazParameters::forPointFormat(
      header.point_format, header.point_record_length - lasPointLayout(header.point_format).size,
      LazParameters::kVariableChunkSize);
  LazRecordWriter writer(out, laz);
  // A few hundred nodes at a time: their records gathered, compressed side by side.
  constexpr std::size_t kNodesAtOnce = 64;
  for (std::size_t first = 0; first < tree.nodes.size(); first += kNodesAtOnce) {
    std::vector<std::vector<std::uint8_t>> chunks;
    for (std::size_t n = first; n < std::min(tree.nodes.size(), first + kNodesAtOnce); ++n) {
      std::vector<std::uint8_t>& chunk = chunks.emplace_back(tree.nodes[n].points.size() * length);
      for (std::size_t i = 0; i < tree.nodes[n].points.size(); ++i)
        std::copy_n(records.data() + std::size_t{tree.nodes[n].points[i]} * length, length,
                    chunk.data() + i * length);
      result.levels = std::max(result.levels, tree.nodes[n].key.level + 1);
    }
    writer.writeChunks(chunks);
  }
  writer.finish();

  result.hierarchy_evlr_offset = static_cast<std::uint64_t>(out.tellp());
  LasVlr hierarchy;
  hierarchy.extended = true;
  hierarchy.user_id = CopcInfo::kUserId;
  hierarchy.record_id = CopcInfo::kHierarchyRecordId;
  hierarchy.description = "EPT hierarchy";
  hierarchy.payload = hierarchyPage(tree, writer.chunks());
  const std::vector<std::uint8_t> evlr = encodeLasVlr(hierarchy);
  out.write(reinterpret_cast<const char*>(evlr.data()), static_cast<std::streamsize>(evlr.size()));
  result.info.root_hierarchy_offset = result.hierarchy_evlr_offset + kLasEvlrHeaderSize;
  result.info.root_hierarchy_size = hierarchy.payload.size();
  return result;
}

}  // namespace aerial_lift
