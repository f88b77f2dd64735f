#include "aerial_lift/field/held_out_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/quantile.h"
#include "aerial_lift/field/appearance_fitting.h"
#include "aerial_lift/field/field_renderer.h"
#include "aerial_lift/field/pixel_region.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/sparse_depth.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kFitPixels = 4096;  // left-half pixels the appearance code is fitted on
// PSNR is taken over every kStride-th pixel of every kStride-th row (an even subsample: rendering a
// whole photo on a CPU costs more than the estimate needs).
constexpr int kStride = 4;

double psnr(double squared_error, std::size_t values) {
  return -10.0 * std::log10(std::max(1e-12, squared_error / std::max<std::size_t>(1, values)));
}

Eigen::Vector3f colourAt(const cv::Mat3b& image, int pixel) {
  const cv::Vec3b& c = image(pixel / image.cols, pixel % image.cols);
  return Eigen::Vector3f(c[0], c[1], c[2]) / 255.0f;
}

double squaredError(const Eigen::Vector3f& rendered, const Eigen::Vector3f& truth) {
  return (rendered.cwiseMax(0.0f).cwiseMin(1.0f) - truth).squaredNorm();
}

// The appearance code of the training photo nearest to `view` (its camera centre; the same camera
// body first): the photo taken just before or after it, in the same light.
Eigen::VectorXf nearestTrainingCode(const Scene& scene, const TrainedFields& fields, const View& view) {
  std::map<std::string, int> code_of;
  for (std::size_t k = 0; k < fields.appearance_images.size(); ++k) code_of[fields.appearance_images[k]] = static_cast<int>(k);
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const View* train : scene.trainViews()) {
    const auto found = code_of.find(train->name);
    if (found == code_of.end()) continue;
    const double distance = (train->center - view.center).norm() + (train->camera == view.camera ? 0.0 : 1e9);
    if (distance < best_distance) best_distance = distance, best = found->second;
  }
  return fields.radiance->appearanceCode(best);  // -1 (none found): the mean code
}

}  // namespace

nlohmann::json evaluateHeldOutViews(const Scene& scene, const TrainedFields& fields, const std::optional<SceneBox>& region) {
  const std::vector<const View*> views = scene.testViews();
  if (views.empty()) return nlohmann::json::object();
  const FieldRenderer renderer(fields);
  const bool codes = fields.radiance->config().appearance_dims > 0;
  CameraRayCache cache;
  std::mt19937_64 random(7);
  double psnr_all = 0, psnr_right_mean = 0, psnr_right_fitted = 0, psnr_nearest = 0;
  std::vector<double> depth_errors;
  std::size_t evaluated = 0;
  Progress progress("held-out views", views.size(), "views");
  for (const View* view : views) {
    progress.advance();
    const cv::Mat3b image = scene.loadImage(*view);
    const CameraRays& table = cache.get(*view->camera);
    const int width = view->width(), height = view->height();
    const cv::Mat1b in_region = region ? pixelsInRegion(scene, *view, *region) : cv::Mat1b();
    const auto counts = [&](int pixel) { return in_region.empty() || in_region(pixel / width, pixel % width) != 0; };
    std::vector<int> chosen;  // the evaluated pixels
    for (int r = kStride / 2; r < height; r += kStride)
      for (int c = kStride / 2; c < width; c += kStride)
        if (counts(r * width + c)) chosen.push_back(r * width + c);
    std::vector<Ray> rays(chosen.size());
    for (std::size_t k = 0; k < chosen.size(); ++k) rays[k] = pixelRay(*view, table, chosen[k], fields.box);
    RayOutputs out;
    renderer.renderRays(rays, out);
    double all = 0, right = 0;
    std::size_t right_pixels = 0;
    std::vector<std::size_t> left, right_half;  // indices into `chosen`
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const double e = squaredError(out.rgb[k], colourAt(image, chosen[k]));
      all += e;
      if (chosen[k] % width >= width / 2) right += e, ++right_pixels, right_half.push_back(k);
      else left.push_back(k);
    }
    if (right_half.empty() || left.empty()) continue;  // the region misses a half of this photo
    ++evaluated;
    psnr_all += psnr(all, 3 * chosen.size());
    psnr_right_mean += psnr(right, 3 * right_pixels);
    if (codes) {
      RayOutputs nearest;
      renderer.renderRays(rays, nearest, nearestTrainingCode(scene, fields, *view));
      double nearest_error = 0;
      for (std::size_t k = 0; k < chosen.size(); ++k) nearest_error += squaredError(nearest.rgb[k], colourAt(image, chosen[k]));
      psnr_nearest += psnr(nearest_error, 3 * chosen.size());
      std::shuffle(left.begin(), left.end(), random);
      left.resize(std::min(left.size(), kFitPixels));
      std::vector<Ray> fit_rays;
      std::vector<Eigen::Vector3f> targets;
      for (std::size_t k : left) fit_rays.push_back(rays[k]), targets.push_back(colourAt(image, chosen[k]));
      const Eigen::VectorXf code = fitAppearanceCode(fields, fit_rays, targets);
      std::vector<Ray> right_rays;
      for (std::size_t k : right_half) right_rays.push_back(rays[k]);
      RayOutputs fitted;
      renderer.renderRays(right_rays, fitted, code);
      double e = 0;
      for (std::size_t k = 0; k < right_half.size(); ++k)
        e += squaredError(fitted.rgb[k], colourAt(image, chosen[right_half[k]]));
      psnr_right_fitted += psnr(e, 3 * right_half.size());
    }
    // The SfM points this photo sees, against the rendered depth at their pixels.
    const std::vector<SparseDepthSample> sfm = sparseDepthSamples(scene, *view);
    std::vector<Ray> sfm_rays;
    for (const SparseDepthSample& s : sfm) sfm_rays.push_back(pixelRay(*view, table, s.pixel, fields.box));
    RayOutputs at_points;
    renderer.renderRays(sfm_rays, at_points, {}, RenderContent::kGeometryOnly);
    for (std::size_t k = 0; k < sfm.size(); ++k)
      if (at_points.opacity[k] >= 0.5f && counts(sfm[k].pixel))
        depth_errors.push_back(std::abs(at_points.t[k] * table.direction(sfm[k].pixel).z() - sfm[k].depth_z));
  }
  progress.finish();
  if (evaluated == 0) return nlohmann::json::object();
  const double n = static_cast<double>(evaluated);
  return {{"views", evaluated},
          {"psnr_mean_code", psnr_all / n},
          {"psnr_right_half_mean_code", psnr_right_mean / n},
          {"psnr_right_half_fitted_code", codes ? nlohmann::json(psnr_right_fitted / n) : nlohmann::json(nullptr)},
          {"psnr_nearest_code", codes ? nlohmann::json(psnr_nearest / n) : nlohmann::json(nullptr)},
          {"sfm_depth_points", depth_errors.size()},
          {"sfm_depth_error_median_m", quantile(depth_errors, 0.5)},
          {"sfm_depth_error_p90_m", quantile(depth_errors, 0.9)}};
}

}  // namespace aerial_lift
