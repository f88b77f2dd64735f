// Statistics of the label-noise model (DESIGN.md §6) on hand-made truth maps with known answers.

#include "aerial_lift/synth/label_noise.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/synth/city_mesh.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

constexpr int kWidth = 200, kHeight = 150;

CityViewTruth groundTruth() {
  CityViewTruth t;
  t.classes = cv::Mat1b(kHeight, kWidth, synth_class::kGround);
  t.buildings = cv::Mat1w::zeros(kHeight, kWidth);
  t.surfaces = cv::Mat1b(kHeight, kWidth, static_cast<std::uint8_t>(SurfaceKind::Road));
  t.parts = cv::Mat1i::zeros(kHeight, kWidth);
  t.depth = cv::Mat1f(kHeight, kWidth, 100.0f);
  t.normals = cv::Mat3f(kHeight, kWidth, cv::Vec3f(0, 0, 1));
  return t;
}

void addRoof(CityViewTruth& t, std::uint16_t id, const cv::Rect& box) {
  t.classes(box).setTo(synth_class::kBuilding);
  t.buildings(box).setTo(id);
  t.surfaces(box).setTo(static_cast<std::uint8_t>(SurfaceKind::Roof));
}

// A square roof covering `fraction` of the image, centred.
cv::Rect centredBox(double fraction) {
  const int side = static_cast<int>(std::lround(std::sqrt(fraction * kWidth * kHeight)));
  return {(kWidth - side) / 2, (kHeight - side) / 2, side, side};
}

double groundShare(const cv::Mat1b& labels, const cv::Rect& box) {
  return cv::countNonZero(labels(box) == synth_class::kGround) / static_cast<double>(box.area());
}

std::uint64_t keyOf(int view) {
  return cameraNoiseKey("view_" + std::to_string(view), kWidth, kHeight, 100, 100, 100, 75,
                        Eigen::Matrix3d::Identity(), Eigen::Vector3d(view, 0, 0));
}

TEST(LabelNoise, ConfusionProbabilityFollowsTheRoofFraction) {
  const LabelNoiseModel m;
  EXPECT_DOUBLE_EQ(m.confusionProbability(0.02, true), 0.0);
  EXPECT_DOUBLE_EQ(m.confusionProbability(0.30, true), 0.9);
  EXPECT_NEAR(m.confusionProbability(0.14, true), 0.9 * 0.5, 1e-12);
  EXPECT_NEAR(m.confusionProbability(0.30, false), 0.45, 1e-12);
  EXPECT_EQ(m.samPieces(0.0), 1);
  EXPECT_EQ(m.samPieces(0.039), 1);
  EXPECT_EQ(m.samPieces(0.1), 3);
  EXPECT_EQ(m.samPieces(0.5), 6);
}

TEST(LabelNoise, LargeRoofsAreLabelledGroundAndSmallOnesNot) {
  const LabelNoiseModel model;
  CityViewTruth large = groundTruth(), small = groundTruth();
  const cv::Rect big = centredBox(0.30), little = centredBox(0.02);
  addRoof(large, 1, big);
  addRoof(small, 2, little);
  const std::vector<std::uint8_t> grey{0, 1, 1};
  const std::vector<std::uint8_t> not_grey{0, 0, 0};
  constexpr int kViews = 200;
  int confused_grey = 0, confused_other = 0, confused_small = 0;
  for (int v = 0; v < kViews; ++v) {
    const cv::Mat1b labels = simulateSemanticLabels(large, grey, model, 42, keyOf(v));
    const double share = groundShare(labels, big);
    if (share > 0.3) {
      ++confused_grey;
      // 50–100 % of the roof, minus what the 1 px border jitter moves.
      EXPECT_GE(share, 0.45);
      // In at most max_patches connected patches (ignoring jitter crumbs).
      cv::Mat1b patch = labels(big) == synth_class::kGround;
      cv::Mat components;
      cv::Mat stats, centroids;
      const int n = cv::connectedComponentsWithStats(patch, components, stats, centroids, 4);
      int large_components = 0;
      for (int c = 1; c < n; ++c) large_components += stats.at<int>(c, cv::CC_STAT_AREA) > 40;
      EXPECT_LE(large_components, model.max_patches);
    } else {
      EXPECT_LT(share, 0.05);
    }
    confused_other += groundShare(simulateSemanticLabels(large, not_grey, model, 42, keyOf(v)), big) > 0.3;
    confused_small += groundShare(simulateSemanticLabels(small, grey, model, 42, keyOf(v)), little) > 0.3;
  }
  // p = 0.9 for the grey roof, 0.45 for another roof (±3.5σ over 200 views), never for a = 0.02.
  EXPECT_NEAR(confused_grey / double(kViews), 0.9, 0.075);
  EXPECT_NEAR(confused_other / double(kViews), 0.45, 0.125);
  EXPECT_EQ(confused_small, 0);
}

