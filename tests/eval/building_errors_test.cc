#include "aerial_lift/eval/building_errors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../geometry/test_shapes.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

using testing::rectangle;

BuildingFacts building(std::uint32_t id, Polygon footprint, double height) {
  BuildingFacts facts;
  facts.id = id;
  facts.footprint_area_m2 = area(footprint);
  facts.footprint = {std::move(footprint)};
  facts.ground_z = 2.0;
  facts.roof_z_max = 2.0 + height;
  facts.height = height;
  return facts;
}

// Truth: three 10 m squares. Prediction: the first shifted 2 m east (IoU (10-2)/(10+2) = 2/3),
// 1 m taller; the second cut to 9 m wide and shifted 1 m north (overlap 9 x 9 = 81, union
// 100 + 90 - 81 = 109), 2 m lower, area -10 %; the third missed; one extra building.
struct Scene {
  std::vector<BuildingFacts> truth{building(1, rectangle(0, 0, 10, 10), 20.0),
                                   building(2, rectangle(20, 0, 30, 10), 12.0),
                                   building(3, rectangle(40, 0, 50, 10), 8.0)};
  std::vector<BuildingFacts> predicted{building(11, rectangle(2, 0, 12, 10), 21.0),
                                       building(12, rectangle(21, 1, 30, 11), 10.0),
                                       building(13, rectangle(60, 0, 65, 5), 5.0)};
};

TEST(BuildingErrors, TwoShiftedSquaresWithKnownHeights) {
  const Scene scene;
  const BuildingErrorSummary summary =
      compareBuildings(scene.truth, scene.predicted, {{11, 1}, {12, 2}});
  EXPECT_EQ(summary.true_count, 3);
  EXPECT_EQ(summary.predicted_count, 3);
  EXPECT_EQ(summary.matched_count, 2);
  EXPECT_DOUBLE_EQ(summary.matched_fraction, 2.0 / 3.0);
  ASSERT_EQ(summary.rows.size(), 2u);
  EXPECT_EQ(summary.rows[0].predicted_id, 11u);
  EXPECT_EQ(summary.rows[0].true_id, 1u);
  EXPECT_NEAR(summary.rows[0].footprint_iou, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(summary.rows[0].height_error_m, 1.0);
  EXPECT_DOUBLE_EQ(summary.rows[0].area_error_pct, 0.0);
  EXPECT_NEAR(summary.rows[1].footprint_iou, 81.0 / 109.0, 1e-12);
  EXPECT_DOUBLE_EQ(summary.rows[1].height_error_m, -2.0);
  EXPECT_NEAR(summary.rows[1].area_error_pct, -10.0, 1e-12);
  EXPECT_NEAR(summary.median_footprint_iou, (2.0 / 3.0 + 81.0 / 109.0) / 2.0, 1e-12);
  EXPECT_NEAR(summary.mean_footprint_iou, (2.0 / 3.0 + 81.0 / 109.0) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(summary.median_abs_height_error_m, 1.5);
  EXPECT_DOUBLE_EQ(summary.mean_abs_height_error_m, 1.5);
  EXPECT_NEAR(summary.median_abs_area_error_pct, 5.0, 1e-12);
}

TEST(BuildingErrors, MedianOfAnOddCountAndNoMatches) {
  const Scene scene;
  std::vector<BuildingFacts> predicted = scene.predicted;
  predicted[2] = building(13, rectangle(40, 0, 50, 10), 14.0);  // exact, 6 m too tall
  const BuildingErrorSummary summary =
      compareBuildings(scene.truth, predicted, {{11, 1}, {12, 2}, {13, 3}});
  EXPECT_DOUBLE_EQ(summary.median_abs_height_error_m, 2.0);  // of 1, 2, 6
  EXPECT_DOUBLE_EQ(summary.mean_abs_height_error_m, 3.0);
  EXPECT_NEAR(summary.median_footprint_iou, 81.0 / 109.0, 1e-12);  // of 2/3, 81/109, 1
  const BuildingErrorSummary none = compareBuildings(scene.truth, predicted, {});
  EXPECT_EQ(none.matched_count, 0);
  EXPECT_DOUBLE_EQ(none.matched_fraction, 0.0);
  EXPECT_TRUE(std::isnan(none.median_footprint_iou));
  EXPECT_TRUE(std::isnan(none.mean_abs_height_error_m));
}

TEST(BuildingErrors, BadMatchesAndFootprintsAreErrors) {
  const Scene scene;
  EXPECT_THROW(compareBuildings(scene.truth, scene.predicted, {{11, 4}}), Error);
  EXPECT_THROW(compareBuildings(scene.truth, scene.predicted, {{14, 1}}), Error);
  EXPECT_THROW(compareBuildings(scene.truth, scene.predicted, {{11, 1}, {12, 1}}), Error);
  EXPECT_THROW(compareBuildings(scene.truth, scene.predicted, {{11, 1}, {11, 2}}), Error);
  std::vector<BuildingFacts> duplicated = scene.truth;
  duplicated[2].id = 1;
  EXPECT_THROW(compareBuildings(duplicated, scene.predicted, {}), Error);
  std::vector<BuildingFacts> bow_tie = scene.predicted;
  bow_tie[0].footprint = {Polygon{testing::ring({{0, 0}, {10, 10}, {10, 0}, {0, 10}}), {}}};
  try {
    compareBuildings(scene.truth, bow_tie, {{11, 1}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("predicted building 11 vs true building 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(BuildingErrors, MatchByOverlapOfLabelledPoints) {
  // Per-point building ids (0 = not a building). Predicted 7 takes true 1's 4 points and 1 ground
  // point (IoU 4/5); predicted 8 covers true 2's 3 points and 4 ground points (IoU 3/7: ground
  // counts against it, no match); predicted 9 takes 2 of true 3's 3 points (IoU 2/3).
  const std::vector<std::uint32_t> truth{1, 1, 1, 1, 0, 2, 2, 2, 0, 0, 0, 0, 3, 3, 3};
  const std::vector<std::uint32_t> predicted{7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 9, 9, 0};
  const auto matches = matchByOverlap(predicted, truth);
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_EQ(matches[0], (std::pair<std::uint32_t, std::uint32_t>{7, 1}));
  EXPECT_EQ(matches[1], (std::pair<std::uint32_t, std::uint32_t>{9, 3}));
  EXPECT_THROW(matchByOverlap(predicted, std::vector<std::uint32_t>(3, 1)), Error);
}

}  // namespace
}  // namespace aerial_lift
