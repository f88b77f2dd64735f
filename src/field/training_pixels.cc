#include "aerial_lift/field/training_pixels.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/field/pixel_region.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/sparse_depth.h"

namespace aerial_lift {

CameraRays::CameraRays(const Camera& camera) : width_(camera.width) {
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(std::size_t(camera.width) * camera.height);
  for (int r = 0; r < camera.height; ++r)
    for (int c = 0; c < camera.width; ++c) pixels.emplace_back(c + 0.5, r + 0.5);
  const std::vector<Eigen::Vector2d> normalized = camera.pixelsToNormalized(pixels);
  directions_.resize(normalized.size());
  for (std::size_t k = 0; k < normalized.size(); ++k)
    directions_[k] = Eigen::Vector3d(normalized[k].x(), normalized[k].y(), 1.0).normalized().cast<float>();
  cone_ = static_cast<float>(1.0 / std::max(camera.fx(), camera.fy()));
}

const CameraRays& CameraRayCache::get(const Camera& camera) {
  auto& table = tables_[camera.id];
  if (!table) table = std::make_unique<CameraRays>(camera);
  return *table;
}

Ray pixelRay(const View& view, const CameraRays& rays, int pixel, const SceneBox& box, float guide_z) {
  const Eigen::Vector3f& d = rays.direction(pixel);
  Ray ray;
  ray.origin = view.center;
  ray.direction = view.rotation.transpose() * d.cast<double>();
  ray.cone = rays.cone();
  if (guide_z > 0) ray.guide_t = guide_z / d.z();
  if (!clipRay(box, ray)) ray.t_near = ray.t_far = 0.0f;
  return ray;
}

TrainingPixels::TrainingPixels(const Scene& scene, const std::vector<const View*>& views,
                               const TrainingPixelsOptions& options)
    : views_(views) {
  std::size_t total = 0;
  for (const View* v : views) total += std::size_t(v->width()) * v->height();
  kept_fraction_ = std::min(1.0, double(options.memory_budget_bytes) / (double(total) * sizeof(Pixel)));
  const int stride = std::max(1, static_cast<int>(std::ceil(1.0 / kept_fraction_)));
  kept_fraction_ = 1.0 / stride;
  for (const View* v : views) view_rays_.push_back(&cache_.get(*v->camera));

  std::vector<std::vector<Pixel>> per_view(views.size());
  std::vector<int> mvs_views(views.size(), 0);
  Progress progress("load views", views.size(), "views");
  tbb::parallel_for(std::size_t(0), views.size(), [&](std::size_t index) {
    const View& view = *views[index];
    const cv::Mat3b rgb = scene.loadImage(view);
    const cv::Mat1f depth = options.depth ? scene.loadDepth(view) : cv::Mat1f();
    const cv::Mat1b labels = options.semantic ? options.semantic(view) : cv::Mat1b();
    std::vector<SparseDepthSample> sparse;
    if (options.depth && options.sparse_depth && depth.empty()) sparse = sparseDepthSamples(scene, view);
    const cv::Mat1f guide = sparse.empty() ? depth : sparseDepthGuide(sparse, view.width(), view.height());
    if (!depth.empty()) ++mvs_views[index];
    const cv::Mat1b in_region = !options.region ? cv::Mat1b()
                                : options.depth ? pixelsInRegion(view, *view_rays_[index], guide, *options.region)
                                                : pixelsInRegion(scene, view, *options.region);
    auto& out = per_view[index];
    const int n = view.width() * view.height();
    out.reserve(n / stride + 1 + sparse.size());
    const auto pixelAt = [&](int p) {
      const int r = p / view.width(), c = p % view.width();
      Pixel pixel;
      pixel.view = static_cast<std::uint32_t>(index);
      pixel.pixel = static_cast<std::uint32_t>(p);
      const cv::Vec3b& colour = rgb(r, c);
      for (int k = 0; k < 3; ++k) pixel.rgb[k] = colour[k];
      if (!depth.empty() && depth(r, c) > 0) pixel.depth_z = depth(r, c), pixel.depth_weight = 1.0f;
      if (!guide.empty()) pixel.guide_z = guide(r, c);
      if (!labels.empty()) pixel.label = labels(r, c);
      return pixel;
    };
    // The strided pixels and, in pixel order among them, every pixel with sparse depth.
    const auto withSparse = [](Pixel pixel, const SparseDepthSample& sample) {
      pixel.depth_z = sample.depth_z;
      pixel.depth_weight = sample.weight;
      return pixel;
    };
    const auto keep = [&](const Pixel& pixel) {
      const int p = static_cast<int>(pixel.pixel);
      if (in_region.empty() || in_region(p / view.width(), p % view.width()) != 0) out.push_back(pixel);
    };
    std::size_t next = 0;
    for (int p = static_cast<int>(index % stride); p < n; p += stride) {
      for (; next < sparse.size() && sparse[next].pixel < p; ++next)
        keep(withSparse(pixelAt(sparse[next].pixel), sparse[next]));
      if (next < sparse.size() && sparse[next].pixel == p) keep(withSparse(pixelAt(p), sparse[next++]));
      else keep(pixelAt(p));
    }
    for (; next < sparse.size(); ++next) keep(withSparse(pixelAt(sparse[next].pixel), sparse[next]));
    progress.advance();
  });
  for (auto& v : per_view) {
    for (const Pixel& p : v)
      if (p.depth_z > 0) depth_pixels_.push_back(static_cast<std::uint32_t>(pixels_.size() + (&p - v.data())));
    pixels_.insert(pixels_.end(), v.begin(), v.end());
  }
  for (int n : mvs_views) mvs_views_ += static_cast<std::size_t>(n);
  depth_share_ = hasDenseDepth() ? 0.0 : options.depth_share;
}

void TrainingPixels::sample(std::size_t count, std::mt19937_64& random, std::vector<std::uint32_t>& out) const {
  std::uniform_int_distribution<std::uint32_t> any(0, static_cast<std::uint32_t>(pixels_.size() - 1));
  out.resize(count);
  const std::size_t with_depth = depth_pixels_.empty() ? 0 : static_cast<std::size_t>(depth_share_ * count);
  std::uniform_int_distribution<std::size_t> any_depth(0, depth_pixels_.empty() ? 0 : depth_pixels_.size() - 1);
  for (std::size_t k = 0; k < count; ++k) out[k] = k < with_depth ? depth_pixels_[any_depth(random)] : any(random);
}

Ray TrainingPixels::ray(const Pixel& pixel, const SceneBox& box) const {
  return pixelRay(*views_[pixel.view], *view_rays_[pixel.view], static_cast<int>(pixel.pixel), box, pixel.guide_z);
}

float TrainingPixels::priorT(const Pixel& pixel) const {
  return pixel.depth_z > 0 ? pixel.depth_z / view_rays_[pixel.view]->direction(static_cast<int>(pixel.pixel)).z() : 0.0f;
}

const CameraRays& TrainingPixels::cameraRays(const Pixel& pixel) const { return *view_rays_[pixel.view]; }

}  // namespace aerial_lift
