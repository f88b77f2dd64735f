#include "aerial_lift/geo/crs.h"

namespace aerial_lift {

std::string Crs::code() const {
  return kind == Kind::Utm ? "EPSG:" + std::to_string(epsg) : std::string("ENU");
}

std::string Crs::ogcUrl() const {
  return kind == Kind::Utm ? "https://www.opengis.net/def/crs/EPSG/0/" + std::to_string(epsg)
                           : std::string();
}

}  // namespace aerial_lift
