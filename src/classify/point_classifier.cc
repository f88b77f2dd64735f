#include "aerial_lift/classify/point_classifier.h"

#include <algorithm>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

constexpr const char* kHeaderNode = "aerial_lift_point_classifier";
constexpr int kFormatVersion = 1;

nlohmann::json featureOptionsJson(const PointFeatureOptions& o) {
  return {{"voxel_sizes_m", o.voxel_sizes_m},
          {"neighbours", o.neighbours},
          {"colour", o.colour},
          {"ground",
           {{"cell_m", o.ground.cell_m},
            {"max_window_m", o.ground.max_window_m},
            {"slope", o.ground.slope},
            {"initial_distance_m", o.ground.initial_distance_m},
            {"max_distance_m", o.ground.max_distance_m}}}};
}

PointFeatureOptions featureOptionsFromJson(const nlohmann::json& j) {
  PointFeatureOptions o;
  o.voxel_sizes_m = j.at("voxel_sizes_m").get<std::vector<double>>();
  o.neighbours = j.at("neighbours").get<int>();
  o.colour = j.at("colour").get<bool>();
  const nlohmann::json& g = j.at("ground");
  o.ground = {g.at("cell_m").get<double>(), g.at("max_window_m").get<double>(), g.at("slope").get<double>(),
              g.at("initial_distance_m").get<double>(), g.at("max_distance_m").get<double>()};
  return o;
}

std::vector<std::string> namesOfClasses(const ClassTable& classes) {
  std::vector<std::string> names;
  for (int id = 0; id < classes.count(); ++id) names.push_back(classes.info(id).name);
  return names;
}

}  // namespace

void TrainingSet::append(const cv::Mat1f& more_features, const std::vector<int>& more_classes) {
  if (static_cast<std::size_t>(more_features.rows) != more_classes.size())
    throw Error("training set: " + std::to_string(more_features.rows) + " feature rows for " +
                std::to_string(more_classes.size()) + " classes");
  if (more_features.empty()) return;
  if (!features.empty() && features.cols != more_features.cols)
    throw Error("training set: " + std::to_string(more_features.cols) + " features per row, earlier rows " +
                std::to_string(features.cols));
  features.push_back(more_features);
  classes.insert(classes.end(), more_classes.begin(), more_classes.end());
}

std::vector<std::size_t> balancedSample(const std::vector<std::uint8_t>& classes, std::size_t per_class, std::mt19937_64& rng) {
  std::vector<std::vector<std::size_t>> members(256);
  for (std::size_t i = 0; i < classes.size(); ++i) members[classes[i]].push_back(i);
  std::vector<std::size_t> sample;
  for (std::vector<std::size_t>& of_class : members) {
    if (of_class.size() > per_class) {
      for (std::size_t i = 0; i < per_class; ++i)  // a partial Fisher-Yates shuffle
        std::swap(of_class[i], of_class[std::uniform_int_distribution<std::size_t>(i, of_class.size() - 1)(rng)]);
      of_class.resize(per_class);
    }
    sample.insert(sample.end(), of_class.begin(), of_class.end());
  }
  std::sort(sample.begin(), sample.end());
  return sample;
}

PointClassifier PointClassifier::train(const TrainingSet& data, const PointFeatureOptions& features, const ClassTable& classes,
                                       const RandomForestOptions& forest, nlohmann::json summary) {
  if (data.classes.empty()) throw Error("classifier training: no training points");
  std::vector<int> present(data.classes);
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  if (present.size() < 2) throw Error("classifier training: the training points hold a single class");
  if (forest.trees < 1 || forest.max_depth < 1 || forest.min_sample_count < 1)
    throw Error("classifier training: trees, depth and minimum samples must be positive");

  PointClassifier c;
  c.features_ = features;
  c.class_names_ = namesOfClasses(classes);
  c.forest_ = cv::ml::RTrees::create();
  c.forest_->setMaxDepth(forest.max_depth);
  c.forest_->setMinSampleCount(forest.min_sample_count);
  c.forest_->setCalculateVarImportance(true);
  c.forest_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, forest.trees, 0.0));
  const cv::Mat responses(data.classes, true);
  cv::theRNG().state = forest.seed;  // the forest draws from OpenCV's (thread-local) generator
  c.forest_->train(cv::ml::TrainData::create(data.features, cv::ml::ROW_SAMPLE, responses));

  const std::vector<std::string> names = pointFeatureNames(features);
  const cv::Mat importance = c.forest_->getVarImportance();
  std::vector<int> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  if (importance.total() == names.size()) {
    std::sort(order.begin(), order.end(), [&](int a, int b) { return importance.at<float>(a) > importance.at<float>(b); });
    nlohmann::json top = nlohmann::json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(8, order.size()); ++i)
      top.push_back({{"feature", names[order[i]]}, {"importance", importance.at<float>(order[i])}});
    summary["most_important_features"] = std::move(top);
  }
  summary["forest"] = {{"trees", forest.trees},
                       {"max_depth", forest.max_depth},
                       {"min_sample_count", forest.min_sample_count},
                       {"seed", forest.seed}};
  c.summary_ = std::move(summary);
  return c;
}

