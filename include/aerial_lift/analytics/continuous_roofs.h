#pragma once
// Joins building ids whose roofs run on into each other without a step: the pieces of one roof
// that the instances split where SAM cut it in most photos (along a ridge, a valley, a facet
// border). Each id's highest point per ground-plan cell gives its roof surface; two ids meet where
// their cells coincide or touch, and their roofs are continuous there when the two surfaces lie
// within a height tolerance. Ids whose meeting border is mostly continuous (and long enough to be
// a border, not a corner) become one. Touching buildings of different heights meet at a step and
// stay apart; two touching flat roofs at one height cannot be told from one roof and are joined.

#include <cstdint>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct ContinuousRoofOptions {
  double cell_m = 1.0;             // ground-plan cells of the roof surfaces
  double height_tolerance_m = 0.75;  // surfaces closer than this at a border are continuous
  double min_continuous_share = 0.6;  // share of the border's cell pairs that must be continuous
  int min_border_pairs = 8;         // fewer meeting cell pairs are a corner, not a border
};

// Rewrites `points.building_ids` (id 0 untouched): each joined set of ids takes its smallest id.
// Returns how many ids were joined into another.
int joinContinuousRoofs(PointChunk& points, const ContinuousRoofOptions& options);

}  // namespace aerial_lift
