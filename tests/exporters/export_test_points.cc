#include "export_test_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift::testing {

PointChunk labelledEnuPoints(std::size_t count) {
  // Lattice cells visited in a scrambled order (multiplication by a number prime to the cell
  // count), so that consecutive points, and thus chunks, spread over the whole block.
  constexpr std::size_t kSide = 2400;  // 0.5 m cells over 1200 m
  constexpr std::size_t kCells = kSide * kSide;
  constexpr std::size_t kStride = 1'234'577;  // no factor shared with kCells = 2^10 3^2 5^4
  PointChunk chunk;
  chunk.resize(count, false, true, true);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t cell = (i * kStride) % kCells;
    const double jitter_x = 0.1 * std::sin(1.7 * i), jitter_y = 0.1 * std::cos(2.3 * i);
    chunk.positions[i] = {-600.0 + 0.5 * (cell % kSide) + 0.25 + jitter_x + 0.000123,
                          -600.0 + 0.5 * (cell / kSide) + 0.25 + jitter_y + 0.000456,
                          std::fmod(0.0173 * i, 60.0) + 0.000789};
    chunk.colors[i] = {static_cast<std::uint8_t>(i % 256), static_cast<std::uint8_t>((7 * i) % 256),
                       static_cast<std::uint8_t>(255 - i % 256)};
    chunk.classes[i] = static_cast<std::uint8_t>(i % 5);
    chunk.building_ids[i] = static_cast<std::uint32_t>(i + 1);
    chunk.confidences[i] = static_cast<std::uint8_t>((i * 37) % 256);
  }
  return chunk;
}

PointSetDescription describePoints(const PointChunk& points, const Crs& crs,
                                   const ClassTable& classes) {
  PointSetDescription description;
  description.count = points.size();
  for (const Eigen::Vector3d& p : points.positions) description.bounds.extend(p);
  description.has_colors = !points.colors.empty();
  description.has_labels = !points.classes.empty();
  description.crs = crs;
  description.classes = &classes;
  description.software = "aerial_lift " AERIAL_LIFT_VERSION;
  return description;
}

void writeInChunks(PointWriter& writer, const std::filesystem::path& path,
                   const PointSetDescription& description, const PointChunk& points,
                   std::size_t chunk) {
  writer.open(path, description);
  for (std::size_t begin = 0; begin < points.size(); begin += chunk)
    writer.write(points.slice(begin, std::min(points.size(), begin + chunk)));
  writer.commit();
}

std::vector<long> matchPoints(const std::vector<Eigen::Vector3d>& expected,
                              const std::vector<Eigen::Vector3d>& found, double tolerance) {
  std::vector<std::size_t> by_x(expected.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return expected[a].x() < expected[b].x(); });
  std::vector<long> matches;
  for (std::size_t f = 0; f < found.size(); ++f) {
    const Eigen::Vector3d& p = found[f];
    auto at = std::lower_bound(by_x.begin(), by_x.end(), p.x() - tolerance,
                               [&](std::size_t i, double x) { return expected[i].x() < x; });
    long match = -1;
    int candidates = 0;
    for (; at != by_x.end() && expected[*at].x() <= p.x() + tolerance; ++at)
      if ((expected[*at] - p).cwiseAbs().maxCoeff() <= tolerance) {
        match = static_cast<long>(*at);
        ++candidates;
      }
    if (candidates != 1) {
      ADD_FAILURE() << "point " << f << " at (" << p.transpose() << ") has " << candidates
                    << " points within " << tolerance << " m";
      match = -1;
    }
    matches.push_back(match);
  }
  return matches;
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error thrown";
  return {};
}

std::vector<std::string> folderEntries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace aerial_lift::testing
