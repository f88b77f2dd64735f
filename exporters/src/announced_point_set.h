#pragma once
// The PLY and Draco point writers' checks against the description they were opened with: announced
// attributes and known class ids in every chunk, exactly the announced count (recorded up front).

#include <array>
#include <cstdint>
#include <filesystem>

#include "aerial_lift/exporters/point_writer.h"

namespace aerial_lift {

class AnnouncedPointSet {
 public:
  AnnouncedPointSet() = default;
  // Throws fileError(path, ...) when a labelled set comes without its class table.
  AnnouncedPointSet(const std::filesystem::path& path, const PointSetDescription& description);

  // Before writing `chunk` after `written` points: throws fileError(path, ...) naming the missing
  // attribute, the first point whose class id the table lacks, or the overflow of the count.
  void checkChunk(const PointChunk& chunk, std::uint64_t written) const;
  // At commit: throws unless exactly the announced count was written.
  void checkComplete(std::uint64_t written) const;

 private:
  std::filesystem::path path_;
  std::uint64_t count_ = 0;
  bool colors_ = false;
  bool labels_ = false;
  std::array<bool, 256> known_classes_{};
};

}  // namespace aerial_lift
