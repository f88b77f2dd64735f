#include "aerial_lift/cluster/condensed_tree.h"

#include <gtest/gtest.h>

#include <limits>

#include "aerial_lift/cluster/cluster_selection.h"
#include "aerial_lift/cluster/hdbscan.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

using Edge = CondensedTree::Edge;

void expectEdges(const CondensedTree& tree, const std::vector<Edge>& expected) {
  ASSERT_EQ(tree.edges.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(tree.edges[i].parent, expected[i].parent) << "row " << i;
    EXPECT_EQ(tree.edges[i].child, expected[i].child) << "row " << i;
    EXPECT_DOUBLE_EQ(tree.edges[i].lambda, expected[i].lambda) << "row " << i;
    EXPECT_EQ(tree.edges[i].child_size, expected[i].child_size) << "row " << i;
  }
}

// 1-D points 0, 1, 2, 4 | 10, 11, 12 | 30 with min_samples 1 (core distance = distance to the
// nearest other point: 1 1 1 2 | 1 1 1 | 18), min_cluster_size 3. Worked by hand:
// mutual-reachability MST: 0-1, 1-2, 4-5, 5-6 at 1; 2-3 at 2; 3-4 at 6; 6-7 at 18.
// Condensed: the root (8) sheds point 7 at 1/18, splits at 1/6 into A = {0..3} (cluster 9) and
// B = {4,5,6} (cluster 10); A sheds point 3 at 1/2, the rest at 1; B's points all leave at 1.
// Stabilities: A (1/2 - 1/6) + 3 (1 - 1/6) = 17/6, B 3 (1 - 1/6) = 5/2, the root 1/18 + 7/6.
// Excess of mass selects A and B; point 3's membership is (1/2) / 1.
PointMatrix handExample() {
  return (PointMatrix(8, 1) << 0, 1, 2, 4, 10, 11, 12, 30).finished();
}

TEST(CondensedTree, HandExampleFromItsSpanningTree) {
  const std::vector<MstEdge> mst = {{0, 1, 1}, {1, 2, 1}, {4, 5, 1}, {5, 6, 1},
                                    {2, 3, 2}, {3, 4, 6}, {6, 7, 18}};
  const CondensedTree tree = condenseTree(8, mst, 3);
  EXPECT_EQ(tree.point_count, 8);
  expectEdges(tree, {{8, 7, 1.0 / 18, 1},
                     {8, 9, 1.0 / 6, 4},
                     {8, 10, 1.0 / 6, 3},
                     {9, 3, 0.5, 1},
                     {10, 4, 1, 1},
                     {10, 5, 1, 1},
                     {10, 6, 1, 1},
                     {9, 0, 1, 1},
                     {9, 1, 1, 1},
                     {9, 2, 1, 1}});
}

TEST(CondensedTree, HandExampleThroughHdbscan) {
  HdbscanOptions options;
  options.min_cluster_size = 3;
  options.min_samples = 1;
  const std::vector<MstEdge> mst = mutualReachabilityMst(handExample(), 1);
  ASSERT_EQ(mst.size(), 7u);
  EXPECT_FLOAT_EQ(mst[4].weight, 2.0f);
  EXPECT_FLOAT_EQ(mst[5].weight, 6.0f);
  EXPECT_FLOAT_EQ(mst[6].weight, 18.0f);

  const HdbscanResult result = hdbscan(handExample(), options);
  EXPECT_EQ(result.cluster_count, 2);
  EXPECT_EQ(result.labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, -1}));
  EXPECT_EQ(result.probabilities, (std::vector<float>{1, 1, 1, 0.5f, 1, 1, 1, 0}));

  // The root (stability 11/9) loses to its children (17/6 + 5/2) even when it may be chosen.
  options.allow_single_cluster = true;
  EXPECT_EQ(hdbscan(handExample(), options).labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, -1}));
}