TEST(LabelNoise, CarsAreMissedFourTimesInTen) {
  const LabelNoiseModel model;
  CityViewTruth t = groundTruth();
  std::vector<cv::Rect> cars;
  for (int k = 0; k < 60; ++k) {
    const cv::Rect box(6 + (k % 10) * 19, 6 + (k / 10) * 24, 8, 5);
    t.classes(box).setTo(synth_class::kCar);
    t.surfaces(box).setTo(static_cast<std::uint8_t>(SurfaceKind::CarBody));
    t.parts(box).setTo(k + 1);
    cars.push_back(box);
  }
  int missed = 0, total = 0;
  for (int v = 0; v < 40; ++v) {
    const cv::Mat1b labels = simulateSemanticLabels(t, {0}, model, 9, keyOf(v));
    for (const cv::Rect& box : cars) {
      const double ground = groundShare(labels, box);
      // A car is either missed (all ground) or found (up to its jittered border).
      EXPECT_TRUE(ground > 0.9 || ground < 0.6) << ground;
      missed += ground > 0.9;
      ++total;
    }
  }
  // 2400 cars: σ = 0.01.
  EXPECT_NEAR(missed / double(total), 0.4, 0.035);
}

TEST(LabelNoise, TreeCrownsGrowOrShrinkByOneOrTwoPixels) {
  const LabelNoiseModel model;
  CityViewTruth t = groundTruth();
  cv::Mat1b crown = cv::Mat1b::zeros(kHeight, kWidth);
  cv::circle(crown, {100, 75}, 10, 255, cv::FILLED);
  t.classes.setTo(synth_class::kTree, crown);
  t.surfaces.setTo(static_cast<std::uint8_t>(SurfaceKind::TreeCrown), crown);
  t.parts.setTo(1, crown);
  const int true_area = cv::countNonZero(crown);
  int grown = 0, shrunk = 0;
  for (int v = 0; v < 60; ++v) {
    const cv::Mat1b labels = simulateSemanticLabels(t, {0}, model, 5, keyOf(v));
    const int area = cv::countNonZero(labels == synth_class::kTree);
    // r ± 1..2 px of a 10 px disc (a 5 × 5 ellipse reaches √5 px), plus the 1 px jitter.
    EXPECT_GT(area, M_PI * 7.5 * 7.5);
    EXPECT_LT(area, M_PI * 12.5 * 12.5);
    grown += area > true_area + 20;
    shrunk += area < true_area - 20;
    // Nothing far from the crown's outline changes.
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const double r = std::hypot(x - 100, y - 75);
        if (r < 6.0 || r > 14.0) {
          ASSERT_EQ(labels(y, x), t.classes(y, x)) << x << "," << y;
        }
      }
  }
  EXPECT_GT(grown, 15);
  EXPECT_GT(shrunk, 15);
}

