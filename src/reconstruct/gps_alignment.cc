#include "aerial_lift/reconstruct/gps_alignment.h"

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/quantile.h"

namespace aerial_lift {
namespace {

// The spread of a point set across its principal line, relative to along it: 0 for collinear points.
double lineness(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d values = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();  // ascending
  return values(2) > 0 ? std::sqrt(values(1) / values(2)) : 0.0;
}

Similarity3 umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                    const std::vector<std::size_t>& subset) {
  Eigen::Matrix3Xd a(3, subset.size()), b(3, subset.size());
  for (std::size_t k = 0; k < subset.size(); ++k) a.col(k) = from[subset[k]], b.col(k) = to[subset[k]];
  const Eigen::Matrix4d m = Eigen::umeyama(a, b, true);
  Similarity3 s;
  s.scale = m.block<3, 3>(0, 0).col(0).norm();
  s.rotation = m.block<3, 3>(0, 0) / s.scale;
  s.translation = m.block<3, 1>(0, 3);
  return s;
}

}  // namespace

GpsAlignment alignToGps(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector3d>& enu,
                        const GpsAlignmentOptions& options) {
  const std::size_t n = model.size();
  if (n != enu.size()) throw Error("GPS alignment: " + std::to_string(n) + " camera centres for " + std::to_string(enu.size()) + " GPS positions");
  if (n < 3) throw Error("GPS alignment needs 3 registered photos with GPS at least, " + std::to_string(n) + " have it");
  constexpr double kMinLineness = 0.02;  // 2 m across for 100 m along
  if (lineness(enu) < kMinLineness)
    throw Error("the GPS positions of the photos lie on one line: the model's roll about it is unknown (fly a second "
                "line, or give ground control points)");

  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<std::size_t> any(0, n - 1);
  std::vector<std::size_t> best;
  const auto inliersOf = [&](const Similarity3& s) {
    std::vector<std::size_t> inliers;
    for (std::size_t i = 0; i < n; ++i)
      if ((s.apply(model[i]) - enu[i]).norm() <= options.inlier_threshold_m) inliers.push_back(i);
    return inliers;
  };
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    std::vector<std::size_t> sample = {any(random), any(random), any(random)};
    if (sample[0] == sample[1] || sample[0] == sample[2] || sample[1] == sample[2]) continue;
    std::vector<Eigen::Vector3d> picked = {enu[sample[0]], enu[sample[1]], enu[sample[2]]};
    if (lineness(picked) < kMinLineness) continue;
    const Similarity3 candidate = umeyama(model, enu, sample);
    if (!(candidate.scale > 0) || !candidate.translation.allFinite()) continue;
    std::vector<std::size_t> inliers = inliersOf(candidate);
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  if (best.size() < 3)
    throw Error("GPS alignment: no three photos agree within " + std::to_string(int(options.inlier_threshold_m)) +
                " m on a similarity (is the GPS of the photos plausible?)");
  // Refine on the consensus, then once more on its own inliers.
  GpsAlignment alignment;
  alignment.model_to_enu = umeyama(model, enu, best);
  std::vector<std::size_t> final_inliers = inliersOf(alignment.model_to_enu);
  if (final_inliers.size() >= 3) alignment.model_to_enu = umeyama(model, enu, final_inliers);
  alignment.inlier.assign(n, false);
  double horizontal = 0, vertical = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d error = alignment.model_to_enu.apply(model[i]) - enu[i];
    alignment.residual_m.push_back(error.norm());
    alignment.inlier[i] = error.norm() <= options.inlier_threshold_m;
    if (alignment.inlier[i]) horizontal += error.head<2>().squaredNorm(), vertical += error.z() * error.z(), ++count;
  }
  alignment.median_residual_m = quantile(alignment.residual_m, 0.5);
  alignment.rms_horizontal_m = std::sqrt(horizontal / std::max<std::size_t>(1, count));
  alignment.rms_vertical_m = std::sqrt(vertical / std::max<std::size_t>(1, count));
  return alignment;
}

}  // namespace aerial_lift
