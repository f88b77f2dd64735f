#include "aerial_lift/geo/crs_transform.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <GeographicLib/UTMUPS.hpp>
#include <sstream>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// The false northing of the southern hemisphere: northings differ by this between hemispheres.
constexpr double kSouthFalseNorthing = 10'000'000.0;

std::string describe(const GeodeticPoint& point) {
  std::ostringstream text;
  text.precision(10);
  text << "latitude " << point.lat << ", longitude " << point.lon;
  return text.str();
}

}  // namespace

CrsTransform::CrsTransform(const Georeference& georeference, const Crs& target)
    : georeference_(georeference), target_(target) {
  if (target_.projected() && (target_.zone < 1 || target_.zone > 60))
    throw Error("target CRS " + target_.code() + " has no UTM zone 1 to 60");
}

CrsTransform::UtmPoint CrsTransform::toUtm(const GeodeticPoint& point) const {
  UtmPoint utm{};
  int zone = 0;
  bool north = true;
  try {
    GeographicLib::UTMUPS::Forward(point.lat, point.lon, zone, north, utm.easting, utm.northing,
                                   utm.convergence_deg, utm.scale, target_.zone);
  } catch (const GeographicLib::GeographicErr& e) {
    throw Error("cannot express the point at " + describe(point) + " in " + target_.code() + ": " +
                e.what());
  }
  if (north != target_.north)
    utm.northing += target_.north ? -kSouthFalseNorthing : kSouthFalseNorthing;
  return utm;
}

Eigen::Vector3d CrsTransform::fromEnu(const Eigen::Vector3d& enu) const {
  if (!target_.projected()) return enu;
  const GeodeticPoint point = georeference_.enuToGeodetic(enu);
  const UtmPoint utm = toUtm(point);
  return {utm.easting, utm.northing, point.height};
}

Eigen::Vector3d CrsTransform::toEnu(const Eigen::Vector3d& target_point) const {
  if (!target_.projected()) return target_point;
  // GeographicLib reverses a northing in its own hemisphere; move it there first.
  bool north = target_.north;
  double northing = target_point.y();
  if (north && northing < 0) {
    north = false;
    northing += kSouthFalseNorthing;
  } else if (!north && northing >= kSouthFalseNorthing) {
    north = true;
    northing -= kSouthFalseNorthing;
  }
  GeodeticPoint point;
  point.height = target_point.z();
  try {
    GeographicLib::UTMUPS::Reverse(target_.zone, north, target_point.x(), northing, point.lat,
                                   point.lon);
  } catch (const GeographicLib::GeographicErr& e) {
    std::ostringstream text;
    text.precision(12);
    text << "cannot convert (" << target_point.x() << ", " << target_point.y() << ") of "
         << target_.code() << " to geodetic: " << e.what();
    throw Error(text.str());
  }
  return georeference_.geodeticToEnu(point);
}

void CrsTransform::fromEnu(std::vector<Eigen::Vector3d>& points_in_out) const {
  if (!target_.projected()) return;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, points_in_out.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t i = range.begin(); i != range.end(); ++i)
                        points_in_out[i] = fromEnu(points_in_out[i]);
                    });
}

double CrsTransform::gridConvergenceDeg(const Eigen::Vector3d& enu) const {
  return target_.projected() ? toUtm(georeference_.enuToGeodetic(enu)).convergence_deg : 0.0;
}

double CrsTransform::scaleFactor(const Eigen::Vector3d& enu) const {
  return target_.projected() ? toUtm(georeference_.enuToGeodetic(enu)).scale : 1.0;
}

}  // namespace aerial_lift
