#include "aerial_lift/ingest/footprint_reader.h"

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <mutex>

#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/geo/quiet_gdal_errors.h"
#include "aerial_lift/geometry/polygon_validity.h"

namespace aerial_lift {
namespace {

bool polygonal(OGRwkbGeometryType type) {
  const OGRwkbGeometryType flat = wkbFlatten(type);
  return flat == wkbPolygon || flat == wkbMultiPolygon;
}

// The polygons of a (multi)polygon or of a collection MakeValid returned.
std::vector<const OGRPolygon*> polygonsOf(const OGRGeometry& geometry) {
  std::vector<const OGRPolygon*> polygons;
  const OGRwkbGeometryType flat = wkbFlatten(geometry.getGeometryType());
  if (flat == wkbPolygon) {
    polygons.push_back(geometry.toPolygon());
  } else if (flat == wkbMultiPolygon || flat == wkbGeometryCollection) {
    for (const OGRGeometry* part : *geometry.toGeometryCollection())
      for (const OGRPolygon* polygon : polygonsOf(*part)) polygons.push_back(polygon);
  }
  return polygons;
}

// Converts layer coordinates to ENU: through the CRS transform of a projected layer, else through
// WGS 84 geodetic.
class LayerFrame {
 public:
  LayerFrame(const OGRSpatialReference& srs, const Georeference& georeference, double height, const std::string& source)
      : georeference_(georeference), height_(height) {
    if (srs.IsProjected()) {
      const char* code = srs.GetAuthorityCode(nullptr);
      const char* authority = srs.GetAuthorityName(nullptr);
      std::string definition;
      if (code && authority && std::string(authority) == "EPSG") {
        definition = std::string("EPSG:") + code;
      } else {
        char* wkt = nullptr;
        const bool exported = srs.exportToWkt(&wkt) == OGRERR_NONE && wkt;
        definition = exported ? wkt : "";
        CPLFree(wkt);
        if (!exported) throw Error(source + ": its layer CRS cannot be written as WKT by GDAL: " + CPLGetLastErrorMsg());
      }
      try {
        projected_ = std::make_unique<CrsTransform>(georeference, crsFromDefinition(definition));
      } catch (const Error& e) {
        throw Error(source + ": " + e.what());
      }
      crs_ = projected_->target().code();
    } else {
      OGRSpatialReference wgs84;
      if (wgs84.importFromEPSG(4326) != OGRERR_NONE)
        throw Error(source + ": GDAL has no EPSG:4326 (is PROJ's proj.db installed? Debian: proj-data)");
      wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      OGRSpatialReference own(srs);
      own.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      to_wgs84_.reset(OGRCreateCoordinateTransformation(&own, &wgs84));
      from_wgs84_.reset(OGRCreateCoordinateTransformation(&wgs84, &own));
      if (!to_wgs84_ || !from_wgs84_) throw Error(source + ": PROJ cannot convert its CRS to WGS 84");
      crs_ = srs.GetName() ? srs.GetName() : "geographic";
    }
  }

  const std::string& crs() const { return crs_; }

  std::vector<Eigen::Vector2d> toEnu(std::vector<Eigen::Vector2d> points) const {
    std::vector<Eigen::Vector3d> lifted;
    for (const Eigen::Vector2d& p : points) lifted.emplace_back(p.x(), p.y(), height_);
    if (projected_) {
      projected_->toEnu(lifted);
    } else {
      for (Eigen::Vector3d& p : lifted) {
        double x = p.x(), y = p.y();
        if (!to_wgs84_->Transform(1, &x, &y)) throw Error("cannot convert a footprint vertex to WGS 84");
        p = georeference_.geodeticToEnu({y, x, height_});
      }
    }
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = lifted[k].head<2>();
    return points;
  }

  // The layer-CRS envelope of an ENU window (its corners and edge midpoints, converted).
  OGREnvelope envelope(const Eigen::AlignedBox2d& window) const {
    OGREnvelope envelope;
    for (double u : {0.0, 0.5, 1.0})
      for (double v : {0.0, 0.5, 1.0}) {
        const Eigen::Vector2d enu = window.min() + (window.max() - window.min()).cwiseProduct(Eigen::Vector2d(u, v));
        Eigen::Vector3d point(enu.x(), enu.y(), 0.0);
        if (projected_) {
          point = projected_->fromEnu(point);
        } else {
          const GeodeticPoint geodetic = georeference_.enuToGeodetic(point);
          double x = geodetic.lon, y = geodetic.lat;
          if (!from_wgs84_->Transform(1, &x, &y)) throw Error("PROJ cannot convert the data's extent to the layer's CRS");
          point = {x, y, 0.0};
        }
        envelope.Merge(point.x(), point.y());
      }
    return envelope;
  }

