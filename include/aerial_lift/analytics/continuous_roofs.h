#pragma once
// Building ids that follow the continuity of the roofs, from each id's roof surface: its highest
// point per ground-plan cell (walls and the ground below do not count).
// - Split at steps: an id whose roof falls into pieces that step by more than a few metres against
//   each other is several buildings — the terrace houses, or the neighbours, that SAM put in one
//   mask often enough for the instances to share an id. (A building whose wing rises above the
//   rest is split too: its wings become ids of their own.)
// - Join continuous roofs: two ids meeting where their surfaces lie within a height tolerance along
//   most of a border (not only a corner) are one roof — the slopes of a ridge that SAM cut in most
//   photos. Two touching flat roofs at one height cannot be told from one roof and are joined too,
//   so this is off by default.

#include <cstdint>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct ContinuousRoofOptions {
  double cell_m = 1.0;             // ground-plan cells of the roof surfaces
  double height_tolerance_m = 0.75;  // surfaces closer than this at a border are continuous
  double min_continuous_share = 0.6;  // share of the border's cell pairs that must be continuous
  int min_border_pairs = 8;         // fewer meeting cell pairs are a corner, not a border
  double split_step_m = 2.0;        // an id's roof pieces apart by a larger step become ids of their own
  double min_piece_area_m2 = 40.0;  // smaller pieces keep their id
};

// Splits each id's roof where it steps by more than split_step_m: pieces of at least
// min_piece_area_m2 other than the largest get new ids. Returns how many new ids there are.
int splitRoofsAtSteps(PointChunk& points, const ContinuousRoofOptions& options);

// Rewrites `points.building_ids` (id 0 untouched): each joined set of ids takes its smallest id.
// Returns how many ids were joined into another.
int joinContinuousRoofs(PointChunk& points, const ContinuousRoofOptions& options);

}  // namespace aerial_lift
