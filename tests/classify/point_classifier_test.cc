#include "aerial_lift/classify/point_classifier.h"

#include <gtest/gtest.h>

#include <fstream>

#include "aerial_lift/classify/cloud_classification.h"
#include "aerial_lift/core/error.h"
#include "test_support.h"
#include "toy_city.h"

namespace aerial_lift {
namespace {

PointClassifier trainedOnToyCities(const PointFeatureOptions& features) {
  TrainingSet set;
  std::mt19937_64 rng(5);
  for (const std::uint64_t seed : {11, 12}) addTrainingPoints(set, testing::toyCity(seed), features, 2000, rng);
  RandomForestOptions forest;
  forest.trees = 20;
  return PointClassifier::train(set, features, ClassTable::defaults(), forest, {{"test", true}});
}

TEST(PointClassifier, ClassifiesACityItWasNotTrainedOn) {
  const PointClassifier classifier = trainedOnToyCities({});
  PointChunk city = testing::toyCity(13);
  const std::vector<std::uint8_t> truth = city.classes;
  classifyCloud(classifier, city, 10000);  // several batches
  std::map<int, std::pair<int, int>> right_of_class;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    ++right_of_class[truth[i]].second;
    if (city.classes[i] == truth[i]) ++right_of_class[truth[i]].first;
  }
  for (const auto& [c, counts] : right_of_class)
    EXPECT_GT(counts.first, 0.9 * counts.second) << "class " << c << ": " << counts.first << " of " << counts.second;
  ASSERT_EQ(city.confidences.size(), city.size());
  EXPECT_GT(*std::max_element(city.confidences.begin(), city.confidences.end()), 250);
  EXPECT_TRUE(classifier.summary().contains("most_important_features"));
}

TEST(PointClassifier, SavedAndLoadedPredictsTheSame) {
  PointFeatureOptions features;
  features.voxel_sizes_m = {1.0, 3.0};
  const PointClassifier classifier = trainedOnToyCities(features);
  testing::TempDir dir;
  classifier.save(dir / "model.yml.gz");
  const PointClassifier loaded = PointClassifier::load(dir / "model.yml.gz");
  EXPECT_EQ(loaded.featureOptions().voxel_sizes_m, features.voxel_sizes_m);
  EXPECT_EQ(loaded.classNames(), classifier.classNames());
  EXPECT_EQ(loaded.summary().at("test"), true);
  EXPECT_NO_THROW(loaded.requireClasses(ClassTable::defaults(), dir / "model.yml.gz"));
  PointChunk a = testing::toyCity(14), b = a;
  classifyCloud(classifier, a);
  classifyCloud(loaded, b);
  EXPECT_EQ(a.classes, b.classes);
  EXPECT_EQ(a.confidences, b.confidences);
}

TEST(PointClassifier, BadModelFilesAreOneLineErrorsNamingThem) {
  testing::TempDir dir;
  const auto message = [](const std::filesystem::path& path) {
    try {
      PointClassifier::load(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir / "missing.yml").find("missing.yml: not found"), std::string::npos);
  std::ofstream(dir / "garbage.yml") << "%YAML:1.0\n---\nsomething: 3\n";
  EXPECT_NE(message(dir / "garbage.yml").find("garbage.yml: is not a point classifier"), std::string::npos);
  std::ofstream(dir / "text.yml") << "not yaml at all {{{";
  const std::string text = message(dir / "text.yml");
  EXPECT_NE(text.find("text.yml"), std::string::npos);
  EXPECT_EQ(text.find('\n'), std::string::npos);
}

TEST(PointClassifier, TrainingNeedsTwoClassesAndBalancedSamplesCapEachClass) {
  std::mt19937_64 rng(1);
  const std::vector<std::uint8_t> classes = {1, 1, 1, 1, 1, 2, 2, 4};
  const std::vector<std::size_t> sample = balancedSample(classes, 2, rng);
  EXPECT_EQ(sample.size(), 5u);  // 2 of class 1, 2 of class 2, the one of class 4
  EXPECT_TRUE(std::is_sorted(sample.begin(), sample.end()));
  EXPECT_EQ(std::count_if(sample.begin(), sample.end(), [&](std::size_t i) { return classes[i] == 1; }), 2);
  TrainingSet one_class;
  one_class.append(cv::Mat1f(3, 4, 0.5f), {2, 2, 2});
  EXPECT_THROW(PointClassifier::train(one_class, {}, ClassTable::defaults(), {}, {}), Error);
  EXPECT_THROW(one_class.append(cv::Mat1f(1, 5, 0.5f), {1}), Error);  // another feature count
}

}  // namespace
}  // namespace aerial_lift
