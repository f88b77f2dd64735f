#include "aerial_lift/scene/colmap_model_io.h"

#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

const char* extension(ColmapFormat format) { return format == ColmapFormat::Text ? ".txt" : ".bin"; }

bool hasAll(const fs::path& folder, ColmapFormat format) {
  for (const char* name : {"cameras", "images", "points3D"})
    if (!fs::exists(folder / (std::string(name) + extension(format)))) return false;
  return true;
}

}  // namespace

ColmapFormat detectColmapFormat(const fs::path& folder) {
  requireDirectory(folder);
  if (hasAll(folder, ColmapFormat::Binary)) return ColmapFormat::Binary;
  if (hasAll(folder, ColmapFormat::Text)) return ColmapFormat::Text;
  // Name the first missing file of the format that is partly present (text by default).
  const ColmapFormat partial =
      fs::exists(folder / "cameras.bin") || fs::exists(folder / "images.bin") ? ColmapFormat::Binary
                                                                              : ColmapFormat::Text;
  for (const char* name : {"cameras", "images", "points3D"}) {
    const fs::path file = folder / (std::string(name) + extension(partial));
    if (!fs::exists(file)) throw fileError(file, "not found (a COLMAP model needs cameras, images and points3D)");
  }
  throw fileError(folder, "no COLMAP model found");
}

SparseModel readSparseModel(const fs::path& folder) {
  return detectColmapFormat(folder) == ColmapFormat::Binary ? readSparseModelBinary(folder)
                                                            : readSparseModelText(folder);
}

void validateSparseModel(const SparseModel& model, const fs::path& folder, ColmapFormat format) {
  const std::string ext = extension(format);
  const fs::path cameras = folder / ("cameras" + ext);
  const fs::path images = folder / ("images" + ext);
  const fs::path points = folder / ("points3D" + ext);
  if (model.cameras.empty()) throw fileError(cameras, "the model has no cameras");
  if (model.images.empty()) throw fileError(images, "the model has no registered images");
  for (const auto& [id, camera] : model.cameras)
    if (const auto problem = camera.validationError(); !problem.empty()) throw fileError(cameras, problem);
  for (const auto& [id, image] : model.images) {
    const std::string label = "image " + std::to_string(id) + " (" + image.name + ")";
    if (!model.cameras.count(image.camera_id))
      throw fileError(images, label + " references camera " + std::to_string(image.camera_id) +
                                  ", which is not in " + cameras.filename().string());
    const bool finite = image.rotation.coeffs().allFinite() && image.translation.allFinite();
    if (!finite) throw fileError(images, label + " has a non-finite pose");
    if (image.rotation.norm() < 1e-9) throw fileError(images, label + " has a zero rotation quaternion");
    for (const auto& o : image.observations)
      if (!o.xy.allFinite()) throw fileError(images, label + " has a non-finite 2-D point");
  }
  for (const auto& [id, point] : model.points) {
    if (!point.xyz.allFinite())
      throw fileError(points, "point " + std::to_string(id) + " has a non-finite position");
    for (const auto& t : point.track) {
      const auto image = model.images.find(t.image_id);
      if (image == model.images.end())
        throw fileError(points, "the track of point " + std::to_string(id) + " references image " +
                                    std::to_string(t.image_id) + ", which is not in " +
                                    images.filename().string());
      if (t.point2D_index >= image->second.observations.size())
        throw fileError(points, "the track of point " + std::to_string(id) +
                                    " references 2-D point " + std::to_string(t.point2D_index) +
                                    " of image " + std::to_string(t.image_id) + ", which has only " +
                                    std::to_string(image->second.observations.size()));
    }
  }
}

}  // namespace aerial_lift
