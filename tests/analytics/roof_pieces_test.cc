// Pieces of one roof: a building id whose walls no photos see joins the touching building with
// walls at about its roof height; pieces that touch only each other stay, as do buildings a storey
// apart, buildings without photo figures and buildings that do not touch.
#include "aerial_lift/analytics/roof_pieces.h"

#include <gtest/gtest.h>

namespace aerial_lift {
namespace {

Building piece(std::uint32_t id, double x0, double y0, double x1, double y1, double roof_z, std::optional<double> walls_seen) {
  Building b;
  b.id = id;
  Polygon p;
  p.outer.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  b.footprint = {p};
  b.roof_z_70p = roof_z;
  b.quality.walls_seen_fraction = walls_seen;
  return b;
}

TEST(RoofPieces, AWallLessPieceJoinsTheRoofItContinues) {
  const std::vector<Building> buildings = {
      piece(1, 0, 0, 30, 20, 14.1, 0.6),     // the roof's main part, its facades seen
      piece(2, 30.2, 0, 40, 20, 14.0, 0.02),  // a cut-off part of the same roof: no walls of its own
      piece(3, 40.1, 0, 60, 20, 18.0, 0.0),   // beyond it, a storey higher: touches only piece 2
      piece(4, 0, 20.3, 30, 30, 20.0, 0.05),  // against the main part, 6 m higher: a building of its own
      piece(5, 100, 0, 110, 10, 9.0, 0.0),    // two wall-less buildings at the edge of the photos
      piece(6, 110.2, 0, 120, 10, 9.2, 0.0),
      piece(7, 0, -10.4, 30, -0.6, 14.1, 0.01),  // 0.6 m away: does not touch
      piece(8, 30, 20.1, 40, 30, 14.2, std::nullopt),  // no photo figures: never a piece
  };
  const std::map<std::uint32_t, std::uint32_t> joins = roofPieces(buildings);
  EXPECT_EQ(joins, (std::map<std::uint32_t, std::uint32_t>{{2, 1}}));

  // The nearest roof height wins among touching buildings with walls.
  std::vector<Building> between = {piece(1, 0, 0, 10, 10, 10.0, 0.5), piece(2, 10.1, 0, 20, 10, 10.9, 0.0),
                                   piece(3, 20.1, 0, 30, 10, 11.2, 0.5)};
  EXPECT_EQ(roofPieces(between), (std::map<std::uint32_t, std::uint32_t>{{2, 3}}));

  PointChunk points;
  points.building_ids = {0, 1, 2, 2, 3, 2};
  EXPECT_EQ(joinRoofPieces(joins, points), 3u);
  EXPECT_EQ(points.building_ids, (std::vector<std::uint32_t>{0, 1, 1, 1, 3, 1}));
}

}  // namespace
}  // namespace aerial_lift
