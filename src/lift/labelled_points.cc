#include "aerial_lift/lift/labelled_points.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/pointcloud/ply_writer.h"

namespace aerial_lift {
namespace fs = std::filesystem;

fs::path labelledPointsPath(const Run& run) { return run.folder() / "points" / "labelled.ply"; }

void writeLabelledPoints(const fs::path& path, const PointChunk& points) {
  fs::create_directories(path.parent_path());
  PlyLayout layout;
  layout.double_positions = true;
  layout.normals = !points.normals.empty();
  layout.colors = !points.colors.empty();
  layout.classes = layout.building_ids = layout.confidences = true;
  PlyPointWriter writer(path, layout, points.size(), {"aerial_lift labelled points, local ENU metres"});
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