TEST(LabelNoise, IsIndependentAcrossViewsAndReproducibleForOne) {
  const LabelNoiseModel model;
  CityViewTruth t = groundTruth();
  addRoof(t, 1, centredBox(0.2));
  const std::vector<std::uint8_t> grey{0, 1};
  EXPECT_EQ(cv::countNonZero(simulateSemanticLabels(t, grey, model, 1, keyOf(3)) !=
                             simulateSemanticLabels(t, grey, model, 1, keyOf(3))), 0);
  EXPECT_GT(cv::countNonZero(simulateSemanticLabels(t, grey, model, 1, keyOf(3)) !=
                             simulateSemanticLabels(t, grey, model, 1, keyOf(4))), 0);
  EXPECT_GT(cv::countNonZero(simulateSamMasks(t, model, 1, keyOf(3)) != simulateSamMasks(t, model, 2, keyOf(3))), 0);
  // The key survives a text round trip of the pose.
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  EXPECT_EQ(cameraNoiseKey("a.png", 10, 10, 5, 5, 5, 5, r, Eigen::Vector3d(1.0, 2.0, 3.0)),
            cameraNoiseKey("a.png", 10, 10, 5, 5, 5, 5, r * (1 + 1e-15), Eigen::Vector3d(1.0 + 1e-12, 2.0, 3.0)));
}

// Ids that mostly lie inside `box` and cover at least 1 % of it.
std::set<int> idsInside(const cv::Mat1w& masks, const cv::Rect& box) {
  std::map<int, int> inside, everywhere;
  for (int y = 0; y < masks.rows; ++y)
    for (int x = 0; x < masks.cols; ++x) {
      ++everywhere[masks(y, x)];
      if (box.contains({x, y})) ++inside[masks(y, x)];
    }
  std::set<int> ids;
  for (const auto& [id, count] : inside)
    if (id != 0 && count > 0.01 * box.area() && count > everywhere[id] / 2) ids.insert(id);
  return ids;
}

TEST(SamMasks, SplitBuildingsIntoOnePlusAOverFourPercentPieces) {
  const LabelNoiseModel model;
  for (const double a : {0.01, 0.05, 0.1, 0.18, 0.3}) {
    CityViewTruth t = groundTruth();
    const cv::Rect box = centredBox(a);
    addRoof(t, 1, box);
    const double fraction = visibleRoofFractions(t).at(1);
    for (int v = 0; v < 10; ++v) {
      const cv::Mat1w masks = simulateSamMasks(t, model, 3, keyOf(v));
      EXPECT_EQ(static_cast<int>(idsInside(masks, box).size()), model.samPieces(fraction)) << "a = " << a;
    }
  }
}

TEST(SamMasks, NestRooftopStructuresAndMaskEveryCarTreeAndGroundPatch) {
  const LabelNoiseModel model;
  CityViewTruth t = groundTruth();
  const cv::Rect roof(40, 30, 60, 50), structure(60, 45, 10, 8), car(150, 20, 6, 4), tree(150, 100, 9, 9);
  addRoof(t, 1, roof);
  t.surfaces(structure).setTo(static_cast<std::uint8_t>(SurfaceKind::RoofStructure));
  t.parts(structure).setTo(1);
  t.classes(car).setTo(synth_class::kCar);
  t.parts(car).setTo(1);
  t.classes(tree).setTo(synth_class::kTree);
  t.parts(tree).setTo(1);
  std::set<int> object_ids;
  const cv::Mat1w masks = simulateSamMasks(t, model, 8, keyOf(1));
  for (const cv::Rect& box : {structure, car, tree}) {
    // The object's interior is one mask of its own, found nowhere else (beyond the 1 px jitter).
    const cv::Rect interior(box.x + 1, box.y + 1, box.width - 2, box.height - 2);
    const int id = masks(interior.y, interior.x);
    EXPECT_NE(id, 0);
    EXPECT_EQ(cv::countNonZero(masks(interior) == id), interior.area());
    const cv::Rect around(box.x - 1, box.y - 1, box.width + 2, box.height + 2);
    EXPECT_EQ(cv::countNonZero(masks == id), cv::countNonZero(masks(around) == id));
    EXPECT_TRUE(object_ids.insert(id).second);
  }
  // The ground (31k px) is cut into several irregular patches; every pixel has a mask.
  EXPECT_GE(idsInside(masks, {0, 0, kWidth, kHeight}).size(), 8u);
  EXPECT_EQ(cv::countNonZero(masks == 0), 0);
}

