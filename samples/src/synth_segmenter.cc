#include "aerial_lift/synth/synth_segmenter.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <set>

#include <Eigen/LU>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/scene/segmenter_protocol.h"
#include "aerial_lift/synth/city_json.h"
#include "aerial_lift/synth/label_noise.h"
#include "aerial_lift/synth/model_frame.h"
#include "aerial_lift/synth/renderer.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSide = 16384;

// The name without its extension, as Scene's view stems: labels go to OUT/<stem>.png.
std::string labelStem(const std::string& name) { return fs::path(name).replace_extension("").string(); }

// Checks what readSegmenterCameras leaves to its users: finite values, sizes we can allocate, a
// proper rotation and a unique relative file name per image that stays inside the folder.
void validateCameras(const std::vector<SegmenterCamera>& cameras, const fs::path& path) {
  if (cameras.empty()) throw fileError(path, "lists no images");
  std::set<std::string> stems;
  for (const SegmenterCamera& c : cameras) {
    const std::string which = "image \"" + c.name + "\"";
    const fs::path name(c.name);
    bool inside = !c.name.empty() && name.is_relative() && name.has_filename();
    for (const auto& part : name) inside &= part != ".." && part != ".";
    if (!inside) throw fileError(path, which + ": the name must be a relative file name inside the folder");
    if (!stems.insert(labelStem(c.name)).second) throw fileError(path, which + ": another image has the same stem");
    if (c.width > kMaxSide || c.height > kMaxSide)
      throw fileError(path, which + ": size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                                " exceeds " + std::to_string(kMaxSide));
    const bool finite = std::isfinite(c.fx) && std::isfinite(c.fy) && std::isfinite(c.cx) && std::isfinite(c.cy) &&
                        c.rotation.allFinite() && c.translation.allFinite();
    if (!finite) throw fileError(path, which + ": non-finite intrinsics or pose");
    const double orthogonality = (c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-4 || c.rotation.determinant() < 0)
      throw fileError(path, which + ": \"R\" is not a rotation matrix");
  }
}

}  // namespace

std::size_t runSyntheticSegmenter(const fs::path& scene, const fs::path& in, const fs::path& out) {
  const fs::path cameras_path = in / "cameras.json";
  requireReadableFile(cameras_path);
  const std::vector<SegmenterCamera> cameras = readSegmenterCameras(cameras_path);
  validateCameras(cameras, cameras_path);
  const City city = readCityJson(scene / "gt" / "city.json");
  const LabelNoiseModel noise = LabelNoiseModel::fromJsonFile(scene / "gt" / "noise.json");
  requireReadableFile(scene / "geo.json");
  const Georeference geo = Georeference::fromJsonFile(scene / "geo.json");
  std::error_code ec;
  fs::create_directories(out, ec);
  requireDirectory(out);

  std::vector<std::uint8_t> grey_flat(city.buildings.size() + 1, 0);
  for (const CityBuilding& b : city.buildings) grey_flat[b.id] = b.grey_roof && b.roof_shape == RoofShape::Flat;
  const CityRenderer renderer(city);
  Progress progress("synth-segment", cameras.size(), "images");
  tbb::parallel_for(std::size_t{0}, cameras.size(), [&](std::size_t k) {
    const SegmenterCamera& c = cameras[k];
    TraceCamera camera;
    camera.intrinsics = Camera::pinhole(1, c.width, c.height, c.fx, c.fy, c.cx, c.cy);
    modelPoseToEnu(geo.modelToEnuTransform(), CameraPose{c.rotation, c.translation}, camera.rotation, camera.center);
    const RayTable rays(camera.intrinsics, 1);
    const CityViewTruth truth = renderer.traceTruth(camera, rays);
    const std::uint64_t key = cameraNoiseKey(c.name, c.width, c.height, c.fx, c.fy, c.cx, c.cy, c.rotation, c.translation);
    const cv::Mat1b labels = simulateSemanticLabels(truth, grey_flat, noise, city.seed, key);
    const fs::path destination = out / (labelStem(c.name) + ".png");
    fs::create_directories(destination.parent_path());
    writeImage(destination, labels);
    progress.advance();
  });
  return cameras.size();
}

}  // namespace aerial_lift
