#pragma once
// How well the photos of a survey saw each building of an inventory: the photos that see its roof
// and the share of its outside walls (party walls, against a neighbour, left out) seen in at least
// two photos (what multi-view stereo needs), with the
// LoD1.2 solids of all buildings as what hides one from a camera. Trees and terrain do not occlude
// here (they have no solid), so the figures are upper bounds where trees stand close.

#include <limits>
#include <vector>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

struct PhotoCoverageOptions {
  double sample_spacing_m = 2.0;    // between sample points on roofs and walls (at least)
  int max_samples_per_surface = 64; // roof or walls: larger buildings sample more sparsely
  double max_incidence_deg = 80.0;  // a surface seen more obliquely than this from a camera is not seen
  double roof_share = 0.5;          // a photo counts when it sees this share of the roof samples
  int min_wall_photos = 2;          // a wall sample is seen when this many photos see it
  double offset_m = 0.25;           // samples lie this far in front of their surface
  double party_wall_m = 1.0;        // a wall with another solid this close in front is a party wall: not counted
};

struct PhotoCoverage {
  int photos = 0;
  double walls_seen_fraction = std::numeric_limits<double>::quiet_NaN();  // by wall area
};

// One per building, in the order of `buildings`; in parallel over the buildings.
std::vector<PhotoCoverage> photoCoverage(const std::vector<Building>& buildings, const std::vector<View>& views,
                                         const PhotoCoverageOptions& options = {});

}  // namespace aerial_lift
