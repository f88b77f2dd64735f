#pragma once
// The supervision the fields train on, gathered once from the training views: for each kept
// pixel its colour, its MVS depth as a distance along its ray, and its semantic label; rays are
// rebuilt on demand from per-camera direction tables (distortion included). A memory budget caps
// how many pixels are kept (an even subsample of every view), so large surveys still fit.

#include <cstdint>
#include <functional>
#include <memory>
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

// A ray through a pixel of a view (clipped to the box; mvs_t from `depth` when > 0).
Ray pixelRay(const View& view, const CameraRays& rays, int pixel, const SceneBox& box, float depth_z = 0.0f);

struct TrainingPixelsOptions {
  bool depth = true;
  // Semantic labels per view (class ids, 0 = unlabelled); empty function = no labels.
  std::function<cv::Mat1b(const View&)> semantic;
  std::size_t memory_budget_bytes = std::size_t(4) << 30;
};

class TrainingPixels {
 public:
  struct Pixel {
    std::uint32_t view = 0;   // index into views()
    std::uint32_t pixel = 0;  // row * width + column
    std::uint8_t rgb[3] = {0, 0, 0};
    std::uint8_t label = 0;
    float depth_z = 0.0f;     // MVS camera-frame depth in metres, 0 = none
  };

  TrainingPixels(const Scene& scene, const std::vector<const View*>& views, const TrainingPixelsOptions& options);

  const std::vector<const View*>& views() const { return views_; }
  std::size_t size() const { return pixels_.size(); }
  const Pixel& operator[](std::size_t k) const { return pixels_[k]; }
  // Fraction of each view's pixels kept (1 = all).
  double keptFraction() const { return kept_fraction_; }
  bool hasDepth() const { return has_depth_; }

  // `count` random pixels (indices into this set).
  void sample(std::size_t count, std::mt19937_64& random, std::vector<std::uint32_t>& out) const;
  Ray ray(const Pixel& pixel, const SceneBox& box) const;
  const CameraRays& cameraRays(const Pixel& pixel) const;

 private:
  std::vector<const View*> views_;
  std::vector<const CameraRays*> view_rays_;
  CameraRayCache cache_;
  std::vector<Pixel> pixels_;
  double kept_fraction_ = 1.0;
  bool has_depth_ = false;
};

}  // namespace aerial_lift
