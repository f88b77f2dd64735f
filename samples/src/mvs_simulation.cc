#include "aerial_lift/synth/mvs_simulation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_set>

#include <opencv2/imgproc.hpp>

#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {
namespace {

struct Projection {
  Eigen::Vector2d pixel;
  double depth;
  int col, row;
};

std::optional<Projection> project(const MvsView& view, const Eigen::Vector3d& point) {
  const Eigen::Vector3d x = view.rotation * (point - view.center);
  if (x.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector2d pixel = view.camera->normalizedToPixel({x.x() / x.z(), x.y() / x.z()});
  const int col = static_cast<int>(std::floor(pixel.x())), row = static_cast<int>(std::floor(pixel.y()));
  if (col < 0 || row < 0 || col >= view.camera->width || row >= view.camera->height) return std::nullopt;
  return Projection{pixel, x.z(), col, row};
}

Eigen::Vector3d lift(const MvsView& view, int col, int row, double depth) {
  const Eigen::Vector2f& n = view.rays->centre(col, row);
  return view.center + depth * (view.rotation.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0));
}

// Views ranked by how close their look-at points (optical axis ∩ z = 0) lie to view i's.
std::vector<std::vector<int>> neighbourViews(const std::vector<MvsView>& views, std::size_t count) {
  std::vector<Eigen::Vector2d> look_at;
  for (const MvsView& v : views) {
    const Eigen::Vector3d axis = v.rotation.row(2).transpose();
    const double t = axis.z() < -1e-3 ? -v.center.z() / axis.z() : 1e3;
    look_at.push_back((v.center + t * axis).head<2>());
  }
  std::vector<std::vector<int>> neighbours(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::vector<int> order;
    for (std::size_t j = 0; j < views.size(); ++j)
      if (j != i) order.push_back(static_cast<int>(j));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return (look_at[a] - look_at[i]).squaredNorm() < (look_at[b] - look_at[i]).squaredNorm();
    });
    if (order.size() > count) order.resize(count);
    neighbours[i] = std::move(order);
  }
  return neighbours;
}

Rgb8 pixelColor(const cv::Mat3b& image, int col, int row) {
  const cv::Vec3b c = image(row, col);
  return {c[0], c[1], c[2]};
}

struct VoxelHash {
  std::size_t operator()(const Eigen::Vector3i& v) const {
    return static_cast<std::size_t>(hashKey({static_cast<std::uint64_t>(v.x()), static_cast<std::uint64_t>(v.y()),
                                             static_cast<std::uint64_t>(v.z())}));
  }
};

cv::Mat1f textureMeasure(const cv::Mat3b& image) {
  cv::Mat1f grey;
  cv::Mat1b grey8;
  cv::cvtColor(image, grey8, cv::COLOR_RGB2GRAY);
  grey8.convertTo(grey, CV_32F);
  cv::Mat1f gx, gy;
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(grey, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  cv::Mat1f magnitude = cv::abs(gx) + cv::abs(gy);
  cv::Mat1f mean;
  cv::blur(magnitude, mean, cv::Size(7, 7));
  return mean;
}

}  // namespace

cv::Mat1f simulateMvsDepth(const cv::Mat1f& true_depth, const cv::Mat3b& image, std::uint64_t key,
                           const MvsDepthNoise& noise) {
  const int width = true_depth.cols, height = true_depth.rows;
  // Occlusion edges: the far side of a depth step that a smooth surface would not make (a large
  // second difference), where matching fails against the occluder.
  cv::Mat1b edges = cv::Mat1b::zeros(height, width);
  auto at = [&](int x, int y) { return true_depth(std::clamp(y, 0, height - 1), std::clamp(x, 0, width - 1)); };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float d = true_depth(y, x);
      if (d <= 0) continue;
      const float limit = static_cast<float>(noise.edge_jump) * d;
      if (2 * d - at(x - 1, y) - at(x + 1, y) > limit || 2 * d - at(x, y - 1) - at(x, y + 1) > limit)
        edges(y, x) = 255;
    }
  const cv::Mat1f texture = textureMeasure(image);
  cv::Mat1f depth(height, width);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      KeyedRandom rng(hashKey({key, static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) + x}));
      const float d = true_depth(y, x);
      const bool hole = d <= 0 || edges(y, x) || texture(y, x) < noise.min_texture || rng.bernoulli(noise.dropout);
      depth(y, x) = hole ? 0.0f : static_cast<float>(d * (1.0 + noise.relative_sigma * rng.normal()));
    }
  return depth;
}

