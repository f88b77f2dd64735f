#pragma once
// The scene's georeference (geo.json): the WGS 84 origin of the local East-North-Up frame, the
// similarity from the model (COLMAP) frame to ENU, and the output CRS it selects or forces.

#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "aerial_lift/geo/crs.h"
#include "aerial_lift/geo/geodetic_point.h"
#include "aerial_lift/geo/similarity.h"

namespace aerial_lift {

class Georeference {
 public:
  // {"origin": {"lat", "lon", "height"}, "model_to_enu": {"scale", "rotation", "translation"},
  //  "crs": optional, as resolveCrs() accepts, "provenance": optional object saying how it was made
  //  (e.g. {"method": "gps", "median_residual_m": 1.2} or {"method": "origin", "scale_known": false})}.
  // Errors name the file and the problem in one line.
  static Georeference fromJsonFile(const std::filesystem::path& path);
  static Georeference fromJson(const nlohmann::json& json, const std::string& source_for_errors);
  // The ENU frame at this origin is the model frame (identity similarity); `crs`, when given, is the
  // default CRS instead of the origin's UTM zone.
  static Georeference atOrigin(double lat, double lon, double height, std::optional<Crs> crs = std::nullopt);
  // The model frame mapped to the ENU frame at `origin` by `model_to_enu`; Error for an invalid one.
  static Georeference fromModelToEnu(const GeodeticPoint& origin, const Similarity3& model_to_enu,
                                     std::optional<Crs> crs = std::nullopt);
  nlohmann::json toJson() const;

  const GeodeticPoint& origin() const { return origin_; }
  // How the georeference was made (an empty object when geo.json does not say).
  const nlohmann::json& provenance() const { return provenance_; }
  void setProvenance(nlohmann::json provenance) { provenance_ = std::move(provenance); }
  // False when the model was placed without GPS or control points: its distances are model units.
  bool scaleKnown() const { return provenance_.value("scale_known", true); }
  const Similarity3& modelToEnuTransform() const { return model_to_enu_; }

  Eigen::Vector3d modelToEnu(const Eigen::Vector3d& model) const;
  Eigen::Vector3d enuToModel(const Eigen::Vector3d& enu) const;
  GeodeticPoint enuToGeodetic(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d geodeticToEnu(const GeodeticPoint& point) const;

  // The forced CRS of geo.json, else the UTM zone of the origin.
  const Crs& defaultCrs() const { return default_crs_; }
  // request: "" (defaultCrs), "utm" (UTM zone of the origin), "enu" (local ENU), or "EPSG:n" /
  // "EPSG:h+v" (any projected CRS in metres, crsFromDefinition); case-insensitive. Anything else
  // throws an Error naming the request and what is supported.
  Crs resolveCrs(const std::string& request) const;

 private:
  Georeference(const GeodeticPoint& origin, const Similarity3& model_to_enu,
               std::optional<Crs> forced_crs, const std::string& source_for_errors);

  GeodeticPoint origin_;
  Similarity3 model_to_enu_;
  Similarity3 enu_to_model_;
  GeographicLib::LocalCartesian enu_frame_;
  std::optional<Crs> forced_crs_;
  Crs default_crs_;
  nlohmann::json provenance_ = nlohmann::json::object();
};

}  // namespace aerial_lift
