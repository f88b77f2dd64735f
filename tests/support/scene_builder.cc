#include "scene_builder.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/pointcloud/ply_writer.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/sam_masks.h"

namespace aerial_lift::testing {
namespace fs = std::filesystem;

namespace {
constexpr double kAltitude = 50.0;
constexpr int kImages = 3;

// Nadir camera over (x, y): camera x = world x, camera y = -world y, camera z = -world z.
Image nadirImage(std::uint32_t id, std::uint32_t camera_id, double x, double y) {
  Eigen::Matrix3d rotation;
  rotation << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  Image image;
  image.id = id;
  image.camera_id = camera_id;
  image.name = "img_" + std::to_string(id) + ".png";
  image.rotation = Eigen::Quaterniond(rotation);
  image.translation = -rotation * Eigen::Vector3d(x, y, kAltitude);
  return image;
}
}  // namespace

SparseModel miniSceneModel() {
  SparseModel model;
  Camera pinhole = Camera::pinhole(1, kMiniWidth, kMiniHeight, 30, 30, 16, 12);
  Camera radial;
  radial.id = 2;
  radial.model = CameraModel::SimpleRadial;
  radial.width = kMiniWidth;
  radial.height = kMiniHeight;
  radial.params = {30, 16, 12, -0.05};
  model.cameras[1] = pinhole;
  model.cameras[2] = radial;
  for (int i = 0; i < kImages; ++i) {
    const std::uint32_t id = i + 1;
    model.images[id] = nadirImage(id, i == 2 ? 2 : 1, 10.0 * i, 0.0);
  }
  // Ground points seen by every image, with their observations.
  std::uint64_t next_id = 1;
  for (double gx : {2.0, 8.0, 12.0}) {
    for (double gy : {-5.0, 5.0}) {
      Point3D point;
      point.id = next_id++;
      point.xyz = {gx, gy, 0.0};
      point.color = {100, 120, 90};
      point.error = 0.5;
      for (auto& [image_id, image] : model.images) {
        const Camera& camera = model.cameras.at(image.camera_id);
        const Eigen::Vector3d c = image.rotationMatrix() * point.xyz + image.translation;
        const Eigen::Vector2d pixel = camera.normalizedToPixel(c.head<2>() / c.z());
        if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() >= kMiniWidth || pixel.y() >= kMiniHeight) continue;
        point.track.push_back({image_id, static_cast<std::uint32_t>(image.observations.size())});
        image.observations.push_back({pixel, point.id});
      }
      model.points[point.id] = point;
    }
  }
  // An observation without a 3-D point, as COLMAP writes them (-1).
  model.images[1].observations.push_back({{3.5, 4.5}, kInvalidPoint3DId});
  return model;
}

void writeMiniScene(const fs::path& root) {
  for (const char* dir : {"sparse", "images", "depth", "labels/semantic", "labels/sam"})
    fs::create_directories(root / dir);
  const SparseModel model = miniSceneModel();
  writeSparseModelText(model, root / "sparse");
  std::mt19937 random(7);
  for (const auto& [id, image] : model.images) {
    const std::string stem = fs::path(image.name).stem().string();
    cv::Mat3b rgb(kMiniHeight, kMiniWidth);
    cv::randu(rgb, cv::Scalar::all(0), cv::Scalar::all(255));
    writeRgbImage(root / "images" / image.name, rgb);
    writeColmapDepthMap(root / "depth" / (image.name + ".geometric.bin"),
                        cv::Mat1f(kMiniHeight, kMiniWidth, static_cast<float>(kAltitude)));
    cv::Mat1b classes(kMiniHeight, kMiniWidth, static_cast<unsigned char>(2));
    cv::rectangle(classes, cv::Rect(4, 4, 10, 8), cv::Scalar(1), cv::FILLED);
    cv::rectangle(classes, cv::Rect(20, 14, 4, 3), cv::Scalar(3), cv::FILLED);
    writeImage(root / "labels" / "semantic" / (stem + ".png"), classes);
    cv::Mat1w sam(kMiniHeight, kMiniWidth, static_cast<unsigned short>(0));
    cv::rectangle(sam, cv::Rect(4, 4, 10, 8), cv::Scalar(1), cv::FILLED);
    cv::rectangle(sam, cv::Rect(6, 6, 3, 3), cv::Scalar(2), cv::FILLED);  // nested rooftop mask
    cv::rectangle(sam, cv::Rect(20, 14, 4, 3), cv::Scalar(300), cv::FILLED);
    if (id == 1) writeImage(root / "labels" / "sam" / (stem + ".png"), sam);
    if (id == 2) {
      nlohmann::json masks = nlohmann::json::array();
      for (unsigned short mask_id : {1, 2, 300}) {
        const cv::Mat1b binary = sam == mask_id;
        masks.push_back({{"segmentation", {{"size", {kMiniHeight, kMiniWidth}}, {"counts", encodeCocoRle(binary)}}},
                         {"area", cv::countNonZero(binary)},
                         {"predicted_iou", 0.9}});
      }
      writeJsonFile(root / "labels" / "sam" / (stem + ".json"), masks);
    }
  }
  PointChunk dense;
  const int count = 200;
  dense.resize(count, true, true, false);
  std::uniform_real_distribution<double> u(-10, 30);
  for (int i = 0; i < count; ++i) {
    dense.positions[i] = {u(random), u(random) * 0.5, 0.0};
    dense.normals[i] = {0, 0, 1};
    dense.colors[i] = {90, 110, 80};
  }
  PlyLayout layout;
  layout.normals = layout.colors = true;
  PlyPointWriter ply(root / "dense.ply", layout, count);
  ply.write(dense);
  ply.commit();
  writeJsonFile(root / "geo.json",
                {{"origin", {{"lat", 22.5431}, {"lon", 113.9366}, {"height", 0.0}}},
                 {"model_to_enu",
                  {{"scale", 1.0},
                   {"rotation", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                   {"translation", {0, 0, 0}}}}});
}

}  // namespace aerial_lift::testing
