#pragma once
// A small hand-made building inventory for the building exporters' tests: a box, an L with a
// courtyard and a gable-roofed house with an LoD 2.2 model, placed in Shenzhen or Sydney.

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/geo/georeference.h"

namespace aerial_lift::testing {

// 22.5431 N 113.9366 E (UTM zone 49 N, EPSG:32649), height 0.
Georeference shenzhenGeoreference();
// 33.8688 S 151.2093 E (UTM zone 56 S, EPSG:32756), height 30.
Georeference sydneyGeoreference();

// Building 1: box, footprint (0,0)-(20,12) ENU (its first corner is the ENU origin), ground 2 m,
//             flat roof at 14 m: 240 m2, 2880 m3.
// Building 2: L (40,-50)-(80,-35) + (40,-35)-(55,-10) with the courtyard hole (45,-45)-(50,-40),
//             ground 1.5 m, flat roof at 21.5 m: 950 m2, 19000 m3.
// Building 3: house (-50,10)-(-35,20), ground 3 m, eaves 9 m, ridge along x at y = 15, 13 m:
//             150 m2, LoD 1.2 up to roof_z_70p = 11.8 m, LoD 2.2 gable roof, 1200 m3.
// Meshes are closed and outward-oriented; centroids come from `georeference`.
BuildingInventory testInventory(const Georeference& georeference);

}  // namespace aerial_lift::testing
