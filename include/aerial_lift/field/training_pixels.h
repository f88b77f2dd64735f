#pragma once
// The supervision the fields train on, gathered once from the training views: for each kept
// pixel its colour, its depth prior as a distance along its ray — MVS depth, or for a view without
// it the sparse depth of the SfM points it sees (sparse_depth.h), with their weights — and its
// semantic label; rays are rebuilt on demand from per-camera direction tables (distortion
// included). A memory budget caps how many pixels are kept (an even subsample of every view, and
// every pixel with sparse depth), so large surveys still fit.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "aerial_lift/field/ray_marcher.h"
#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

class Scene;
struct View;
struct Camera;

// Unit ray directions in the camera frame through every pixel centre of one camera.
class CameraRays {
 public:
  explicit CameraRays(const Camera& camera);
  const Eigen::Vector3f& direction(int pixel) const { return directions_[pixel]; }
  float cone() const { return cone_; }
  int width() const { return width_; }

 private:
  int width_ = 0;
  std::vector<Eigen::Vector3f> directions_;
  float cone_ = 0.0f;
};

// Shared direction tables, one per camera.
class CameraRayCache {
 public:
  const CameraRays& get(const Camera& camera);

 private:
  std::unordered_map<std::uint32_t, std::unique_ptr<CameraRays>> tables_;
};

// A ray through a pixel of a view (clipped to the box; guide_t from the camera-frame `guide_z` when > 0).
Ray pixelRay(const View& view, const CameraRays& rays, int pixel, const SceneBox& box, float guide_z = 0.0f);

struct TrainingPixelsOptions {
  bool depth = true;
  // Views without MVS depth take the sparse depth of the SfM tracks.
  bool sparse_depth = true;
  // Where few pixels have depth (sparse depth), this share of every batch is drawn from them, so that
  // the depth prior acts in every step.
  double depth_share = 0.25;
  // Semantic labels per view (class ids, 0 = unlabelled); empty function = no labels.
  std::function<cv::Mat1b(const View&)> semantic;
  std::size_t memory_budget_bytes = std::size_t(4) << 30;
  // A block's box (pixel_region.h): only the pixels whose surface lies in it are kept; empty: all.
  std::optional<SceneBox> region;
};

class TrainingPixels {
 public:
  struct Pixel {
    std::uint32_t view = 0;   // index into views()
    std::uint32_t pixel = 0;  // row * width + column
    std::uint8_t rgb[3] = {0, 0, 0};
    std::uint8_t label = 0;
    float depth_z = 0.0f;       // camera-frame depth prior in metres, 0 = none
    float depth_weight = 0.0f;  // its weight: 1 for MVS depth, 0..1 for sparse depth
    float guide_z = 0.0f;       // camera-frame depth the ray's samples gather around (sparseDepthGuide), 0 = none
  };

  TrainingPixels(const Scene& scene, const std::vector<const View*>& views, const TrainingPixelsOptions& options);

  const std::vector<const View*>& views() const { return views_; }
  std::size_t size() const { return pixels_.size(); }
  const Pixel& operator[](std::size_t k) const { return pixels_[k]; }
  // Fraction of each view's pixels kept (1 = all).
  double keptFraction() const { return kept_fraction_; }
  bool hasDepth() const { return !depth_pixels_.empty(); }
  // Whether the depth comes from MVS depth maps (dense) rather than only the SfM tracks (sparse).
  bool hasDenseDepth() const { return mvs_views_ > 0; }

  // `count` random pixels (indices into this set); with sparse depth, depth_share of them among the
  // pixels with depth.
  void sample(std::size_t count, std::mt19937_64& random, std::vector<std::uint32_t>& out) const;
  // The pixel's ray, guided by its guide depth.
  Ray ray(const Pixel& pixel, const SceneBox& box) const;
  // Its depth prior as a distance along the ray (0 = none).
  float priorT(const Pixel& pixel) const;
  const CameraRays& cameraRays(const Pixel& pixel) const;

 private:
  std::vector<const View*> views_;
  std::vector<const CameraRays*> view_rays_;
  CameraRayCache cache_;
  std::vector<Pixel> pixels_;
  std::vector<std::uint32_t> depth_pixels_;  // indices of the pixels with depth
  double kept_fraction_ = 1.0;
  double depth_share_ = 0.0;
  std::size_t mvs_views_ = 0;  // views with an MVS depth map
};

}  // namespace aerial_lift
