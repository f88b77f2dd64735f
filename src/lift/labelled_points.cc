#include "aerial_lift/lift/labelled_points.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/pointcloud/ply_reader.h"

namespace aerial_lift {
namespace fs = std::filesystem;

fs::path labelledPointsPath(const Run& run) { return run.folder() / "points" / "labelled.ply"; }

PlyPointWriter labelledPointsWriter(const fs::path& path, std::uint64_t count, bool normals, bool colors) {
  fs::create_directories(path.parent_path());
  PlyLayout layout;
  layout.double_positions = true;
  layout.normals = normals;
  layout.colors = colors;
  layout.classes = layout.building_ids = layout.confidences = true;
  return PlyPointWriter(path, layout, count, {"aerial_lift labelled points, local ENU metres"});
}

void writeLabelledPoints(const fs::path& path, const PointChunk& points) {
  PlyPointWriter writer = labelledPointsWriter(path, points.size(), !points.normals.empty(), !points.colors.empty());
  writer.write(points);
  writer.commit();
}

PointChunk readLabelledPoints(const fs::path& path) {
  if (!fs::exists(path)) throw fileError(path, "not found (run aerial_lift query first)");
  PlyReader reader(path);
  if (!reader.hasProperty("class") || !reader.hasProperty("building_id"))
    throw fileError(path, "has no class and building_id properties: not a labelled cloud");
  return readAllPoints(reader);
}

}  // namespace aerial_lift
