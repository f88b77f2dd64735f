#pragma once
// Training the point classifier on classified clouds and labelling a cloud with it: the steps the
// `classify` command composes, whatever the clouds come from (a synthetic scene's dense cloud with
// its true classes, airborne LiDAR with its delivered classes, an unclassified survey).

#include <cstddef>
#include <cstdint>
#include <map>
#include <random>

#include "aerial_lift/classify/point_classifier.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class Scene;

// A synthetic scene's dense cloud (ENU metres, colours) with the true class of every point
// (gt/points.ply). Error naming gt/points.ply when the scene has none, or its count differs.
PointChunk sceneTruthPoints(const Scene& scene);

// Adds up to `per_class` points of each class of `cloud` (which carries classes) to `set`, with
// their features; returns the points added per class id.
std::map<int, std::size_t> addTrainingPoints(TrainingSet& set, const PointChunk& cloud, const PointFeatureOptions& features,
                                             std::size_t per_class, std::mt19937_64& rng);

// Sets the class and confidence of every point of `cloud` from `classifier` (features computed
// `batch` points at a time, so memory follows the batch, not the cloud).
void classifyCloud(const PointClassifier& classifier, PointChunk& cloud, std::size_t batch = std::size_t{1} << 20);

}  // namespace aerial_lift
