#include "aerial_lift/reconstruct/photo_metadata.h"

#include <exiv2/exiv2.hpp>

#include <cmath>
#include <mutex>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// Exiv2 is not thread-safe while it initialises its tables; photos are read one at a time.
std::mutex& exivMutex() {
  static std::mutex mutex;
  return mutex;
}

std::optional<double> rational(const Exiv2::ExifData& exif, const char* key, long index = 0) {
  const auto found = exif.findKey(Exiv2::ExifKey(key));
  if (found == exif.end() || found->count() <= static_cast<long>(index)) return std::nullopt;
  const Exiv2::Rational r = found->toRational(index);
  if (r.second == 0) return std::nullopt;
  return static_cast<double>(r.first) / r.second;
}

std::optional<std::string> text(const Exiv2::ExifData& exif, const char* key) {
  const auto found = exif.findKey(Exiv2::ExifKey(key));
  if (found == exif.end()) return std::nullopt;
  std::string value = found->toString();
  while (!value.empty() && (value.back() == '\0' || value.back() == ' ')) value.pop_back();
  return value;
}

// Degrees from the three rationals (degrees, minutes, seconds) of a GPS coordinate.
std::optional<double> degrees(const Exiv2::ExifData& exif, const char* key) {
  const auto d = rational(exif, key, 0), m = rational(exif, key, 1), s = rational(exif, key, 2);
  if (!d || !m || !s) return std::nullopt;
  return *d + *m / 60.0 + *s / 3600.0;
}

std::optional<GeodeticPoint> gpsOf(const Exiv2::ExifData& exif) {
  const auto lat = degrees(exif, "Exif.GPSInfo.GPSLatitude"), lon = degrees(exif, "Exif.GPSInfo.GPSLongitude");
  if (!lat || !lon) return std::nullopt;
  GeodeticPoint point;
  point.lat = text(exif, "Exif.GPSInfo.GPSLatitudeRef").value_or("N") == "S" ? -*lat : *lat;
  point.lon = text(exif, "Exif.GPSInfo.GPSLongitudeRef").value_or("E") == "W" ? -*lon : *lon;
  const auto altitude = rational(exif, "Exif.GPSInfo.GPSAltitude");
  const auto below = exif.findKey(Exiv2::ExifKey("Exif.GPSInfo.GPSAltitudeRef"));
  const bool below_sea = below != exif.end() && below->toLong() == 1;
  point.height = altitude ? (below_sea ? -*altitude : *altitude) : 0.0;
  if (!(std::abs(point.lat) <= 90) || !(std::abs(point.lon) <= 180) || (point.lat == 0 && point.lon == 0))
    return std::nullopt;  // (0, 0) is what cameras write without a fix
  return point;
}

}  // namespace

PhotoMetadata readPhotoMetadata(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(exivMutex());
  PhotoMetadata metadata;
  try {
    auto image = Exiv2::ImageFactory::open(path.string());
    image->readMetadata();
    const Exiv2::ExifData& exif = image->exifData();
    if (exif.empty()) return metadata;
    metadata.gps = gpsOf(exif);
    const auto orientation = exif.findKey(Exiv2::ExifKey("Exif.Image.Orientation"));
    if (orientation != exif.end()) {
      const long value = orientation->toLong();
      metadata.orientation = value >= 1 && value <= 8 ? static_cast<int>(value) : 1;
    }
    metadata.make = text(exif, "Exif.Image.Make").value_or("");
    metadata.model = text(exif, "Exif.Image.Model").value_or("");
    metadata.focal_mm = rational(exif, "Exif.Photo.FocalLength").value_or(0.0);
  } catch (const std::exception& e) {  // Exiv2::Error, and the standard errors of a corrupt file
    throw fileError(path, std::string("cannot read its metadata: ") + e.what());
  }
  return metadata;
}

void copyPhotoMetadata(const std::filesystem::path& from, const std::filesystem::path& to, int width, int height) {
  const std::lock_guard<std::mutex> lock(exivMutex());
  try {
    auto source = Exiv2::ImageFactory::open(from.string());
    source->readMetadata();
    Exiv2::ExifData exif = source->exifData();
    if (exif.empty()) return;
    exif["Exif.Image.Orientation"] = static_cast<std::uint16_t>(1);
    exif["Exif.Photo.PixelXDimension"] = static_cast<std::uint32_t>(width);
    exif["Exif.Photo.PixelYDimension"] = static_cast<std::uint32_t>(height);
    // The sensor resolution tags describe the original pixels: a focal length prior read from them
    // would be off by the scale of the copy, so they go (the 35 mm equivalent stays true).
    for (const char* key : {"Exif.Photo.FocalPlaneXResolution", "Exif.Photo.FocalPlaneYResolution",
                            "Exif.Photo.FocalPlaneResolutionUnit"}) {
      const auto found = exif.findKey(Exiv2::ExifKey(key));
      if (found != exif.end()) exif.erase(found);
    }
    // The embedded thumbnail shows the photo as it was; drop it rather than keep a wrong one.
    Exiv2::ExifThumb(exif).erase();
    auto target = Exiv2::ImageFactory::open(to.string());
    target->setExifData(exif);
    target->writeMetadata();
  } catch (const std::exception& e) {
    throw fileError(to, std::string("cannot write the photo's metadata: ") + e.what());
  }
}

}  // namespace aerial_lift
