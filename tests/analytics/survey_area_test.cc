// The survey edge: the survey area of the near-nadir photos, what the photos see of each building
// (roof photos, walls seen in two photos, hidden by a neighbour, party walls not counted), and the
// inventory kept within the survey area.
#include "aerial_lift/analytics/survey_area.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aerial_lift/analytics/photo_coverage.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geometry/polygon.h"

namespace aerial_lift {
namespace {

// Cameras of 200 x 100 pixels, focal 100 px: a nadir photo from 100 m covers 200 m x 100 m.
const Camera kCamera = Camera::pinhole(1, 200, 100, 100.0, 100.0, 100.0, 50.0);

View viewAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - centre).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // straight down: image x east
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  View view;
  view.camera = &kCamera;
  view.center = centre;
  view.rotation.row(0) = x.transpose();
  view.rotation.row(1) = y.transpose();
  view.rotation.row(2) = z.transpose();
  return view;
}

View nadirAt(double x, double y) { return viewAt({x, y, 100.0}, {x, y, 0.0}); }

// A box building: footprint rectangle, LoD1.2 from 0 to `height`.
Building box(std::uint32_t id, double x0, double y0, double x1, double y1, double height) {
  Building b;
  b.id = id;
  Polygon p;
  p.outer.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  b.footprint = {p};
  b.footprint_area_m2 = area(b.footprint);
  b.ground_z = 0.0;
  const std::vector<Eigen::Vector3d> corners = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  for (const Eigen::Vector3d& c : corners) b.lod12.vertices.push_back(c);
  for (const Eigen::Vector3d& c : corners) b.lod12.vertices.push_back(c + Eigen::Vector3d(0, 0, height));
  // Outward-facing triangles: bottom (down), top (up), four walls.
  b.lod12.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t a = k, c = (k + 1) % 4;
    b.lod12.triangles.push_back({a, c, c + 4});
    b.lod12.triangles.push_back({a, c + 4, a + 4});
  }
  b.lod12.surfaces.assign(b.lod12.triangles.size(), SurfaceType::Wall);
  b.quality.lod12_validity = b.quality.lod22_validity = "valid";
  return b;
}

// Two photos looking at the building centre from each of the four sides, 60 m out and 50 m up.
std::vector<View> ringOfObliques(const Eigen::Vector2d& centre) {
  std::vector<View> views;
  for (const Eigen::Vector2d& direction : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)})
    for (double side : {-8.0, 8.0}) {
      const Eigen::Vector2d across(-direction.y(), direction.x());
      const Eigen::Vector2d at = centre + 60.0 * direction + side * across;
      views.push_back(viewAt({at.x(), at.y(), 50.0}, {centre.x(), centre.y(), 5.0}));
    }
  return views;
}

TEST(SurveyArea, TheNearNadirPhotosGroundFootprints) {
  const std::vector<View> views = {nadirAt(0, 0), nadirAt(150, 0),
                                   viewAt({0, 0, 100}, {400, 0, 0})};  // an oblique: left out
  const MultiPolygon survey = surveyAreaOfPhotos(views, 0.0);
  // Two 200 x 100 m footprints overlapping by 50 m: 350 m x 100 m.
  EXPECT_NEAR(area(survey), 35000.0, 1.0);
  EXPECT_TRUE(contains(survey, Eigen::Vector2d(240, 40)));
  EXPECT_FALSE(contains(survey, Eigen::Vector2d(260, 0)));
  // At a ground 20 m higher the footprints shrink by a fifth.
  EXPECT_NEAR(area(surveyAreaOfPhotos({nadirAt(0, 0)}, 20.0)), 20000.0 * 0.64, 1.0);
  // Only obliques: the hull of where their axes meet the ground.
  const MultiPolygon obliques = surveyAreaOfPhotos(ringOfObliques({0, 0}), 0.0);
  EXPECT_TRUE(contains(obliques, Eigen::Vector2d(0, 0)));
  EXPECT_LT(area(obliques), 100.0 * 100.0);
}

