#include "grid_projection.h"

#include <cpl_error.h>
#include <ogr_spatialref.h>
#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <mutex>
#include <set>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/quiet_gdal_errors.h"

namespace aerial_lift {
namespace {

using Transformation = std::unique_ptr<OGRCoordinateTransformation>;

OGRSpatialReference spatialReference(const std::string& definition) {
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(definition.c_str(), OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get()) != OGRERR_NONE)
    throw Error("cannot define " + definition + " with GDAL: " + CPLGetLastErrorMsg());
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // longitude, latitude; easting, northing
  return srs;
}

// A transformation PROJ calls exact enough (no ballpark operation), or nullptr.
Transformation strictTransformation(const OGRSpatialReference& from, const OGRSpatialReference& to) {
  OGRCoordinateTransformationOptions options;
  options.SetBallparkAllowed(false);
  return Transformation(OGRCreateCoordinateTransformation(&from, &to, options));
}

void noteOnce(const std::string& crs, const std::string& note) {
  static std::mutex mutex;
  static std::set<std::string> noted;
  const std::lock_guard<std::mutex> lock(mutex);
  if (noted.insert(crs).second) Progress::message("crs", note);
}

}  // namespace

struct GridProjection::Impl {
  Crs crs;
  bool pass_heights = true;
  Transformation forward, inverse;  // prototypes, cloned per thread
  struct Local {
    Transformation forward, inverse;
  };
  tbb::enumerable_thread_specific<Local> local;

  std::mutex clone_mutex;  // cloning reads the prototypes' spatial references, whose lazy state is not thread-safe

  OGRCoordinateTransformation& transformation(bool to_grid) {
    Local& mine = local.local();
    Transformation& handle = to_grid ? mine.forward : mine.inverse;
    if (!handle) {
      const std::lock_guard<std::mutex> lock(clone_mutex);
      handle.reset((to_grid ? forward : inverse)->Clone());
    }
    return *handle;
  }

  void run(std::vector<Eigen::Vector3d>& points, bool to_grid) {
    if (points.empty()) return;
    const std::size_t n = points.size();
    std::vector<double> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = points[i].x(), y[i] = points[i].y(), z[i] = points[i].z();
    std::vector<int> ok(n, 0);
    QuietGdalErrors quiet;
    transformation(to_grid).Transform(n, x.data(), y.data(), z.data(), nullptr, ok.data());
    for (std::size_t i = 0; i < n; ++i) {
      if (pass_heights) z[i] = points[i].z();
      if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
        std::ostringstream text;
        text.precision(12);
        text << "cannot convert (" << points[i].x() << ", " << points[i].y() << ") "
             << (to_grid ? "from WGS 84 to " + crs.code() : "from " + crs.code() + " to WGS 84")
             << " with PROJ (outside the CRS's area?)";
        throw Error(text.str());
      }
      points[i] = {x[i], y[i], z[i]};
    }
  }
};

GridProjection::GridProjection(const Crs& crs) : impl_(std::make_shared<Impl>()) {
  impl_->crs = crs;
  QuietGdalErrors quiet;
  // Always from 3-D WGS 84: PROJ's datum shifts use the ellipsoidal height, and for a target without
  // heights of its own it hands the input height back unchanged.
  const OGRSpatialReference wgs84 = spatialReference("EPSG:4979");
  if (crs.vertical_epsg != 0) {
    const OGRSpatialReference target = spatialReference(crs.code());
    impl_->forward = strictTransformation(wgs84, target);
    impl_->inverse = strictTransformation(target, wgs84);
    impl_->pass_heights = !impl_->forward || !impl_->inverse;
  }
  if (impl_->pass_heights) {
    const OGRSpatialReference horizontal = spatialReference("EPSG:" + std::to_string(crs.horizontal_epsg));
    impl_->forward = strictTransformation(wgs84, horizontal);
    impl_->inverse = strictTransformation(horizontal, wgs84);
    if (!impl_->forward || !impl_->inverse) {
      // Datums that PROJ knows no shift for (CGCS2000, for one, agrees with WGS 84 to centimetres).
      impl_->forward.reset(OGRCreateCoordinateTransformation(&wgs84, &horizontal));
      impl_->inverse.reset(OGRCreateCoordinateTransformation(&horizontal, &wgs84));
      if (!impl_->forward || !impl_->inverse)
        throw Error("PROJ has no transformation between WGS 84 and " + crs.code() + " (" + crs.name + "): " +
                    CPLGetLastErrorMsg());
      noteOnce(crs.code() + " datum", "PROJ knows no datum shift between WGS 84 and " + crs.code() + " (" + crs.name +
                                          "): its ballpark operation takes the datums as equal");
    }
    if (crs.vertical_epsg != 0)
      noteOnce(crs.code(), "PROJ has no geoid model for EPSG:" + std::to_string(crs.vertical_epsg) + " (" +
                               crs.name + "), only a ballpark operation: heights pass through unchanged "
                               "between it and WGS 84 (install the PROJ grid of that datum to convert them)");
  }
}

GridProjection::~GridProjection() = default;
GridProjection::GridProjection(const GridProjection&) = default;

void GridProjection::forward(std::vector<Eigen::Vector3d>& points) const { impl_->run(points, true); }
void GridProjection::inverse(std::vector<Eigen::Vector3d>& points) const { impl_->run(points, false); }

}  // namespace aerial_lift
