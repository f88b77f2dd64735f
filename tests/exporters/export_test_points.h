#pragma once
// Labelled test points in the ENU frame and helpers the point and mesh export tests share.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "aerial_lift/exporters/point_writer.h"
#include "aerial_lift/pointcloud/point_source.h"

namespace aerial_lift::testing {

// `count` points of a city block in the ENU frame: a jittered 0.5 m lattice spread over about
// 1.2 km x 1.2 km (x and y in [-600, 600] m), z in [0, 60) m, coordinates with sub-millimetre
// digits; colours, the classes 0-4 of the default table in turn, building id = index + 1 (unique:
// it finds a point again after Draco reordered them) and confidences. Points are >= 0.3 m apart.
PointChunk labelledEnuPoints(std::size_t count);

// A description of `points` (their count and exact bounds) in `crs`.
PointSetDescription describePoints(const PointChunk& points, const Crs& crs,
                                   const ClassTable& classes);

// Writes `points` through `writer` to `path` in chunks of at most `chunk` points, then commits.
void writeInChunks(PointWriter& writer, const std::filesystem::path& path,
                   const PointSetDescription& description, const PointChunk& points,
                   std::size_t chunk);

// For each of `found`, the index of the point of `expected` within `tolerance` (per coordinate)
// of it; a test failure (and -1) where there is none or more than one.
std::vector<long> matchPoints(const std::vector<Eigen::Vector3d>& expected,
                              const std::vector<Eigen::Vector3d>& found, double tolerance);

// The message of the Error `action` throws; a test failure when it throws none.
std::string errorOf(const std::function<void()>& action);

// The names in a folder (none once every write left nothing behind).
std::vector<std::string> folderEntries(const std::filesystem::path& folder);

}  // namespace aerial_lift::testing