TEST(CondensedTree, EpsilonMergesClustersSplitBelowIt) {
  // A and B split at distance 6 < epsilon 7; their parent is the root, so they stay apart unless
  // a single cluster is allowed; then the root is the one cluster and keeps the points that stay
  // beyond lambda 1/7 (all but the outlier).
  HdbscanOptions options;
  options.min_cluster_size = 3;
  options.min_samples = 1;
  options.cluster_selection_epsilon = 7.0;
  EXPECT_EQ(hdbscan(handExample(), options).labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, -1}));
  options.allow_single_cluster = true;
  const HdbscanResult single = hdbscan(handExample(), options);
  EXPECT_EQ(single.cluster_count, 1);
  EXPECT_EQ(single.labels, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, -1}));
  options.cluster_selection_epsilon = 5.0;  // below the split: both clusters again
  EXPECT_EQ(hdbscan(handExample(), options).cluster_count, 2);
}

TEST(CondensedTree, EqualDistanceMergesAreOneSplit) {
  // -3 | 0 1 2 | 5 6 7 with min_samples 1: the outlier, A and B all join at distance 3. Read as
  // one three-way split, A and B become clusters and the outlier leaves the root, whichever
  // order the equal-weight edges come in.
  const CondensedTree tree =
      condenseTree(7, {{1, 2, 1}, {2, 3, 1}, {4, 5, 1}, {5, 6, 1}, {0, 1, 3}, {3, 4, 3}}, 3);
  expectEdges(tree, {{7, 0, 1.0 / 3, 1},
                     {7, 8, 1.0 / 3, 3},
                     {7, 9, 1.0 / 3, 3},
                     {8, 1, 1, 1},
                     {8, 2, 1, 1},
                     {8, 3, 1, 1},
                     {9, 4, 1, 1},
                     {9, 5, 1, 1},
                     {9, 6, 1, 1}});
  const CondensedTree reordered =
      condenseTree(7, {{1, 2, 1}, {2, 3, 1}, {4, 5, 1}, {5, 6, 1}, {3, 4, 3}, {0, 1, 3}}, 3);
  EXPECT_EQ(selectClusters(reordered, false, 0.0).labels,
            (std::vector<int>{-1, 0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(selectClusters(tree, false, 0.0).labels, (std::vector<int>{-1, 0, 0, 0, 1, 1, 1}));
}

TEST(CondensedTree, RejectsWhatIsNotASortedSpanningTree) {
  EXPECT_THROW(condenseTree(3, {{0, 1, 1}}, 2), Error);
  EXPECT_THROW(condenseTree(3, {{0, 1, 2}, {1, 2, 1}}, 2), Error);
  EXPECT_THROW(condenseTree(3, {{0, 1, 1}, {1, 0, 2}}, 2), Error);
  EXPECT_THROW(condenseTree(3, {{0, 1, 1}, {1, 3, 2}}, 2), Error);
  EXPECT_THROW(condenseTree(3, {{0, 1, 1}, {1, 2, 2}}, 1), Error);
}

TEST(ClusterSelection, AllowSingleClusterKeepsPointsThatStayLongest) {
  // Five points leave the root one by one, then four together at the largest lambda: with
  // allow_single_cluster the root is the cluster and only those four are members (as in the
  // reference); without it there is no cluster.
  CondensedTree tree;
  tree.point_count = 9;
  for (int p = 0; p < 5; ++p) tree.edges.push_back({9, p, 0.1 * (p + 1), 1});
  for (int p = 5; p < 9; ++p) tree.edges.push_back({9, p, 1.0, 1});
  EXPECT_EQ(selectClusters(tree, false, 0.0).cluster_count, 0);
  const HdbscanResult single = selectClusters(tree, true, 0.0);
  EXPECT_EQ(single.cluster_count, 1);
  EXPECT_EQ(single.labels, (std::vector<int>{-1, -1, -1, -1, -1, 0, 0, 0, 0}));
  EXPECT_EQ(single.probabilities, (std::vector<float>{0, 0, 0, 0, 0, 1, 1, 1, 1}));
}

}  // namespace
}  // namespace aerial_lift
