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
  PointChunk all, chunk;
  while (reader.read(1 << 18, chunk)) {
    all.positions.insert(all.positions.end(), chunk.positions.begin(), chunk.positions.end());
    all.normals.insert(all.normals.end(), chunk.normals.begin(), chunk.normals.end());
    all.colors.insert(all.colors.end(), chunk.colors.begin(), chunk.colors.end());
    all.classes.insert(all.classes.end(), chunk.classes.begin(), chunk.classes.end());
    all.building_ids.insert(all.building_ids.end(), chunk.building_ids.begin(), chunk.building_ids.end());
    all.confidences.insert(all.confidences.end(), chunk.confidences.begin(), chunk.confidences.end());
  }
  return all;
}

}  // namespace aerial_lift
