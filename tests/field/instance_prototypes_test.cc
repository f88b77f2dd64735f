// Building prototypes of a contrastive instance field: centroids and extents from clusters, the
// spatially gated nearest-centroid id, and their JSON form.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/field/instance_prototypes.h"

namespace aerial_lift {
namespace {

// Two clusters with 2-D embeddings near (0,0) and (1,1): the first on a roof around x,y = (0..10, 0..10),
// the second on one around (100..110, 0..10); one noise point far away.
struct TwoBuildings {
  PointMatrix embeddings{5, 2};
  std::vector<Eigen::Vector2d> xy{{0, 0}, {10, 10}, {100, 0}, {110, 10}, {500, 500}};
  std::vector<int> labels{0, 0, 1, 1, -1};
  TwoBuildings() { embeddings << 0.1f, -0.1f, -0.1f, 0.1f, 1.1f, 0.9f, 0.9f, 1.1f, 5.0f, 5.0f; }
};

TEST(InstancePrototypes, CentroidAndGrownExtentOfEachCluster) {
  const TwoBuildings b;
  const InstancePrototypes prototypes = InstancePrototypes::fromClusters(b.embeddings, b.xy, b.labels, 2.0);
  ASSERT_EQ(prototypes.size(), 2u);
  EXPECT_EQ(prototypes.dimensions(), 2);
  const float first[] = {0.0f, 0.0f}, second[] = {1.0f, 1.0f};
  // Inside the first roof (with its 2 m margin) the first centroid wins; the second roof's
  // embedding there still goes to the only prototype whose extent holds the point.
  EXPECT_EQ(prototypes.id(first, {5, 5}), 1u);
  EXPECT_EQ(prototypes.id(first, {-1.5, 11.5}), 1u);
  EXPECT_EQ(prototypes.id(second, {5, 5}), 1u);
  EXPECT_EQ(prototypes.id(second, {105, 5}), 2u);
  // Beyond every extent (the noise point's place too) there is no building id.
  EXPECT_EQ(prototypes.id(first, {-2.5, 5}), 0u);
  EXPECT_EQ(prototypes.id(second, {500, 500}), 0u);
}

TEST(InstancePrototypes, OverlappingExtentsTakeTheNearestCentroid) {
  PointMatrix embeddings(4, 1);
  embeddings << 0.0f, 0.0f, 1.0f, 1.0f;
  const std::vector<Eigen::Vector2d> xy{{0, 0}, {10, 10}, {5, 5}, {15, 15}};
  const InstancePrototypes prototypes = InstancePrototypes::fromClusters(embeddings, xy, {0, 0, 1, 1}, 0.0);
  const float near_first[] = {0.4f}, near_second[] = {0.6f};
  EXPECT_EQ(prototypes.id(near_first, {7, 7}), 1u);
  EXPECT_EQ(prototypes.id(near_second, {7, 7}), 2u);
}

TEST(InstancePrototypes, JsonRoundTripKeepsEveryAnswer) {
  const TwoBuildings b;
  const InstancePrototypes prototypes = InstancePrototypes::fromClusters(b.embeddings, b.xy, b.labels, 2.0);
  const InstancePrototypes read =
      InstancePrototypes::fromJson(nlohmann::json::parse(prototypes.toJson().dump()), 2);
  ASSERT_EQ(read.size(), prototypes.size());
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(5, 5), Eigen::Vector2d(105, 5), Eigen::Vector2d(50, 5)})
    for (const float* e : {b.embeddings.row(0).data(), b.embeddings.row(2).data()})
      EXPECT_EQ(read.id(e, xy), prototypes.id(e, xy));
}

TEST(InstancePrototypes, MalformedInputIsAnError) {
  const TwoBuildings b;
  EXPECT_THROW(InstancePrototypes::fromClusters(b.embeddings, {{0, 0}}, b.labels, 2.0), Error);
  const nlohmann::json json = InstancePrototypes::fromClusters(b.embeddings, b.xy, b.labels, 2.0).toJson();
  EXPECT_THROW(InstancePrototypes::fromJson(json, 3), Error);
  EXPECT_THROW(InstancePrototypes::fromJson(nlohmann::json::object(), 2), Error);
  nlohmann::json short_extent = json;
  short_extent[0]["extent_m"] = {0, 0, 1};
  EXPECT_THROW(InstancePrototypes::fromJson(short_extent, 2), Error);
}

}  // namespace
}  // namespace aerial_lift
