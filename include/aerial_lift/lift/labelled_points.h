#pragma once
// The labelled dense cloud a run's `query` produces, RUN/points/labelled.ply: binary PLY with
// double x y z in the scene's local ENU frame (metres), float normals, uchar colour, uchar class
// (class-table id), uint building_id, uchar confidence. Exports and the building analysis read it.

#include <filesystem>

#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/pointcloud/ply_writer.h"

namespace aerial_lift {

class Run;

std::filesystem::path labelledPointsPath(const Run& run);
// A writer of `count` labelled points in chunks (normals and colours when the points carry them).
PlyPointWriter labelledPointsWriter(const std::filesystem::path& path, std::uint64_t count, bool normals, bool colors);
void writeLabelledPoints(const std::filesystem::path& path, const PointChunk& points);
// Error naming the file (and saying to run query) when it does not exist.
PointChunk readLabelledPoints(const std::filesystem::path& path);

}  // namespace aerial_lift
