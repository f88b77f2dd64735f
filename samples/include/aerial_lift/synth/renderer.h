#pragma once
// Renders views of a synthetic city by ray tracing: per pixel, a ray through the pixel centre
// gives the exact ground truth (camera-frame depth, class, building id, surface, part, normal)
// and samples_per_side² stratified jittered rays give the anti-aliased shaded colour. Rays follow
// the camera's lens model (distortion included, via Camera::pixelsToNormalized). Rows run in
// parallel (TBB); every pixel depends only on its own rays, so results do not depend on threads.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "aerial_lift/scene/camera.h"
#include "aerial_lift/synth/city.h"
#include "aerial_lift/synth/ray_tracer.h"

namespace aerial_lift {

// A camera to trace: COLMAP intrinsics and the pose in ENU metres (x_cam = R (x_enu − centre)).
struct TraceCamera {
  Camera intrinsics;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

// Normalised image-plane coordinates of every ray of a camera: per pixel its centre, then
// samples_per_side² stratified samples jittered inside their strata (a fixed pattern).
class RayTable {
 public:
  RayTable(const Camera& camera, int samples_per_side);
  int width() const { return width_; }
  int height() const { return height_; }
  int samplesPerPixel() const { return samples_; }
  const Eigen::Vector2f& centre(int col, int row) const { return rays_[index(col, row)]; }
  const Eigen::Vector2f& sample(int col, int row, int s) const { return rays_[index(col, row) + 1 + s]; }

 private:
  std::size_t index(int col, int row) const {
    return (static_cast<std::size_t>(row) * width_ + col) * static_cast<std::size_t>(samples_ + 1);
  }
  int width_ = 0, height_ = 0, samples_ = 0;
  std::vector<Eigen::Vector2f> rays_;
};

// Ground truth of one view; pixels whose ray escapes have depth 0 and class 0.
struct CityViewTruth {
  cv::Mat1f depth;      // camera-frame z, ENU metres
  cv::Mat1b classes;    // class ids (synth_class)
  cv::Mat1w buildings;  // building ids, 0 = none
  cv::Mat1b surfaces;   // SurfaceKind (ground zones resolved)
  cv::Mat1i parts;      // rooftop structure index / tree id / car id, 0 = none
  cv::Mat3f normals;    // unit ENU normals facing the camera
};

struct CityRendering {
  cv::Mat3b rgb;
  CityViewTruth truth;
};

class CityRenderer {
 public:
  // Builds the meshes of `city` (which must outlive the renderer) and their ray-tracing scene.
  explicit CityRenderer(const City& city);

  const City& city() const { return city_; }
  const RayTracer& tracer() const { return tracer_; }

  // Ground truth only (one ray per pixel).
  CityViewTruth traceTruth(const TraceCamera& camera, const RayTable& rays) const;
  // Ground truth and the shaded, anti-aliased 8-bit sRGB image.
  CityRendering render(const TraceCamera& camera, const RayTable& rays) const;

 private:
  struct Sample;
  Sample traceSample(const TraceCamera& camera, const Eigen::Vector2f& normalized) const;
  Eigen::Vector3f shade(const Sample& sample) const;
  void traceRows(const TraceCamera& camera, const RayTable& rays, CityViewTruth& truth, cv::Mat3b* rgb) const;

  const City& city_;
  RayTracer tracer_;
  Eigen::Vector3d sun_;
};

}  // namespace aerial_lift
