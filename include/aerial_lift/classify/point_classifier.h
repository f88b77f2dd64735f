#pragma once
// A supervised point classifier over the features of point_features.h: OpenCV's random trees
// (Breiman's random forest) trained on class-balanced samples of classified clouds, saved as one
// model file (OpenCV FileStorage: .yml, .yml.gz, .xml) that records the feature options and the
// class names it was trained with, so that it is applied with exactly those.

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "aerial_lift/classify/point_features.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

struct RandomForestOptions {
  int trees = 50;
  int max_depth = 20;
  int min_sample_count = 5;  // a node with fewer training samples is not split
  std::uint64_t seed = 1;    // of the trees' bootstrap samples and feature draws
};

// Feature rows with their class ids (of the class table), gathered cloud by cloud.
struct TrainingSet {
  cv::Mat1f features;
  std::vector<int> classes;
  // Appends rows (features.rows == classes.size()); their feature count must match earlier rows'.
  void append(const cv::Mat1f& more_features, const std::vector<int>& more_classes);
};

// Up to `per_class` points of each class id in `classes`, drawn at random without replacement,
// in ascending index order.
std::vector<std::size_t> balancedSample(const std::vector<std::uint8_t>& classes, std::size_t per_class, std::mt19937_64& rng);

class PointClassifier {
 public:
  // Trains on `data`; Error for an empty set or a single class. `summary` is recorded with the model.
  static PointClassifier train(const TrainingSet& data, const PointFeatureOptions& features, const ClassTable& classes,
                               const RandomForestOptions& forest, nlohmann::json summary);
  // Error naming the file: missing, unreadable, not a classifier of this tool, or of another version.
  static PointClassifier load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;  // atomically

  const PointFeatureOptions& featureOptions() const { return features_; }
  // The class names the model's class ids stand for (index = id).
  const std::vector<std::string>& classNames() const { return class_names_; }
  // What the training recorded: sources, samples per class, the most important features, ...
  const nlohmann::json& summary() const { return summary_; }
  // Error when `classes` does not name the model's class ids as the model does.
  void requireClasses(const ClassTable& classes, const std::filesystem::path& model_path) const;

  // Class id and confidence (votes for it / trees, 0..255) of each feature row, on every thread.
  void predict(const cv::Mat1f& features, std::vector<std::uint8_t>& classes, std::vector<std::uint8_t>& confidences) const;

 private:
  cv::Ptr<cv::ml::RTrees> forest_;
  PointFeatureOptions features_;
  std::vector<std::string> class_names_;
  nlohmann::json summary_;
};

}  // namespace aerial_lift