TEST(SamMasks, SometimesMergeTouchingBuildings) {
  const LabelNoiseModel model;
  CityViewTruth t = groundTruth();
  const cv::Rect left(40, 50, 40, 40), right(80, 50, 40, 40);  // touching, a = 0.053 each: 2 pieces
  addRoof(t, 1, left);
  addRoof(t, 2, right);
  int merged = 0;
  constexpr int kViews = 400;
  for (int v = 0; v < kViews; ++v) {
    // Two pieces each, or one mask over both: then both centres carry the same id.
    const cv::Mat1w masks = simulateSamMasks(t, model, 4, keyOf(v));
    const int a = masks(70, 60), b = masks(70, 100);
    ASSERT_NE(a, 0);
    merged += a == b;
    if (a == b) {
      EXPECT_EQ(cv::countNonZero(masks(cv::Rect(41, 51, 78, 38)) == a), 78 * 38);
    }
  }
  // Each of the two buildings draws a 5 % merge: P = 1 − 0.95² ≈ 0.0975 (σ ≈ 0.015).
  EXPECT_NEAR(merged / double(kViews), 0.0975, 0.05);
}

TEST(SamStyles, PiecesCutALargeRoofIntoManyPiecesDifferentlyInEveryView) {
  const LabelNoiseModel pieces = LabelNoiseModel{}.withSamStyle("pieces");
  CityViewTruth t = groundTruth();
  const cv::Rect box = centredBox(0.1);  // 1 + 0.1 / 1 % = 11 pieces (default: 3)
  addRoof(t, 1, box);
  std::set<std::vector<int>> cuts;
  for (int v = 0; v < 6; ++v) {
    const cv::Mat1w masks = simulateSamMasks(t, pieces, 3, keyOf(v));
    EXPECT_EQ(static_cast<int>(idsInside(masks, box).size()), pieces.samPieces(visibleRoofFractions(t).at(1)));
    // Where the cuts fall: which pixels along the roof's middle row share a mask with their left neighbour.
    std::vector<int> same;
    for (int x = box.x + 2; x < box.x + box.width - 2; ++x) same.push_back(masks(box.y + box.height / 2, x) == masks(box.y + box.height / 2, x - 1));
    cuts.insert(same);
  }
  EXPECT_EQ(pieces.samPieces(0.1), 11);
  EXPECT_EQ(cuts.size(), 6u) << "the cuts differ in every view";
}

TEST(SamStyles, RidgesCutAGableRoofAlongItsRidgeInThreeViewsOfFour) {
  LabelNoiseModel ridges = LabelNoiseModel{}.withSamStyle("ridges");
  ridges.sam_piece_area = 1.0;  // no straight cuts: only the ridge
  ridges.border_jitter_px = 0;
  CityViewTruth t = groundTruth();
  const cv::Rect roof(40, 40, 60, 40);
  addRoof(t, 1, roof);
  t.normals(cv::Rect(40, 40, 30, 40)).setTo(cv::Vec3f(-0.5f, 0, 0.866f));  // the west slope
  t.normals(cv::Rect(70, 40, 30, 40)).setTo(cv::Vec3f(0.5f, 0, 0.866f));   // the east slope
  int cut = 0;
  constexpr int kViews = 200;
  for (int v = 0; v < kViews; ++v) {
    const cv::Mat1w masks = simulateSamMasks(t, ridges, 5, keyOf(v));
    const int west = masks(60, 50), east = masks(60, 90);
    ASSERT_NE(west, 0);
    ASSERT_NE(east, 0);
    EXPECT_EQ(cv::countNonZero(masks(cv::Rect(40, 40, 30, 40)) == west), 30 * 40);
    if (west != east) {
      ++cut;
      EXPECT_EQ(cv::countNonZero(masks(cv::Rect(70, 40, 30, 40)) == east), 30 * 40) << "the cut is the ridge";
    }
  }
  EXPECT_NEAR(cut / double(kViews), 0.75, 0.1);
}

