#include "aerial_lift/cluster/mutual_reachability_mst.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/parallel.h"

namespace aerial_lift {
namespace {

PointMatrix randomPoints(int n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  PointMatrix points(n, dim);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) points(i, d) = uniform(rng);
  }
  return points;
}

// Small integer coordinates: many equal distances and equal mutual-reachability weights.
PointMatrix gridPoints(int n, int dim, int extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coordinate(0, extent);
  PointMatrix points(n, dim);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) points(i, d) = static_cast<float>(coordinate(rng));
  }
  return points;
}

double distance(const PointMatrix& points, int a, int b) {
  return (points.row(a).cast<double>() - points.row(b).cast<double>()).norm();
}

std::vector<double> bruteForceCoreDistances(const PointMatrix& points, int min_samples) {
  const int n = static_cast<int>(points.rows());
  std::vector<double> core(n);
  for (int i = 0; i < n; ++i) {
    std::vector<double> others;
    for (int j = 0; j < n; ++j) {
      if (j != i) others.push_back(distance(points, i, j));
    }
    std::sort(others.begin(), others.end());
    core[i] = others[std::min(min_samples, n - 1) - 1];
  }
  return core;
}

// Dense O(n^2) Prim: the weights of a minimum spanning tree, ascending.
std::vector<double> bruteForceMstWeights(const PointMatrix& points, int min_samples) {
  const int n = static_cast<int>(points.rows());
  const std::vector<double> core = bruteForceCoreDistances(points, min_samples);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<char> inside(n, 0);
  std::vector<double> weights;
  int current = 0;
  inside[0] = 1;
  for (int step = 1; step < n; ++step) {
    int next = -1;
    for (int j = 0; j < n; ++j) {
      if (inside[j]) continue;
      best[j] = std::min(best[j], std::max({core[current], core[j], distance(points, current, j)}));
      if (next < 0 || best[j] < best[next]) next = j;
    }
    weights.push_back(best[next]);
    inside[next] = 1;
    current = next;
  }
  std::sort(weights.begin(), weights.end());
  return weights;
}

void expectSpanningTree(const std::vector<MstEdge>& edges, int n) {
  ASSERT_EQ(static_cast<int>(edges.size()), n - 1);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  for (size_t i = 0; i < edges.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(edges[i - 1].weight, edges[i].weight);
    }
    const int a = find(edges[i].a);
    const int b = find(edges[i].b);
    ASSERT_NE(a, b) << "edge " << i << " closes a cycle";
    parent[a] = b;
  }
}

double totalWeight(const std::vector<MstEdge>& edges) {
  double total = 0.0;
  for (const MstEdge& edge : edges) total += edge.weight;
  return total;
}

TEST(CoreDistances, MatchBruteForce) {
  const PointMatrix points = randomPoints(200, 4, 1);
  for (const int min_samples : {1, 5, 17}) {
    const std::vector<float> core = coreDistances(points, min_samples);
    const std::vector<double> expected = bruteForceCoreDistances(points, min_samples);
    for (int i = 0; i < 200; ++i) EXPECT_NEAR(core[i], expected[i], 1e-5) << i;
  }
}

TEST(CoreDistances, MinSamplesIsClampedToTheOtherPoints) {
  const PointMatrix points = (PointMatrix(3, 1) << 0.0f, 1.0f, 3.0f).finished();
  const std::vector<float> core = coreDistances(points, 10);
  EXPECT_EQ(core, (std::vector<float>{3.0f, 2.0f, 3.0f}));
}

TEST(MutualReachabilityMst, TotalWeightEqualsBruteForcePrim) {
  for (const int min_samples : {1, 5, 20}) {
    const PointMatrix points = randomPoints(300, 3, 7 + min_samples);
    const std::vector<MstEdge> mst = mutualReachabilityMst(points, min_samples);
    expectSpanningTree(mst, 300);
    const std::vector<double> expected = bruteForceMstWeights(points, min_samples);
    EXPECT_NEAR(totalWeight(mst), std::accumulate(expected.begin(), expected.end(), 0.0), 1e-5)
        << "min_samples " << min_samples;
  }
}

TEST(MutualReachabilityMst, EdgeWeightsEqualBruteForceWithManyTies) {
  // Every minimum spanning tree has the same sorted weights, whichever ties it picked.
  for (const int min_samples : {1, 4, 12}) {
    const PointMatrix points = gridPoints(300, 2, 12, 3);
    const std::vector<MstEdge> mst = mutualReachabilityMst(points, min_samples);
    expectSpanningTree(mst, 300);
    const std::vector<double> expected = bruteForceMstWeights(points, min_samples);
    for (size_t i = 0; i < mst.size(); ++i) {
      ASSERT_NEAR(mst[i].weight, expected[i], 1e-5) << "edge " << i << ", min_samples "
                                                    << min_samples;
    }
  }
}

TEST(MutualReachabilityMst, WorksInEightDimensions) {
  const PointMatrix points = randomPoints(300, 8, 11);
  const std::vector<MstEdge> mst = mutualReachabilityMst(points, 8);
  expectSpanningTree(mst, 300);
  const std::vector<double> expected = bruteForceMstWeights(points, 8);
  EXPECT_NEAR(totalWeight(mst), std::accumulate(expected.begin(), expected.end(), 0.0), 1e-5);
}

TEST(MutualReachabilityMst, DuplicatePointsGiveZeroWeights) {
  PointMatrix points(500, 3);
  points.topRows(400).setConstant(2.5f);
  points.bottomRows(100).setConstant(-1.0f);
  const std::vector<MstEdge> mst = mutualReachabilityMst(points, 10);
  expectSpanningTree(mst, 500);
  for (size_t i = 0; i + 1 < mst.size(); ++i) EXPECT_EQ(mst[i].weight, 0.0f);
  EXPECT_FLOAT_EQ(mst.back().weight, 3.5f * std::sqrt(3.0f));
}

TEST(MutualReachabilityMst, IndependentOfThreadCount) {
  const PointMatrix points = gridPoints(2000, 3, 20, 5);
  setThreadCount(1);
  const std::vector<MstEdge> single = mutualReachabilityMst(points, 5);
  setThreadCount(2);
  const std::vector<MstEdge> parallel = mutualReachabilityMst(points, 5);
  setThreadCount(0);
  ASSERT_EQ(single.size(), parallel.size());
  for (size_t i = 0; i < single.size(); ++i) {
    EXPECT_EQ(single[i].a, parallel[i].a);
    EXPECT_EQ(single[i].b, parallel[i].b);
    EXPECT_EQ(single[i].weight, parallel[i].weight);
  }
}

TEST(MutualReachabilityMst, TrivialAndInvalidInput) {
  EXPECT_TRUE(mutualReachabilityMst(PointMatrix(0, 3), 5).empty());
  EXPECT_TRUE(mutualReachabilityMst(PointMatrix::Zero(1, 3), 5).empty());
  PointMatrix points = randomPoints(10, 3, 2);
  points(4, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(mutualReachabilityMst(points, 3), Error);
  EXPECT_THROW(coreDistances(randomPoints(10, 3, 2), 0), Error);
  EXPECT_THROW(coreDistances(PointMatrix(4, 0), 2), Error);
}

}  // namespace
}  // namespace aerial_lift
