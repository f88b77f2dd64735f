#include "aerial_lift/exporters/gpkg_writer.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <mutex>
#include <variant>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/geo/quiet_gdal_errors.h"
#include "aerial_lift/exporters/ogr_building_geometry.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace {

// GDAL's SQLite messages quote the whole statement ("sqlite3_exec(CREATE TABLE ...) failed:
// database or disk is full", kilobytes of SQL): the reason is kept, the statement left out.
std::string withoutStatement(const std::string& gdal_message) {
  const std::string failed = ") failed: ";
  const std::size_t at = gdal_message.rfind(failed);
  if (gdal_message.rfind("sqlite3_", 0) != 0 || at == std::string::npos) return gdal_message;
  return "SQLite: " + gdal_message.substr(at + failed.size());
}

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

class GeoPackageBuilder {
 public:
  GeoPackageBuilder(const std::filesystem::path& destination, const BuildingExportContext& context)
      : destination_(destination), context_(context) {
    if (context.crs.projected()) {
      if (srs_.SetFromUserInput(context.crs.code().c_str()) != OGRERR_NONE) fail("cannot define " + context.crs.code());
    } else if (srs_.importFromWkt(context.crs.wkt1.c_str()) != OGRERR_NONE) {
      fail("cannot read the WKT of " + context.crs.name);
    }
    srs_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  }

  void write(const std::filesystem::path& file, const std::vector<ProjectedBuilding>& buildings) {
    static std::once_flag registered;
    std::call_once(registered, [] { GDALAllRegister(); });
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    if (!driver) fail("GDAL has no GPKG driver");
    DatasetPtr dataset(driver->Create(file.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!dataset) fail("cannot be created");
    if (!context_.run_id.empty()) dataset->SetMetadataItem("run_id", context_.run_id.c_str());
    if (!context_.software.empty()) dataset->SetMetadataItem("software", context_.software.c_str());

    OGRLayer* footprints = layer(*dataset, "buildings", "building footprints, z = ground height");
    OGRLayer* lod12 = layer(*dataset, "lod12", "LoD 1.2 solids (triangles)");
    OGRLayer* lod22 = layer(*dataset, "lod22", "LoD 2.2 solids (triangles) where roof planes were found");
    if (dataset->StartTransaction() != OGRERR_NONE) fail("cannot start a transaction");
    for (const ProjectedBuilding& building : buildings) {
      add(*footprints, building, footprintGeometry(building, true).get());
      add(*lod12, building, meshMultiPolygon(building.lod12).get());
      if (building.lod22) add(*lod22, building, meshMultiPolygon(*building.lod22).get());
    }
    if (dataset->CommitTransaction() != OGRERR_NONE) fail("cannot commit");
    CPLErrorReset();
    dataset.reset();
    if (CPLGetLastErrorType() >= CE_Failure) fail("cannot be closed");
  }

 private:
  OGRLayer* layer(GDALDataset& dataset, const char* name, const char* description) {
    const std::string description_option = std::string("DESCRIPTION=") + description;
    const char* const options[] = {"GEOMETRY_NAME=geom", "FID=fid", description_option.c_str(),
                                   nullptr};
    OGRLayer* layer = dataset.CreateLayer(name, &srs_, wkbMultiPolygon25D, const_cast<char**>(options));
    if (!layer) fail(std::string("cannot create layer ") + name);
    for (const BuildingAttribute& attribute : buildingAttributes()) {
      const OGRFieldType type = attribute.type == AttributeType::Integer ? OFTInteger64
                                : attribute.type == AttributeType::Real  ? OFTReal
                                                                         : OFTString;
      OGRFieldDefn field(attribute.name.c_str(), type);
      if (layer->CreateField(&field) != OGRERR_NONE)
        fail(std::string("cannot create field ") + attribute.name + " in layer " + name);
    }
    return layer;
  }

  void add(OGRLayer& layer, const ProjectedBuilding& building, const OGRGeometry* geometry) {
    OGRFeature feature(layer.GetLayerDefn());
    for (std::size_t i = 0; i < building.attributes.size(); ++i) {
      const int field = static_cast<int>(i);
      std::visit(
          [&](const auto& value) {
            using T = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<T, std::monostate>)
              feature.SetFieldNull(field);
            else if constexpr (std::is_same_v<T, std::int64_t>)
              feature.SetField(field, static_cast<GIntBig>(value));
            else if constexpr (std::is_same_v<T, double>)
              feature.SetField(field, value);
            else
              feature.SetField(field, value.c_str());
          },
          building.attributes[i]);
    }
    if (feature.SetGeometry(geometry) != OGRERR_NONE || layer.CreateFeature(&feature) != OGRERR_NONE)
      fail("cannot write building " + std::to_string(building.source->id) + " to layer " +
           layer.GetName());
  }

  [[noreturn]] void fail(const std::string& problem) const {
    const std::string gdal = withoutStatement(CPLGetLastErrorMsg());
    throw fileError(destination_, problem + (gdal.empty() ? std::string() : ": " + gdal));
  }

  std::filesystem::path destination_;
  const BuildingExportContext& context_;
  OGRSpatialReference srs_;
};

}  // namespace

void writeGeoPackage(const std::filesystem::path& path, const BuildingExportContext& context) {
  const std::vector<ProjectedBuilding> buildings = projectBuildings(context, path.string());
  const QuietGdalErrors quiet;
  GeoPackageBuilder builder(path, context);
  writeFileAtomically(path, [&](const std::filesystem::path& file) { builder.write(file, buildings); });
}

}  // namespace aerial_lift
