#pragma once
// Keeps GDAL from printing errors while in scope (CPLQuietErrorHandler); the caller reports them
// through Error. Used wherever we call GDAL/OGR: CRS definitions, GeoPackage writing.

#include <cpl_error.h>

namespace aerial_lift {

class QuietGdalErrors {
 public:
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

}  // namespace aerial_lift