TEST(PhotoCoverage, WallsSeenFromEverySideAndHiddenByANeighbour) {
  Progress::setQuiet(true);
  const std::vector<Building> alone = {box(1, -10, -10, 10, 10, 10)};
  std::vector<View> views = ringOfObliques({0, 0});
  views.push_back(nadirAt(0, 0));
  const std::vector<PhotoCoverage> seen = photoCoverage(alone, views);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NEAR(seen[0].walls_seen_fraction, 1.0, 1e-9);
  // The nadir photo and the obliques see the roof.
  EXPECT_EQ(seen[0].photos, 9);

  // A tall neighbour east, 4 m away, hides the east wall from the east photos: a quarter lost.
  const std::vector<Building> hidden = {alone[0], box(2, 14, -30, 24, 30, 40)};
  const std::vector<PhotoCoverage> behind = photoCoverage(hidden, views);
  EXPECT_NEAR(behind[0].walls_seen_fraction, 0.75, 0.05);

  // A neighbour against the east wall (a party wall) is not counted: the other three are seen.
  const std::vector<Building> terraced = {alone[0], box(2, 10.5, -10, 30, 10, 10)};
  EXPECT_NEAR(photoCoverage(terraced, views)[0].walls_seen_fraction, 1.0, 1e-9);

  // One photo a side is not enough for a wall (stereo needs two).
  std::vector<View> single;
  for (std::size_t k = 0; k < 8; k += 2) single.push_back(views[k]);
  EXPECT_NEAR(photoCoverage(alone, single)[0].walls_seen_fraction, 0.0, 1e-9);
}

TEST(SurveyEdge, KeepsTheSurveyedBuildingsAndFlagsTheEdge) {
  BuildingInventory inventory;
  inventory.buildings = {box(1, 0, 0, 10, 10, 8), box(2, 300, 0, 310, 10, 8), box(3, 300, 40, 310, 50, 8)};
  inventory.buildings[0].quality.photos = 12;
  inventory.buildings[1].quality.photos = 3;   // at the edge of the oblique views
  inventory.buildings[2].quality.photos = 12;  // outside, but seen as the surveyed one is
  const MultiPolygon survey = surveyAreaOfPhotos({nadirAt(0, 0)}, 0.0);

  BuildingInventory all = inventory;
  applySurveyEdge(all, survey, "photos", SurveyWithin::all);
  ASSERT_EQ(all.buildings.size(), 3u);
  EXPECT_EQ(all.buildings[0].quality.in_survey_area, true);
  EXPECT_EQ(all.buildings[0].quality.grade, "complete");
  EXPECT_EQ(all.buildings[1].quality.in_survey_area, false);
  EXPECT_EQ(all.buildings[1].quality.grade, "partial");
  EXPECT_EQ(all.buildings[1].quality.notes, "outside the survey area");
  EXPECT_EQ(all.buildings[2].quality.grade, "complete");
  EXPECT_EQ(all.survey.left_out, 0u);
  EXPECT_EQ(all.survey.within, "all");

  applySurveyEdge(inventory, survey, "photos", SurveyWithin::survey);
  ASSERT_EQ(inventory.buildings.size(), 2u);
  EXPECT_EQ(inventory.buildings[0].id, 1u);
  EXPECT_EQ(inventory.buildings[1].id, 3u);
  EXPECT_EQ(inventory.survey.left_out, 1u);
  EXPECT_EQ(inventory.survey.source, "photos");

  // Without an area nothing is marked or left out.
  BuildingInventory unsurveyed;
  unsurveyed.buildings = {box(1, 0, 0, 10, 10, 8)};
  applySurveyEdge(unsurveyed, {}, "photos", SurveyWithin::survey);
  ASSERT_EQ(unsurveyed.buildings.size(), 1u);
  EXPECT_FALSE(unsurveyed.buildings[0].quality.in_survey_area.has_value());
  EXPECT_EQ(unsurveyed.survey.source, "");

  EXPECT_THROW(surveyWithinFromName("inside"), Error);
}

TEST(SurveyEdge, AnIdWithARoofPartInsideIsKeptAndFlagged) {
  // The area ends at x = 100. Two touching houses in one id: its centroid (x = 105) outside, the
  // lower house's roof part inside; a one-part building the same way across the edge stays out.
  BuildingInventory inventory;
  inventory.buildings = {box(1, 80, 0, 130, 10, 8), box(2, 80, 20, 130, 30, 8)};
  for (Building& b : inventory.buildings) b.quality.photos = 3;
  inventory.buildings[0].roof_parts = {{{115.0, 5.0}, 300.0, 12.0}, {{90.0, 5.0}, 200.0, 8.0}};
  inventory.buildings[1].roof_parts = {{{105.0, 25.0}, 500.0, 8.0}};
  applySurveyEdge(inventory, surveyAreaOfPhotos({nadirAt(0, 0)}, 0.0), "photos", SurveyWithin::survey);
  ASSERT_EQ(inventory.buildings.size(), 1u);
  const BuildingQuality& q = inventory.buildings[0].quality;
  EXPECT_EQ(q.in_survey_area, true);
  EXPECT_TRUE(q.in_survey_area_by_a_roof_part);
  EXPECT_EQ(q.grade, "partial");
  EXPECT_EQ(q.notes, "in the survey area by one of its 2 roof parts only (may hold more than one building)");
  EXPECT_EQ(inventory.survey.left_out, 1u);
}

}  // namespace
}  // namespace aerial_lift
