#include "step_lines.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace aerial_lift {
namespace {

// At most this many lines between two regions.
constexpr std::size_t kMaxLines = 8;

Eigen::Vector2d principalDirection(const std::vector<Eigen::Vector2d>& samples) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : samples) mean += p;
  mean /= static_cast<double>(samples.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : samples) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  return solver.eigenvectors().col(1).normalized();
}

struct Band {
  std::size_t count = 0;
  double offset = 0.0;
};

// The densest band of width 2·tolerance across the direction's normal.
Band densestBand(const std::vector<Eigen::Vector2d>& samples, const Eigen::Vector2d& normal, double tolerance) {
  std::vector<double> offsets;
  offsets.reserve(samples.size());
  for (const Eigen::Vector2d& p : samples) offsets.push_back(normal.dot(p));
  std::sort(offsets.begin(), offsets.end());
  Band best;
  std::size_t end = 0;
  double sum = 0.0;
  for (std::size_t begin = 0; begin < offsets.size(); ++begin) {
    while (end < offsets.size() && offsets[end] <= offsets[begin] + 2 * tolerance) sum += offsets[end++];
    if (end - begin > best.count) best = {end - begin, sum / static_cast<double>(end - begin)};
    sum -= offsets[begin];
  }
  return best;
}

}  // namespace

std::vector<CutLine> fitStepLines(std::vector<Eigen::Vector2d> samples, const std::vector<Eigen::Vector2d>& directions,
                                  double tolerance, std::size_t min_samples) {
  std::vector<CutLine> lines;
  while (samples.size() >= std::max<std::size_t>(min_samples, 2) && lines.size() < kMaxLines) {
    std::vector<Eigen::Vector2d> candidates = directions;
    candidates.push_back(principalDirection(samples));
    Band best;
    Eigen::Vector2d best_normal = Eigen::Vector2d::UnitY();
    for (const Eigen::Vector2d& direction : candidates) {
      const Eigen::Vector2d normal = Eigen::Vector2d(-direction.y(), direction.x()).normalized();
      const Band band = densestBand(samples, normal, tolerance);
      if (band.count > best.count) best = band, best_normal = normal;
    }
    if (best.count < min_samples) break;
    lines.push_back({best.offset * best_normal, Eigen::Vector2d(best_normal.y(), -best_normal.x())});
    samples.erase(std::remove_if(samples.begin(), samples.end(),
                                 [&](const Eigen::Vector2d& p) { return std::abs(best_normal.dot(p) - best.offset) <= tolerance; }),
                  samples.end());
  }
  return lines;
}

}  // namespace aerial_lift