void PointClassifier::save(const fs::path& path) const {
  const nlohmann::json header = {{"version", kFormatVersion},
                                 {"classes", class_names_},
                                 {"features", pointFeatureNames(features_)},
                                 {"feature_options", featureOptionsJson(features_)},
                                 {"training", summary_}};
  writeFileAtomically(path, [&](const fs::path& temporary) {
    cv::FileStorage storage(temporary.string(), cv::FileStorage::WRITE);
    if (!storage.isOpened()) throw fileError(path, "cannot be written");
    cv::write(storage, kHeaderNode, header.dump());  // not <<, which takes a leading '{' for a map
    storage << "forest" << "{";
    forest_->write(storage);
    storage << "}";
    storage.release();
  });
}

PointClassifier PointClassifier::load(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw fileError(path, "not found");
  PointClassifier c;
  try {
    cv::FileStorage storage(path.string(), cv::FileStorage::READ);
    if (!storage.isOpened()) throw fileError(path, "cannot be read as a model file (.yml, .yml.gz, .xml)");
    const cv::FileNode header_node = storage[kHeaderNode];
    if (!header_node.isString()) throw fileError(path, "is not a point classifier of aerial_lift (`aerial_lift classify train` makes one)");
    const nlohmann::json header = nlohmann::json::parse(header_node.string());
    if (header.at("version").get<int>() != kFormatVersion)
      throw fileError(path, "is a point classifier of format " + header.at("version").dump() + ", this version reads " +
                                std::to_string(kFormatVersion) + ": train it again");
    c.class_names_ = header.at("classes").get<std::vector<std::string>>();
    c.features_ = featureOptionsFromJson(header.at("feature_options"));
    c.summary_ = header.at("training");
    c.forest_ = cv::Algorithm::read<cv::ml::RTrees>(storage["forest"]);
    if (!c.forest_ || !c.forest_->isTrained()) throw fileError(path, "holds no trained forest");
    if (c.forest_->getVarCount() != static_cast<int>(pointFeatureNames(c.features_).size()))
      throw fileError(path, "has a forest of " + std::to_string(c.forest_->getVarCount()) + " features, its options name " +
                                std::to_string(pointFeatureNames(c.features_).size()));
  } catch (const cv::Exception& e) {
    throw fileError(path, "cannot be read as a model file: " + e.msg.substr(0, e.msg.find('\n')));
  } catch (const nlohmann::json::exception& e) {
    throw fileError(path, std::string("has a malformed classifier header: ") + e.what());
  }
  return c;
}

void PointClassifier::requireClasses(const ClassTable& classes, const fs::path& model_path) const {
  const std::vector<std::string> names = namesOfClasses(classes);
  if (names != class_names_)
    throw fileError(model_path, "was trained with other classes than the run's class table (" + nlohmann::json(class_names_).dump() +
                                    " vs " + nlohmann::json(names).dump() + ")");
}

void PointClassifier::predict(const cv::Mat1f& features, std::vector<std::uint8_t>& classes,
                              std::vector<std::uint8_t>& confidences) const {
  if (features.cols != forest_->getVarCount())
    throw Error("classifier: " + std::to_string(features.cols) + " features per point, the model takes " +
                std::to_string(forest_->getVarCount()));
  classes.assign(features.rows, 0);
  confidences.assign(features.rows, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, features.rows, 4096), [&](const tbb::blocked_range<int>& range) {
    cv::Mat votes;
    forest_->getVotes(features.rowRange(range.begin(), range.end()), votes, 0);
    for (int i = range.begin(); i < range.end(); ++i) {
      const int* row = votes.ptr<int>(i - range.begin() + 1);
      const int best = static_cast<int>(std::max_element(row, row + votes.cols) - row);
      const int trees = std::max(1, std::accumulate(row, row + votes.cols, 0));  // every tree votes once
      classes[i] = static_cast<std::uint8_t>(votes.at<int>(0, best));
      confidences[i] = static_cast<std::uint8_t>(std::min(255, row[best] * 255 / trees));
    }
  });
}

}  // namespace aerial_lift
