#pragma once
// A block of points as every point reader produces and every point writer consumes them, so that
// clouds of any size stream through the tool in chunks (structure of arrays; an attribute vector is
// either empty, meaning "absent", or as long as `positions`).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

using Rgb8 = std::array<std::uint8_t, 3>;

struct PointChunk {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Rgb8> colors;
  std::vector<std::uint8_t> classes;        // ids of the scene's class table (0 = unlabelled)
  std::vector<std::uint32_t> building_ids;  // 0 = no building
  std::vector<std::uint8_t> confidences;    // 0..255 (max softmax * 255)

  std::size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  void clear();
  void resize(std::size_t count, bool normals, bool colors, bool labels);
  // Appends every attribute array of `other` to this one's (the caller keeps them consistent).
  void append(const PointChunk& other);
  // Points [begin, end) with every attribute this chunk carries.
  PointChunk slice(std::size_t begin, std::size_t end) const;
};

class PointSource;
// The whole of `source` in one chunk, read in pieces of `piece` points.
PointChunk readAllPoints(PointSource& source, std::size_t piece = std::size_t{1} << 18);

}  // namespace aerial_lift