TEST(SamStyles, PartialLeavesAPatchOfTheRoofInNoMaskAndMergedJoinsNeighbours) {
  LabelNoiseModel partial = LabelNoiseModel{}.withSamStyle("partial");
  partial.sam_missing_min = partial.sam_missing_max = 0.25;
  CityViewTruth t = groundTruth();
  const cv::Rect left(40, 50, 40, 40), right(80, 50, 40, 40);
  addRoof(t, 1, left);
  addRoof(t, 2, right);
  int missing = 0;
  constexpr int kViews = 150;
  for (int v = 0; v < kViews; ++v) {
    const cv::Mat1w masks = simulateSamMasks(t, partial, 6, keyOf(v));
    const int holes = cv::countNonZero(masks(cv::Rect(42, 52, 36, 36)) == 0);
    if (holes > 0) {
      ++missing;
      EXPECT_NEAR(cv::countNonZero(masks(left) == 0) / double(left.area()), 0.25, 0.05);
    }
  }
  EXPECT_NEAR(missing / double(kViews), 1.0 / 3.0, 0.1);
  // merged: each building draws a merge one time in five, so P(shared mask) = 1 - 0.8^2 = 0.36.
  const LabelNoiseModel merged = LabelNoiseModel{}.withSamStyle("merged");
  int shared = 0;
  for (int v = 0; v < 400; ++v) {
    const cv::Mat1w masks = simulateSamMasks(t, merged, 4, keyOf(v));
    shared += masks(70, 60) == masks(70, 100);
  }
  EXPECT_NEAR(shared / 400.0, 0.36, 0.08);
}

TEST(SamStyles, HeavyHasThemAllDefaultKeepsTheDefaultsAndTheStyleRoundTrips) {
  const LabelNoiseModel defaults;
  const LabelNoiseModel heavy = defaults.withSamStyle("heavy");
  EXPECT_EQ(heavy.sam_style, "heavy");
  EXPECT_GT(heavy.sam_facet_cut_probability, 0);
  EXPECT_GT(heavy.sam_missing_probability, 0);
  EXPECT_GT(heavy.sam_merge_probability, defaults.sam_merge_probability);
  EXPECT_GT(heavy.samPieces(0.1), defaults.samPieces(0.1));
  EXPECT_EQ(heavy.withSamStyle("default").toJson(), defaults.toJson());
  EXPECT_EQ(LabelNoiseModel::fromJson(heavy.toJson(), "x").toJson(), heavy.toJson());
  EXPECT_EQ(LabelNoiseModel::fromJson({{"sam", {{"style", "heavy"}}}}, "x").toJson(), heavy.toJson());
  EXPECT_THROW(defaults.withSamStyle("gentle"), Error);
  try {
    LabelNoiseModel::fromJson({{"sam", {{"style", "gentle"}}}}, "noise.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("noise.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sam.style"), std::string::npos);
  }
}

TEST(LabelNoiseModel, ReadsPartialFilesAndRejectsMalformedOnesNamingTheKey) {
  testing::TempDir dir;
  const LabelNoiseModel defaults;
  EXPECT_EQ(LabelNoiseModel::fromJson(defaults.toJson(), "x").toJson(), defaults.toJson());
  const LabelNoiseModel partial =
      LabelNoiseModel::fromJson({{"cars", {{"miss_probability", 0.25}}}, {"sam", {{"max_pieces", 3}}}}, "x");
  EXPECT_DOUBLE_EQ(partial.car_miss_probability, 0.25);
  EXPECT_EQ(partial.sam_max_pieces, 3);
  EXPECT_DOUBLE_EQ(partial.p_max, 0.9);
  auto expectError = [&](const std::string& text, const std::string& needle) {
    const auto path = dir / "noise.json";
    std::ofstream(path) << text;
    try {
      LabelNoiseModel::fromJsonFile(path);
      ADD_FAILURE() << "accepted " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  expectError("{\"cars\": {\"miss_probabilty\": 0.3}}", "cars.miss_probabilty");
  expectError("{\"roof_confusion\": {\"p_max\": 1.5}}", "roof_confusion.p_max");
  expectError("{\"roof_confusion\": {\"a0\": 0.3, \"a1\": 0.2}}", "a1");
  expectError("{\"trees\": {\"morphology_px\": [2, 1]}}", "trees.morphology_px");
  expectError("{\"sam\": {\"max_pieces\": 2.5}}", "sam.max_pieces");
  expectError("[1, 2]", "JSON object");
  expectError("{\"cars\": ", "");
  EXPECT_THROW(LabelNoiseModel::fromJsonFile(dir / "missing.json"), Error);
}

}  // namespace
}  // namespace aerial_lift
