#include "aerial_lift/classify/cloud_classification.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/pointcloud/point_source.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {
namespace fs = std::filesystem;

PointChunk sceneTruthPoints(const Scene& scene) {
  const fs::path truth_path = scene.root() / "gt" / "points.ply";
  if (!fs::exists(truth_path))
    throw fileError(truth_path, "not found: only synthetic scenes carry true point classes (train on a classified cloud with --points)");
  PointChunk cloud = readAllPoints(*scene.openDensePoints());
  PlyReader truth(truth_path);
  if (truth.count() != cloud.size())
    throw fileError(truth_path, "holds " + std::to_string(truth.count()) + " points, the dense cloud " + std::to_string(cloud.size()));
  PointChunk labels;
  cloud.classes.clear();
  while (truth.read(std::size_t{1} << 18, labels)) {
    if (labels.classes.size() != labels.size()) throw fileError(truth_path, "has no class property");
    cloud.classes.insert(cloud.classes.end(), labels.classes.begin(), labels.classes.end());
  }
  if (cloud.classes.size() != cloud.size()) throw fileError(truth_path, "ends before its announced points");
  return cloud;
}

std::map<int, std::size_t> addTrainingPoints(TrainingSet& set, const PointChunk& cloud, const PointFeatureOptions& features,
                                             std::size_t per_class, std::mt19937_64& rng) {
  if (cloud.classes.size() != cloud.size()) throw Error("classifier training: a training cloud carries no classes");
  const std::vector<std::size_t> sample = balancedSample(cloud.classes, per_class, rng);
  const PointFeatureExtractor extractor(cloud, features);
  std::vector<int> classes;
  std::map<int, std::size_t> added;
  for (const std::size_t i : sample) {
    classes.push_back(cloud.classes[i]);
    ++added[cloud.classes[i]];
  }
  set.append(extractor.features(sample), classes);
  return added;
}

void classifyCloud(const PointClassifier& classifier, PointChunk& cloud, std::size_t batch) {
  const PointFeatureExtractor extractor(cloud, classifier.featureOptions());
  cloud.classes.assign(cloud.size(), 0);
  cloud.confidences.assign(cloud.size(), 0);
  Progress progress("classify points", cloud.size(), "points");
  std::vector<std::uint8_t> classes, confidences;
  for (std::size_t begin = 0; begin < cloud.size(); begin += batch) {
    const std::size_t end = std::min(cloud.size(), begin + batch);
    classifier.predict(extractor.features(begin, end), classes, confidences);
    std::copy(classes.begin(), classes.end(), cloud.classes.begin() + static_cast<std::ptrdiff_t>(begin));
    std::copy(confidences.begin(), confidences.end(), cloud.confidences.begin() + static_cast<std::ptrdiff_t>(begin));
    progress.advance(end - begin);
  }
}

}  // namespace aerial_lift
