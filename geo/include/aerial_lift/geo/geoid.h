#pragma once
// Heights above sea level — what a photo's EXIF GPSAltitude holds — as WGS 84 ellipsoidal heights,
// the heights of the ENU frame and of every export: the EGM96 geoid through PROJ (its grid
// egm96_15.gtx comes with Debian's proj-data).

#include <optional>
#include <vector>

#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

// The positions with their heights taken as EGM96 (sea level) and returned ellipsoidal; nullopt when
// PROJ has no geoid grid to convert them with.
std::optional<std::vector<GeodeticPoint>> seaLevelToEllipsoidal(const std::vector<GeodeticPoint>& sea_level);

}  // namespace aerial_lift
