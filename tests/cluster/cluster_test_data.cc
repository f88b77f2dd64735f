#include "cluster_test_data.h"

#include <cmath>
#include <map>
#include <utility>

namespace aerial_lift::testing {

LabelledPoints gaussianBlobs(int dim, const std::vector<int>& sizes,
                             const std::vector<float>& spreads, float separation, float box,
                             int noise_count, std::mt19937& rng) {
  std::uniform_real_distribution<float> uniform(-box, box);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<Eigen::VectorXf> centres;
  while (centres.size() < sizes.size()) {
    Eigen::VectorXf centre(dim);
    for (int d = 0; d < dim; ++d) centre[d] = uniform(rng);
    bool far = true;
    for (const Eigen::VectorXf& other : centres) far = far && (centre - other).norm() >= separation;
    if (far) centres.push_back(centre);
  }
  int total = noise_count;
  for (const int size : sizes) total += size;
  LabelledPoints result;
  result.points.resize(total, dim);
  int row = 0;
  for (size_t b = 0; b < sizes.size(); ++b) {
    for (int i = 0; i < sizes[b]; ++i, ++row) {
      for (int d = 0; d < dim; ++d) result.points(row, d) = centres[b][d] + spreads[b] * normal(rng);
      result.truth.push_back(static_cast<int>(b));
    }
  }
  for (; row < total; ++row) {
    for (int d = 0; d < dim; ++d) result.points(row, d) = uniform(rng);
    result.truth.push_back(-1);
  }
  return result;
}

LabelledPoints twoMoons(int per_moon, float jitter, std::mt19937& rng) {
  std::normal_distribution<float> normal(0.0f, jitter);
  LabelledPoints result;
  result.points.resize(2 * per_moon, 2);
  const float pi = 3.14159265f;
  for (int i = 0; i < per_moon; ++i) {
    const float t = pi * static_cast<float>(i) / static_cast<float>(per_moon - 1);
    result.points.row(i) << std::cos(t) + normal(rng), std::sin(t) + normal(rng);
    result.points.row(per_moon + i) << 1.0f - std::cos(t) + normal(rng),
        0.5f - std::sin(t) + normal(rng);
  }
  result.truth.assign(per_moon, 0);
  result.truth.resize(2 * per_moon, 1);
  return result;
}

double adjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b) {
  const auto pairs = [](double count) { return count * (count - 1.0) / 2.0; };
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> rows, columns;
  for (size_t i = 0; i < a.size(); ++i) {
    ++joint[{a[i], b[i]}];
    ++rows[a[i]];
    ++columns[b[i]];
  }
  double index = 0.0, row_sum = 0.0, column_sum = 0.0;
  for (const auto& entry : joint) index += pairs(entry.second);
  for (const auto& entry : rows) row_sum += pairs(entry.second);
  for (const auto& entry : columns) column_sum += pairs(entry.second);
  const double expected = row_sum * column_sum / pairs(static_cast<double>(a.size()));
  const double maximum = 0.5 * (row_sum + column_sum);
  if (maximum == expected) return 1.0;
  return (index - expected) / (maximum - expected);
}

std::vector<int> withoutNoise(const std::vector<int>& values, const std::vector<int>& truth) {
  std::vector<int> result;
  for (size_t i = 0; i < values.size(); ++i) {
    if (truth[i] >= 0) result.push_back(values[i]);
  }
  return result;
}

}  // namespace aerial_lift::testing
