#pragma once
// The COPC parts of a LAS 1.4 file (copc.io, COPC 1.0): the "copc" info VLR, and the point data
// as one LAZ chunk per octree node (variable chunk sizes, the chunk table after them) followed by
// the hierarchy EVLR (one page listing every node). Hand-written: Debian 12 packages no COPC
// library (no PDAL, untwine, laz-perf).

#include <cstdint>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/exporters/copc_octree.h"
#include "aerial_lift/pointcloud/las_header.h"

namespace aerial_lift {

struct CopcInfo {
  Eigen::Vector3d center{0.0, 0.0, 0.0};
  double halfsize = 0.0;
  double spacing = 0.0;
  std::uint64_t root_hierarchy_offset = 0;
  std::uint64_t root_hierarchy_size = 0;
  double gps_time_min = 0.0;
  double gps_time_max = 0.0;

  static constexpr const char* kUserId = "copc";
  static constexpr std::uint16_t kInfoRecordId = 1;
  static constexpr std::uint16_t kHierarchyRecordId = 1000;
  static constexpr std::size_t kInfoSize = 160;
};

// The info VLR (must be the file's first VLR).
LasVlr copcInfoVlr(const CopcInfo& info);

struct CopcPointData {
  CopcInfo info;
  std::uint64_t hierarchy_evlr_offset = 0;
  std::size_t nodes = 0;
  int levels = 0;
};

// Writes `records` (whole LAS records of `header`'s format and length; LAZ parameters with the
// variable chunk size) at the stream's position, which must be the header's offset to point data.
CopcPointData writeCopcPointData(std::ostream& out, const LasHeader& header,
                                 const std::vector<std::uint8_t>& records,
                                 const CopcOctreeOptions& options = {});

}  // namespace aerial_lift
