#pragma once
// A WGS 84 geodetic position: latitude and longitude in degrees, ellipsoidal height in metres.

namespace aerial_lift {

struct GeodeticPoint {
  double lat = 0.0;
  double lon = 0.0;
  double height = 0.0;  // above the WGS 84 ellipsoid
};

}  // namespace aerial_lift
