#pragma once
// Synthetic clustering data with known answers (Gaussian blobs, two moons, uniform background)
// and the adjusted Rand index to compare a clustering with the truth.

#include <random>
#include <vector>

#include "aerial_lift/cluster/point_matrix.h"

namespace aerial_lift::testing {

struct LabelledPoints {
  PointMatrix points;
  std::vector<int> truth;  // -1 = background noise
};

// Blob b: `sizes[b]` Gaussian points of standard deviation `spreads[b]` around a random centre in
// [-box, box]^dim, centres at least `separation` apart; then `noise_count` uniform points in the box.
LabelledPoints gaussianBlobs(int dim, const std::vector<int>& sizes,
                             const std::vector<float>& spreads, float separation, float box,
                             int noise_count, std::mt19937& rng);

// Two interleaved half circles (as scikit-learn's make_moons) with Gaussian jitter.
LabelledPoints twoMoons(int per_moon, float jitter, std::mt19937& rng);

// 1 for identical partitions (whatever the label numbers), about 0 for chance agreement.
double adjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b);

// The entries of `values` at the indices where truth >= 0.
std::vector<int> withoutNoise(const std::vector<int>& values, const std::vector<int>& truth);

}  // namespace aerial_lift::testing
