#include "aerial_lift/exporters/ply_point_writer.h"

#include <algorithm>
#include <string>
#include <vector>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "aerial_lift/scene/class_table.h"
#include "announced_point_set.h"
#include "single_line.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kBlockPoints = 65536;  // 2.2 MB of records

std::vector<std::string> headerComments(const PointSetDescription& description) {
  std::vector<std::string> comments{
      "software " + singleLine(description.software.empty() ? "aerial_lift " AERIAL_LIFT_VERSION
                                                            : description.software),
      "crs " + description.crs.code(), "crs_name " + singleLine(description.crs.name),
      "crs_wkt " + singleLine(description.crs.wkt1)};
  if (description.has_labels)
    for (const ClassInfo& info : description.classes->classes())
      comments.push_back("class " + std::to_string(info.id) + " las_class " +
                         std::to_string(info.las_code) + " " + singleLine(info.name));
  return comments;
}

// Points [begin, end) of `chunk` into `block`, reusing its storage.
void copyBlock(const PointChunk& chunk, std::size_t begin, std::size_t end, PointChunk& block) {
  const auto copy = [&](const auto& from, auto& to) {
    if (from.empty())
      to.clear();
    else
      to.assign(from.begin() + begin, from.begin() + end);
  };
  copy(chunk.positions, block.positions);
  copy(chunk.colors, block.colors);
  copy(chunk.classes, block.classes);
  copy(chunk.building_ids, block.building_ids);
  copy(chunk.confidences, block.confidences);
}

}  // namespace

PlyWriter::PlyWriter() = default;
PlyWriter::~PlyWriter() = default;

void PlyWriter::open(const std::filesystem::path& path, const PointSetDescription& description) {
  if (ply_) throw fileError(path, "PlyWriter::open called while " + path_.string() + " is open");
  path_ = path;
  if (description.crs.wkt1.empty())
    throw fileError(path_, "the point set has no CRS (WKT1) to record");
  announced_ = std::make_unique<AnnouncedPointSet>(path_, description);
  PlyLayout layout;
  layout.double_positions = true;
  layout.colors = description.has_colors;
  layout.classes = layout.building_ids = layout.confidences = description.has_labels;
  ply_ = std::make_unique<PlyPointWriter>(path_, layout, description.count,
                                          headerComments(description));
  written_ = 0;
}

void PlyWriter::write(const PointChunk& chunk) {
  if (!ply_)
    throw fileError(path_,
                    "PlyWriter::write needs an open file (not opened, committed, or a "
                    "write failed)");
  try {
    announced_->checkChunk(chunk, written_);
    // PlyPointWriter encodes a whole chunk before writing it: blocks of a few MiB stay in the CPU
    // cache (several times faster than whole chunks of a million points).
    for (std::size_t begin = 0; begin < chunk.size(); begin += kBlockPoints) {
      copyBlock(chunk, begin, std::min(chunk.size(), begin + kBlockPoints), block_);
      ply_->write(block_);
    }
    written_ += chunk.size();
  } catch (...) {
    // A failed write abandons the file: nothing will appear at the destination.
    ply_.reset();
    throw;
  }
}

void PlyWriter::commit() {
  if (!ply_)
    throw fileError(path_,
                    "PlyWriter::commit needs an open file (not opened, committed, or a "
                    "write failed)");
  try {
    announced_->checkComplete(written_);
    ply_->commit();
  } catch (...) {
    ply_.reset();
    throw;
  }
  ply_.reset();
}

}  // namespace aerial_lift