 private:
  const Georeference& georeference_;
  double height_;
  std::unique_ptr<CrsTransform> projected_;
  std::unique_ptr<OGRCoordinateTransformation> to_wgs84_, from_wgs84_;
  std::string crs_;
};

Ring ringOf(const OGRLinearRing& ring, const LayerFrame& frame) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < ring.getNumPoints(); ++i) {
    const Eigen::Vector2d p(ring.getX(i), ring.getY(i));
    if (points.empty() || (p - points.back()).norm() > 1e-9) points.push_back(p);
  }
  if (points.size() > 1 && (points.front() - points.back()).norm() <= 1e-9) points.pop_back();
  Ring result;
  result.points = frame.toEnu(std::move(points));
  return result;
}

OGRLayer* polygonLayer(GDALDataset& dataset, const std::string& name, const std::string& source) {
  if (!name.empty()) {
    OGRLayer* layer = dataset.GetLayerByName(name.c_str());
    if (!layer) throw Error(source + ": no layer \"" + name + "\"");
    return layer;
  }
  for (OGRLayer* layer : dataset.GetLayers())
    if (polygonal(layer->GetGeomType()) || wkbFlatten(layer->GetGeomType()) == wkbUnknown) return layer;
  throw Error(source + ": holds no polygon layer");
}

}  // namespace

FootprintRead readFootprints(const std::string& source, const std::string& id_field, const Georeference& georeference,
                             double height_m, const Eigen::AlignedBox2d& enu_window) {
  if (source.rfind("PG:", 0) == 0 && source.find("password") != std::string::npos)
    throw Error("--footprints PG:...: give the password through PGPASSWORD or ~/.pgpass, not in the connection string "
                "(it would be written into run.json and messages)");
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  QuietGdalErrors quiet;
  const std::size_t bar = source.rfind('|');
  const std::string path = bar == std::string::npos ? source : source.substr(0, bar);
  const std::string layer_name = bar == std::string::npos ? "" : source.substr(bar + 1);
  GDALDatasetUniquePtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!dataset) throw Error(source + ": cannot be opened as vector data by GDAL: " + CPLGetLastErrorMsg());
  OGRLayer* layer = polygonLayer(*dataset, layer_name, source);
  const OGRFeatureDefn* definition = layer->GetLayerDefn();
  const int field = id_field.empty() ? -1 : definition->GetFieldIndex(id_field.c_str());
  if (!id_field.empty() && field < 0) {
    std::string fields;
    for (int i = 0; i < definition->GetFieldCount(); ++i)
      fields += (fields.empty() ? "" : ", ") + std::string(definition->GetFieldDefn(i)->GetNameRef());
    throw Error(source + ": layer " + layer->GetName() + " has no field \"" + id_field + "\" (fields: " + fields + ")");
  }
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  if (!srs) throw Error(source + ": layer " + std::string(layer->GetName()) + " has no CRS");
  const LayerFrame frame(*srs, georeference, height_m, source);

  FootprintRead read;
  read.layer = layer->GetName();
  read.crs = frame.crs();
  if (enu_window.isEmpty()) throw Error(source + ": the data covers no area to read footprints for");
  OGREnvelope window;
  try {
    window = frame.envelope(enu_window);
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  layer->SetSpatialFilterRect(window.MinX, window.MinY, window.MaxX, window.MaxY);
  layer->ResetReading();
  for (auto& feature : *layer) {
    ++read.features;
    const OGRGeometry* geometry = feature->GetGeometryRef();
    if (!geometry || !polygonal(geometry->getGeometryType())) {
      ++read.without_polygon;
      continue;
    }
    std::unique_ptr<OGRGeometry> repaired;
    if (!geometry->IsValid()) {
      repaired.reset(geometry->MakeValid());
      geometry = repaired.get();
    }
    OfficialFootprint footprint;
    if (id_field.empty()) footprint.id = std::to_string(feature->GetFID());
    else footprint.id = feature->IsFieldSetAndNotNull(field) ? feature->GetFieldAsString(field) : "";
    if (footprint.id.empty()) {
      ++read.without_id;
      continue;
    }
    bool valid = geometry != nullptr;
    if (valid)
      for (const OGRPolygon* part : polygonsOf(*geometry)) {
        if (part->IsEmpty() || !part->getExteriorRing()) continue;  // POLYGON EMPTY (OSM extracts have them)
        Polygon polygon;
        try {
          polygon.outer = ringOf(*part->getExteriorRing(), frame);
          for (int h = 0; h < part->getNumInteriorRings(); ++h) polygon.holes.push_back(ringOf(*part->getInteriorRing(h), frame));
        } catch (const Error& e) {
          throw Error(source + ": feature " + std::to_string(feature->GetFID()) + " (" + id_field + " " + footprint.id +
                      "): " + e.what());
        }
        orient(polygon);
        valid = valid && isValid(polygon);
        footprint.outline.push_back(std::move(polygon));
      }
    if (!valid || footprint.outline.empty()) {
      ++read.invalid;
      continue;
    }
    read.footprints.push_back(std::move(footprint));
  }
  return read;
}

}  // namespace aerial_lift
