// COLMAP's binary model format (cameras.bin, images.bin, points3D.bin): reader. Counts are checked
// against the bytes left in the file before anything is allocated, so a corrupt count cannot
// exhaust memory.

#include "aerial_lift/core/binary_reader.h"
#include "aerial_lift/scene/colmap_model_io.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

void requireRoomFor(const BinaryReader& reader, std::uint64_t count, std::uint64_t min_bytes_each,
                    const std::string& what) {
  if (min_bytes_each > 0 && count > reader.remaining() / min_bytes_each)
    throw reader.error("corrupt or truncated: header announces " + std::to_string(count) + " " + what +
                       " but only " + std::to_string(reader.remaining()) + " bytes follow");
}

void readCameras(const fs::path& path, SparseModel& model) {
  BinaryReader reader(path);
  const auto count = reader.read<std::uint64_t>("number of cameras");
  requireRoomFor(reader, count, 4 + 4 + 8 + 8 + 3 * 8, "cameras");
  for (std::uint64_t i = 0; i < count; ++i) {
    Camera camera;
    camera.id = reader.read<std::uint32_t>("camera id");
    const int model_id = reader.read<std::int32_t>("camera model id");
    const auto kind = cameraModelFromId(model_id);
    if (!kind)
      throw reader.error("camera " + std::to_string(camera.id) + " uses camera model id " +
                         std::to_string(model_id) +
                         ", which is not supported (supported: SIMPLE_PINHOLE, PINHOLE, "
                         "SIMPLE_RADIAL, RADIAL, OPENCV)");
    camera.model = *kind;
    const auto width = reader.read<std::uint64_t>("camera width");
    const auto height = reader.read<std::uint64_t>("camera height");
    if (width > 1'000'000 || height > 1'000'000)
      throw reader.error("corrupt: camera " + std::to_string(camera.id) + " has size " +
                         std::to_string(width) + "x" + std::to_string(height));
    camera.width = static_cast<int>(width);
    camera.height = static_cast<int>(height);
    camera.params.resize(cameraModelParamCount(camera.model));
    for (double& p : camera.params) p = reader.read<double>("camera parameters");
    if (!model.cameras.emplace(camera.id, camera).second)
      throw reader.error("camera " + std::to_string(camera.id) + " appears twice");
  }
  if (reader.remaining() != 0) throw reader.error("corrupt: unexpected bytes after the last camera");
}

void readImages(const fs::path& path, SparseModel& model) {
  BinaryReader reader(path);
  const auto count = reader.read<std::uint64_t>("number of images");
  requireRoomFor(reader, count, 4 + 7 * 8 + 4 + 1 + 8, "images");
  for (std::uint64_t i = 0; i < count; ++i) {
    Image image;
    image.id = reader.read<std::uint32_t>("image id");
    double q[4], t[3];
    for (double& v : q) v = reader.read<double>("image rotation");
    for (double& v : t) v = reader.read<double>("image translation");
    image.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    image.translation = Eigen::Vector3d(t[0], t[1], t[2]);
    image.camera_id = reader.read<std::uint32_t>("image camera id");
    image.name = reader.readCString("image name");
    const auto observations = reader.read<std::uint64_t>("number of 2-D points");
    requireRoomFor(reader, observations, 24, "2-D points of image " + image.name);
    image.observations.resize(observations);
    for (auto& o : image.observations) {
      o.xy.x() = reader.read<double>("2-D point");
      o.xy.y() = reader.read<double>("2-D point");
      o.point3D_id = reader.read<std::uint64_t>("2-D point's 3-D point id");
    }
    if (!model.images.emplace(image.id, image).second)
      throw reader.error("image " + std::to_string(image.id) + " appears twice");
  }
  if (reader.remaining() != 0) throw reader.error("corrupt: unexpected bytes after the last image");
}

void readPoints(const fs::path& path, SparseModel& model) {
  BinaryReader reader(path);
  const auto count = reader.read<std::uint64_t>("number of 3-D points");
  requireRoomFor(reader, count, 8 + 3 * 8 + 3 + 8 + 8, "3-D points");
  for (std::uint64_t i = 0; i < count; ++i) {
    Point3D point;
    point.id = reader.read<std::uint64_t>("3-D point id");
    for (int k = 0; k < 3; ++k) point.xyz[k] = reader.read<double>("3-D point position");
    for (int k = 0; k < 3; ++k) point.color[k] = reader.read<std::uint8_t>("3-D point colour");
    point.error = reader.read<double>("3-D point error");
    const auto length = reader.read<std::uint64_t>("track length");
    requireRoomFor(reader, length, 8, "track elements of point " + std::to_string(point.id));
    point.track.resize(length);
    for (auto& t : point.track) {
      t.image_id = reader.read<std::uint32_t>("track image id");
      t.point2D_index = reader.read<std::uint32_t>("track 2-D point index");
    }
    if (!model.points.emplace(point.id, point).second)
      throw reader.error("point " + std::to_string(point.id) + " appears twice");
  }
  if (reader.remaining() != 0) throw reader.error("corrupt: unexpected bytes after the last point");
}

}  // namespace

SparseModel readSparseModelBinary(const fs::path& folder) {
  SparseModel model;
  readCameras(folder / "cameras.bin", model);
  readImages(folder / "images.bin", model);
  readPoints(folder / "points3D.bin", model);
  validateSparseModel(model, folder, ColmapFormat::Binary);
  return model;
}

}  // namespace aerial_lift
