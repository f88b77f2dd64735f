#include "aerial_lift/geo/crs_transform.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "grid_projection.h"

namespace aerial_lift {
namespace {

// The false northing of the southern hemisphere: northings differ by this between hemispheres.
constexpr double kSouthFalseNorthing = 10'000'000.0;
// Points go through PROJ in blocks of this many.
constexpr std::size_t kBlock = 4096;

std::string describe(const GeodeticPoint& point) {
  std::ostringstream text;
  text.precision(10);
  text << "latitude " << point.lat << ", longitude " << point.lon;
  return text.str();
}

Eigen::Vector3d lonLatHeight(const GeodeticPoint& point) { return {point.lon, point.lat, point.height}; }
GeodeticPoint geodetic(const Eigen::Vector3d& lon_lat_height) {
  return {lon_lat_height.y(), lon_lat_height.x(), lon_lat_height.z()};
}

template <typename Convert>
void inParallel(std::vector<Eigen::Vector3d>& points, const Convert& convert) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), kBlock),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<Eigen::Vector3d> block(points.begin() + range.begin(), points.begin() + range.end());
                      convert(block);
                      std::copy(block.begin(), block.end(), points.begin() + range.begin());
                    });
}

}  // namespace

CrsTransform::CrsTransform(const Georeference& georeference, const Crs& target)
    : georeference_(georeference), target_(target) {
  if (target_.kind == Crs::Kind::Utm && (target_.zone < 1 || target_.zone > 60))
    throw Error("target CRS " + target_.code() + " has no UTM zone 1 to 60");
  if (target_.kind == Crs::Kind::Projected) projection_ = std::make_unique<GridProjection>(target_);
}

CrsTransform::~CrsTransform() = default;

CrsTransform::CrsTransform(const CrsTransform& other)
    : georeference_(other.georeference_),
      target_(other.target_),
      projection_(other.projection_ ? std::make_unique<GridProjection>(*other.projection_) : nullptr) {}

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

Eigen::Vector3d CrsTransform::utmToGeodetic(const Eigen::Vector3d& utm) const {
  // GeographicLib reverses a northing in its own hemisphere; move it there first.
  bool north = target_.north;
  double northing = utm.y();
  if (north && northing < 0) {
    north = false;
    northing += kSouthFalseNorthing;
  } else if (!north && northing >= kSouthFalseNorthing) {
    north = true;
    northing -= kSouthFalseNorthing;
  }
  GeodeticPoint point;
  point.height = utm.z();
  try {
    GeographicLib::UTMUPS::Reverse(target_.zone, north, utm.x(), northing, point.lat, point.lon);
  } catch (const GeographicLib::GeographicErr& e) {
    std::ostringstream text;
    text.precision(12);
    text << "cannot convert (" << utm.x() << ", " << utm.y() << ") of " << target_.code()
         << " to geodetic: " << e.what();
    throw Error(text.str());
  }
  return lonLatHeight(point);
}

void CrsTransform::geodeticToTarget(std::vector<Eigen::Vector3d>& points) const {
  if (projection_) return projection_->forward(points);
  for (Eigen::Vector3d& p : points) {
    const UtmPoint utm = toUtm(geodetic(p));
    p = {utm.easting, utm.northing, p.z()};
  }
}

void CrsTransform::targetToGeodetic(std::vector<Eigen::Vector3d>& points) const {
  if (projection_) return projection_->inverse(points);
  for (Eigen::Vector3d& p : points) p = utmToGeodetic(p);
}

Eigen::Vector3d CrsTransform::fromEnu(const Eigen::Vector3d& enu) const {
  std::vector<Eigen::Vector3d> point{enu};
  fromEnu(point);
  return point.front();
}

Eigen::Vector3d CrsTransform::toEnu(const Eigen::Vector3d& target_point) const {
  std::vector<Eigen::Vector3d> point{target_point};
  toEnu(point);
  return point.front();
}

void CrsTransform::fromEnu(std::vector<Eigen::Vector3d>& points_in_out) const {
  if (!target_.projected()) return;
  const auto convert = [&](std::vector<Eigen::Vector3d>& block) {
    for (Eigen::Vector3d& p : block) p = lonLatHeight(georeference_.enuToGeodetic(p));
    geodeticToTarget(block);
  };
  if (points_in_out.size() <= kBlock) return convert(points_in_out);
  inParallel(points_in_out, convert);
}

void CrsTransform::toEnu(std::vector<Eigen::Vector3d>& points_in_out) const {
  if (!target_.projected()) return;
  const auto convert = [&](std::vector<Eigen::Vector3d>& block) {
    targetToGeodetic(block);
    for (Eigen::Vector3d& p : block) p = georeference_.geodeticToEnu(geodetic(p));
  };
  if (points_in_out.size() <= kBlock) return convert(points_in_out);
  inParallel(points_in_out, convert);
}

GeodeticPoint CrsTransform::toGeodetic(const Eigen::Vector3d& target_point) const {
  if (!target_.projected()) return georeference_.enuToGeodetic(target_point);
  std::vector<Eigen::Vector3d> point{target_point};
  targetToGeodetic(point);
  return geodetic(point.front());
}

double CrsTransform::gridConvergenceDeg(const Eigen::Vector3d& enu) const {
  if (!target_.projected()) return 0.0;
  const GeodeticPoint point = georeference_.enuToGeodetic(enu);
  if (!projection_) return toUtm(point).convergence_deg;
  // The grid direction of a short step due north: grid north lies that angle anticlockwise of it.
  constexpr double kStepDeg = 1e-5;
  std::vector<Eigen::Vector3d> ends = {lonLatHeight(point), {point.lon, point.lat + kStepDeg, point.height}};
  projection_->forward(ends);
  const Eigen::Vector3d step = ends[1] - ends[0];
  return -std::atan2(step.x(), step.y()) * 180.0 / M_PI;
}

double CrsTransform::scaleFactor(const Eigen::Vector3d& enu) const {
  if (!target_.projected()) return 1.0;
  const GeodeticPoint point = georeference_.enuToGeodetic(enu);
  if (!projection_) return toUtm(point).scale;
  // Grid length of a 10 m geodesic on the ellipsoid (conformal projections: in any direction).
  constexpr double kStepM = 10.0;
  double lat = 0, lon = 0;
  GeographicLib::Geodesic::WGS84().Direct(point.lat, point.lon, 90.0, kStepM, lat, lon);
  std::vector<Eigen::Vector3d> ends = {{point.lon, point.lat, 0.0}, {lon, lat, 0.0}};
  projection_->forward(ends);
  return (ends[1] - ends[0]).head<2>().norm() / kStepM;
}

}  // namespace aerial_lift
