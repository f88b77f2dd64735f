#include "aerial_lift/classify/point_features.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "aerial_lift/analytics/point_index.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr const char* kScaleFeatures[] = {"linearity",   "planarity",          "scattering", "omnivariance",
                                          "eigenentropy", "change_of_curvature", "verticality", "log_spread",
                                          "z_range",     "z_above_mean",        "radius"};
constexpr int kScaleFeatureCount = sizeof(kScaleFeatures) / sizeof(kScaleFeatures[0]);
constexpr const char* kColourFeatures[] = {"red", "green", "blue", "excess_green", "brightness"};
constexpr int kColourFeatureCount = sizeof(kColourFeatures) / sizeof(kColourFeatures[0]);

// The centroids of the occupied cells of a voxel grid. Written here rather than with PCL's VoxelGrid,
// which refuses grids whose cell count overflows a 32-bit index (a city at 0.5 m does).
std::vector<Eigen::Vector3d> voxelCentroids(const std::vector<Eigen::Vector3d>& positions, double voxel_m) {
  struct Sum {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::size_t count = 0;
  };
  std::unordered_map<std::uint64_t, Sum> cells;
  cells.reserve(positions.size() / 4 + 1);
  const auto key = [voxel_m](const Eigen::Vector3d& p) {
    const auto axis = [voxel_m](double v) {  // 21 bits an axis: ±1 048 576 cells
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_m)) + (1 << 20)) & 0x1fffff;
    };
    return axis(p.x()) | axis(p.y()) << 21 | axis(p.z()) << 42;
  };
  for (const Eigen::Vector3d& p : positions) {
    Sum& sum = cells[key(p)];
    sum.position += p;
    ++sum.count;
  }
  std::vector<Eigen::Vector3d> centroids;
  centroids.reserve(cells.size());
  for (const auto& [cell, sum] : cells) centroids.push_back(sum.position / static_cast<double>(sum.count));
  std::sort(centroids.begin(), centroids.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });  // an order that does not depend on the hash table's
  return centroids;
}

// The eigenvalue features of the neighbours' covariance (eigenvalues normalised to sum 1).
void neighbourhoodFeatures(const Eigen::Vector3d& point, const std::vector<Eigen::Vector3d>& cells,
                           const std::vector<std::size_t>& neighbours, const std::vector<double>& distances, float* out) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double z_min = point.z(), z_max = point.z();
  for (const std::size_t i : neighbours) {
    mean += cells[i];
    z_min = std::min(z_min, cells[i].z());
    z_max = std::max(z_max, cells[i].z());
  }
  mean /= static_cast<double>(std::max<std::size_t>(neighbours.size(), 1));
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const std::size_t i : neighbours) {
    const Eigen::Vector3d d = cells[i] - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(std::max<std::size_t>(neighbours.size(), 1));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  const Eigen::Vector3d values = solver.eigenvalues().cwiseMax(0.0);  // ascending
  const double sum = values.sum();
  constexpr double kTiny = 1e-12;
  const double e1 = values[2] / (sum + kTiny), e2 = values[1] / (sum + kTiny), e3 = values[0] / (sum + kTiny);
  const double entropy = -(e1 * std::log(e1 + kTiny) + e2 * std::log(e2 + kTiny) + e3 * std::log(e3 + kTiny));
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);
  out[0] = static_cast<float>((e1 - e2) / (e1 + kTiny));
  out[1] = static_cast<float>((e2 - e3) / (e1 + kTiny));
  out[2] = static_cast<float>(e3 / (e1 + kTiny));
  out[3] = static_cast<float>(std::cbrt(e1 * e2 * e3));
  out[4] = static_cast<float>(entropy);
  out[5] = static_cast<float>(e3);
  out[6] = static_cast<float>(1.0 - std::abs(normal.z()));
  out[7] = static_cast<float>(std::log(sum + kTiny));
  out[8] = static_cast<float>(z_max - z_min);
  out[9] = static_cast<float>(point.z() - mean.z());
  out[10] = static_cast<float>(distances.empty() ? 0.0 : distances.back());
}

}  // namespace

struct PointFeatureExtractor::Scale {
  explicit Scale(std::vector<Eigen::Vector3d> centroids) : cells(std::move(centroids)), index(cells) {}
  std::vector<Eigen::Vector3d> cells;
  PointIndex3d index;
};

std::vector<std::string> pointFeatureNames(const PointFeatureOptions& options) {
  std::vector<std::string> names = {"height_above_ground"};
  for (const double voxel : options.voxel_sizes_m) {
    char scale[32];
    std::snprintf(scale, sizeof scale, "@%gm", voxel);
    for (const char* name : kScaleFeatures) names.push_back(std::string(name) + scale);
  }
  if (options.colour)
    for (const char* name : kColourFeatures) names.emplace_back(name);
  return names;
}

PointFeatureExtractor::PointFeatureExtractor(const PointChunk& points, const PointFeatureOptions& options)
    : points_(points), options_(options), names_(pointFeatureNames(options)), ground_(points.positions, options.ground) {
  if (options.voxel_sizes_m.empty()) throw Error("point features: no neighbourhood scale");
  for (const double voxel : options.voxel_sizes_m)
    if (!(voxel > 0.0)) throw Error("point features: a voxel size must be positive");
  if (options.neighbours < 3 || options.neighbours > 256) throw Error("point features: neighbours must be 3..256");
  if (options.colour && points.colors.size() != points.size())
    throw Error("point features: colour features asked of a cloud without colours");
  for (const double voxel : options.voxel_sizes_m)
    scales_.push_back(std::make_unique<Scale>(voxelCentroids(points.positions, voxel)));
}

PointFeatureExtractor::~PointFeatureExtractor() = default;

void PointFeatureExtractor::computeRow(std::size_t point, float* row) const {
  thread_local std::vector<std::size_t> neighbours;
  thread_local std::vector<double> distances;
  const Eigen::Vector3d& p = points_.positions[point];
  *row++ = static_cast<float>(ground_.heightAbove(p));
  for (const auto& scale : scales_) {
    scale->index.nearest(p, static_cast<std::size_t>(options_.neighbours), neighbours, distances);
    neighbourhoodFeatures(p, scale->cells, neighbours, distances, row);
    row += kScaleFeatureCount;
  }
  if (options_.colour) {
    const Rgb8& c = points_.colors[point];
    const float r = c[0] / 255.0f, g = c[1] / 255.0f, b = c[2] / 255.0f;
    const float values[kColourFeatureCount] = {r, g, b, (2.0f * g - r - b) / 2.0f, (r + g + b) / 3.0f};
    std::copy(values, values + kColourFeatureCount, row);
  }
}

cv::Mat1f PointFeatureExtractor::features(const std::vector<std::size_t>& indices) const {
  cv::Mat1f out(static_cast<int>(indices.size()), static_cast<int>(featureCount()));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, indices.size(), 512), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      if (indices[i] >= points_.size()) throw Error("point features: point index out of range");
      computeRow(indices[i], out[static_cast<int>(i)]);
    }
  });
  return out;
}

cv::Mat1f PointFeatureExtractor::features(std::size_t begin, std::size_t end) const {
  std::vector<std::size_t> indices(end > begin ? end - begin : 0);
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = begin + i;
  return features(indices);
}

}  // namespace aerial_lift
