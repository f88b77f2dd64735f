#include "aerial_lift/field/scene_box.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/quantile.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kSamples = 200000;  // reservoir of points the percentiles are taken from
constexpr double kHorizontalMargin = 0.05;
constexpr double kAboveHighestRoof = 10.0;
constexpr double kBelowLowestGround = 2.0;
constexpr std::size_t kSfmMinTrack = 3;
constexpr double kSfmMaxErrorPx = 2.0;
// The ground the photos see: rays along each image border that point down at least this steeply
// (sine of the angle below the horizon), met within this many camera heights above the ground.
constexpr double kMinDownwardSine = 0.25;
constexpr double kMaxReachInHeights = 3.0;
constexpr int kBorderSamplesPerSide = 8;

// Uniform sample of the scene's surface points in ENU: the dense cloud when there is one, else
// pixels of the MVS depth maps back-projected, else the SfM points.
std::vector<Eigen::Vector3d> sampleSurfacePoints(const Scene& scene) {
  std::vector<Eigen::Vector3d> reservoir;
  std::mt19937_64 random(1);
  std::uint64_t seen = 0;
  auto offer = [&](const Eigen::Vector3d& p) {
    ++seen;
    if (reservoir.size() < kSamples) {
      reservoir.push_back(p);
    } else {
      const std::uint64_t k = std::uniform_int_distribution<std::uint64_t>(0, seen - 1)(random);
      if (k < kSamples) reservoir[k] = p;
    }
  };
  if (scene.hasDensePoints()) {
    auto source = scene.openDensePoints();
    PointChunk chunk;
    while (source->read(1 << 16, chunk))
      for (const auto& p : chunk.positions) offer(p);
  } else {
    for (const View& view : scene.views()) {
      const cv::Mat1f depth = scene.loadDepth(view);
      if (depth.empty()) continue;
      for (int r = 0; r < depth.rows; r += 4)
        for (int c = 0; c < depth.cols; c += 4) {
          const float z = depth(r, c);
          if (z <= 0) continue;
          const Eigen::Vector2d xy = view.camera->pixelToNormalized({c + 0.5, r + 0.5});
          offer(view.center + view.rotation.transpose() * (Eigen::Vector3d(xy.x(), xy.y(), 1.0) * z));
        }
    }
  }
  // Without MVS (a CPU-only reconstruction): the structure-from-motion points seen from 3 photos.
  if (reservoir.empty())
    for (const auto& [id, point] : scene.model().points)
      if (point.track.size() >= kSfmMinTrack && point.error <= kSfmMaxErrorPx) offer(scene.georeference().modelToEnu(point.xyz));
  if (reservoir.size() < 100)
    throw fileError(scene.root(), "too few surface points (dense cloud, MVS depth or SfM points) to bound the scene");
  return reservoir;
}

// Grows the box horizontally over where the border rays of every photo meet the ground plane
// `ground_z`: a survey's edge photos see ground beyond its surface points (the SfM points of a CPU
// reconstruction stop where fewer than three photos overlap), and a field whose box ends there
// paints that ground onto the box's walls.
void extendOverGroundSeen(const Scene& scene, double ground_z, SceneBox& box) {
  for (const View& view : scene.views()) {
    const double height = view.center.z() - ground_z;
    if (height <= 0) continue;
    const double w = view.width(), h = view.height();
    for (int k = 0; k <= kBorderSamplesPerSide; ++k) {
      const double f = static_cast<double>(k) / kBorderSamplesPerSide;
      for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(f * w, 0), Eigen::Vector2d(f * w, h), Eigen::Vector2d(0, f * h),
                                           Eigen::Vector2d(w, f * h)}) {
        const Eigen::Vector2d xy = view.camera->pixelToNormalized(pixel);
        const Eigen::Vector3d direction = (view.rotation.transpose() * Eigen::Vector3d(xy.x(), xy.y(), 1.0)).normalized();
        if (-direction.z() < kMinDownwardSine) continue;
        const double reach = height / -direction.z();
        if (reach > kMaxReachInHeights * height) continue;
        const Eigen::Vector3d ground = view.center + reach * direction;
        for (int a = 0; a < 2; ++a) box.min[a] = std::min(box.min[a], ground[a]), box.max[a] = std::max(box.max[a], ground[a]);
      }
    }
  }
}

}  // namespace

bool SceneBox::clip(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double& t_near,
                    double& t_far) const {
  t_near = 0.0;
  t_far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(direction[a]) < 1e-12) {
      if (origin[a] < min[a] || origin[a] > max[a]) return false;
      continue;
    }
    double t0 = (min[a] - origin[a]) / direction[a], t1 = (max[a] - origin[a]) / direction[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_far > t_near;
}

SceneBox SceneBox::fromScene(const Scene& scene) {
  const std::vector<Eigen::Vector3d> points = sampleSurfacePoints(scene);
  std::vector<double> values(points.size());
  SceneBox box;
  for (int a = 0; a < 2; ++a) {
    for (std::size_t i = 0; i < points.size(); ++i) values[i] = points[i][a];
    const double low = quantile(values, 0.005), high = quantile(values, 0.995);
    const double margin = kHorizontalMargin * (high - low);
    box.min[a] = low - margin;
    box.max[a] = high + margin;
  }
  for (std::size_t i = 0; i < points.size(); ++i) values[i] = points[i].z();
  const double lowest_ground = quantile(values, 0.005);
  box.min.z() = lowest_ground - kBelowLowestGround;
  box.max.z() = quantile(values, 0.999) + kAboveHighestRoof;
  extendOverGroundSeen(scene, lowest_ground, box);
  return box;
}

nlohmann::json SceneBox::toJson() const {
  return {{"min", {min.x(), min.y(), min.z()}}, {"max", {max.x(), max.y(), max.z()}}};
}

SceneBox SceneBox::fromJson(const nlohmann::json& json) {
  SceneBox box;
  for (int a = 0; a < 3; ++a) {
    box.min[a] = json.at("min").at(a).get<double>();
    box.max[a] = json.at("max").at(a).get<double>();
  }
  return box;
}

}  // namespace aerial_lift
