#include "aerial_lift/scene/sparse_depth.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

std::vector<SparseDepthSample> sparseDepthSamples(const Scene& scene, const View& view, const SparseDepthOptions& options) {
  const SparseModel& model = scene.model();
  const auto image = model.images.find(view.image_id);
  if (image == model.images.end()) return {};
  std::unordered_map<int, SparseDepthSample> by_pixel;
  for (const Observation& observation : image->second.observations) {
    if (observation.point3D_id == kInvalidPoint3DId) continue;
    const auto found = model.points.find(observation.point3D_id);
    if (found == model.points.end()) continue;
    const Point3D& point = found->second;
    if (point.track.size() < 2 || !(point.error <= options.max_error_px)) continue;
    const Eigen::Vector3d camera = view.toCamera(scene.georeference().modelToEnu(point.xyz));
    if (!(camera.z() > 0)) continue;
    const Eigen::Vector2d pixel = view.camera->normalizedToPixel(camera.head<2>() / camera.z());
    const int column = static_cast<int>(std::floor(pixel.x())), row = static_cast<int>(std::floor(pixel.y()));
    if (column < 0 || row < 0 || column >= view.width() || row >= view.height()) continue;
    const double track = std::min(1.0, double(point.track.size() - 1) / std::max(1, options.full_weight_track - 1));
    const double error = point.error / options.error_scale_px;
    SparseDepthSample sample{row * view.width() + column, static_cast<float>(camera.z()),
                             static_cast<float>(track * std::exp(-0.5 * error * error))};
    auto [slot, inserted] = by_pixel.try_emplace(sample.pixel, sample);
    if (!inserted && sample.weight > slot->second.weight) slot->second = sample;
  }
  std::vector<SparseDepthSample> samples;
  samples.reserve(by_pixel.size());
  for (const auto& [pixel, sample] : by_pixel) samples.push_back(sample);
  std::sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.pixel < b.pixel; });
  return samples;
}

cv::Mat1f sparseDepthGuide(const std::vector<SparseDepthSample>& samples, int width, int height) {
  cv::Mat1f guide(height, width, 0.0f);
  if (samples.empty()) return guide;
  constexpr double kSamplesPerCell = 4.0;
  const int cell = std::clamp(static_cast<int>(std::lround(std::sqrt(kSamplesPerCell * width * height / samples.size()))), 8, 64);
  const int columns = (width + cell - 1) / cell, rows = (height + cell - 1) / cell;
  std::vector<std::vector<float>> depths(static_cast<std::size_t>(columns * rows));
  for (const SparseDepthSample& s : samples)
    depths[static_cast<std::size_t>((s.pixel / width) / cell * columns + (s.pixel % width) / cell)].push_back(s.depth_z);
  // Median per cell, then a breadth-first fill of the empty cells from their filled neighbours.
  std::vector<float> coarse(depths.size(), 0.0f);
  std::vector<int> frontier;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    if (depths[k].empty()) continue;
    std::nth_element(depths[k].begin(), depths[k].begin() + depths[k].size() / 2, depths[k].end());
    coarse[k] = depths[k][depths[k].size() / 2];
    frontier.push_back(static_cast<int>(k));
  }
  while (!frontier.empty()) {
    std::vector<int> next;
    for (int k : frontier) {
      const int r = k / columns, c = k % columns;
      for (const auto [dr, dc] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        const int nr = r + dr, nc = c + dc;
        if (nr < 0 || nc < 0 || nr >= rows || nc >= columns || coarse[nr * columns + nc] > 0) continue;
        coarse[nr * columns + nc] = coarse[k];
        next.push_back(nr * columns + nc);
      }
    }
    frontier.swap(next);
  }
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) guide(r, c) = coarse[(r / cell) * columns + c / cell];
  return guide;
}

}  // namespace aerial_lift
