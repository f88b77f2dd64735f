#pragma once
// Pieces of one roof that the building ids cut apart: a building id whose walls the photos do not
// see is no building of its own when its footprint touches a building with walls at about the same
// roof height (the cut edges inside one roof are no facade). Such pieces join their neighbour (the
// instance field splits large roofs where its prototypes do; SAM cuts them per view).

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct RoofPieceOptions {
  double max_walls_seen = 0.1;  // a piece: less than this share of its walls seen in two photos
  double max_gap_m = 0.5;       // its footprint this close to the neighbour's
  double max_step_m = 1.5;      // roof heights (70th percentiles) this close: less than half a storey
};

// Building id -> the id it joins, for every piece among `buildings` (which need photo coverage
// figures: buildings without them are never pieces). A piece joins the touching building with
// walls seen whose roof height is nearest its own; pieces that touch only other pieces stay.
std::map<std::uint32_t, std::uint32_t> roofPieces(const std::vector<Building>& buildings, const RoofPieceOptions& options = {});

// Gives the points of every piece the id it joins; the number of points changed.
std::size_t joinRoofPieces(const std::map<std::uint32_t, std::uint32_t>& pieces, PointChunk& points);

}  // namespace aerial_lift