std::vector<SparsePoint> simulateSparsePoints(const std::vector<MvsView>& views, int points_per_view,
                                              std::uint64_t seed, double pixel_sigma) {
  std::vector<std::vector<SparsePoint>> per_view(views.size());
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t i) {
    const MvsView& view = views[i];
    const int width = view.camera->width, height = view.camera->height;
    const cv::Mat1f texture = textureMeasure(view.image);
    // Candidates: random pixels, the most textured of them kept (as a feature detector would).
    KeyedRandom rng(hashKey(seed, RandomStream::SparsePoints, {i}));
    std::vector<std::pair<float, int>> candidates;
    for (int k = 0; k < 6 * points_per_view; ++k) {
      const int col = rng.uniformInt(0, width - 1), row = rng.uniformInt(0, height - 1);
      if (view.true_depth(row, col) > 0) candidates.push_back({-texture(row, col), row * width + col});
    }
    std::stable_sort(candidates.begin(), candidates.end());
    std::unordered_set<int> used;
    for (const auto& [score, index] : candidates) {
      if (static_cast<int>(per_view[i].size()) >= points_per_view) break;
      if (!used.insert(index).second) continue;
      const int col = index % width, row = index / width;
      SparsePoint point;
      point.position = lift(view, col, row, view.true_depth(row, col));
      point.color = pixelColor(view.image, col, row);
      for (std::size_t j = 0; j < views.size(); ++j) {
        const auto projection = project(views[j], point.position);
        if (!projection) continue;
        const float seen = views[j].true_depth(projection->row, projection->col);
        if (seen <= 0 || std::abs(seen - projection->depth) > 0.01 * projection->depth + 0.05) continue;
        KeyedRandom jitter(hashKey(seed, RandomStream::SparsePoints, {i, static_cast<std::uint64_t>(index), j}));
        const Eigen::Vector2d noise(pixel_sigma * jitter.normal(), pixel_sigma * jitter.normal());
        point.observations.push_back({static_cast<int>(j), projection->pixel + noise});
        point.error += noise.norm();
      }
      if (point.observations.size() < 2) continue;
      point.error /= static_cast<double>(point.observations.size());
      per_view[i].push_back(std::move(point));
    }
  });
  std::vector<SparsePoint> points;
  for (auto& list : per_view)
    for (auto& p : list) points.push_back(std::move(p));
  return points;
}

std::vector<DensePoint> fuseDenseCloud(const std::vector<MvsView>& views, int stride, double voxel,
                                       std::uint64_t seed, double outlier_fraction) {
  const std::vector<std::vector<int>> neighbours = neighbourViews(views, 8);
  std::vector<std::vector<DensePoint>> per_view(views.size());
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t i) {
    const MvsView& view = views[i];
    const int width = view.camera->width, height = view.camera->height;
    KeyedRandom offsets(hashKey(seed, RandomStream::DenseCloud, {i}));
    const int ox = offsets.uniformInt(0, stride - 1), oy = offsets.uniformInt(0, stride - 1);
    for (int row = oy; row < height; row += stride)
      for (int col = ox; col < width; col += stride) {
        const float depth = view.mvs_depth(row, col);
        if (depth <= 0) continue;
        const Eigen::Vector3d point = lift(view, col, row, depth);
        bool agreed = false;
        for (int j : neighbours[i]) {
          const auto projection = project(views[j], point);
          if (!projection) continue;
          const float other = views[j].mvs_depth(projection->row, projection->col);
          if (other > 0 && std::abs(other - projection->depth) < 0.01 * projection->depth) {
            agreed = true;
            break;
          }
        }
        if (!agreed) continue;
        KeyedRandom rng(hashKey(seed, RandomStream::DenseCloud, {i, static_cast<std::uint64_t>(row * width + col)}));
        const cv::Vec3f n = view.normals(row, col);
        const Eigen::Vector3f normal =
            (Eigen::Vector3f(n[0], n[1], n[2]) +
             0.05f * Eigen::Vector3f(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                                     static_cast<float>(rng.normal())))
                .normalized();
        per_view[i].push_back({point, normal, pixelColor(view.image, col, row), view.classes(row, col),
                               view.buildings(row, col)});
      }
  });
  std::vector<DensePoint> cloud;
  std::unordered_set<Eigen::Vector3i, VoxelHash> occupied;
  for (std::size_t i = 0; i < per_view.size(); ++i)
    for (std::size_t k = 0; k < per_view[i].size(); ++k) {
      const DensePoint& p = per_view[i][k];
      const Eigen::Vector3i cell = (p.position / voxel).array().floor().cast<int>();
      if (!occupied.insert(cell).second) continue;
      cloud.push_back(p);
      KeyedRandom rng(hashKey(seed, RandomStream::DenseCloud, {i, k, 1}));
      if (!rng.bernoulli(outlier_fraction)) continue;
      // A flying point off the surface.
      DensePoint outlier = p;
      Eigen::Vector3d offset(rng.normal(), rng.normal(), rng.normal());
      outlier.position += offset.normalized() * rng.uniform(1.0, 8.0);
      outlier.normal = Eigen::Vector3f(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                                       static_cast<float>(rng.normal()))
                           .normalized();
      outlier.semantic_class = 0;
      outlier.building_id = 0;
      cloud.push_back(outlier);
    }
  return cloud;
}

}  // namespace aerial_lift
