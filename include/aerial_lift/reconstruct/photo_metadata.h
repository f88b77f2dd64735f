#pragma once
// What a photo's EXIF says that a survey needs (Exiv2): the GPS position, the orientation flag, the
// camera body and its focal length; and the copy of that EXIF onto a downscaled or upright-turned
// copy of the photo, so that COLMAP reads the same priors from it.

#include <filesystem>
#include <optional>
#include <string>

#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

struct PhotoMetadata {
  std::optional<GeodeticPoint> gps;  // WGS 84; height = GPSAltitude (above sea level or take-off: as the camera wrote it)
  int orientation = 1;               // EXIF Orientation 1..8 (1: as stored)
  std::string make, model;           // camera body, e.g. "DJI" "FC300X"
  double focal_mm = 0.0;             // 0 when absent
};

// Error "path: problem" when Exiv2 cannot read the file; a photo without EXIF gives the defaults.
PhotoMetadata readPhotoMetadata(const std::filesystem::path& path);

// Copies the EXIF of `from` onto `to` (written by us), with Orientation 1 and the pixel dimensions
// of `to`. Error naming `to` when Exiv2 cannot write it.
void copyPhotoMetadata(const std::filesystem::path& from, const std::filesystem::path& to, int width, int height);

}  // namespace aerial_lift
