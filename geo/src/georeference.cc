#include "aerial_lift/geo/georeference.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {
namespace {

using nlohmann::json;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string formatNumber(double value) {
  std::ostringstream text;
  text.precision(15);
  text << value;
  return text.str();
}

// object[key]; `parent` is the dotted name of `object` ("" at the top level).
const json& member(const json& object, const std::string& parent, const std::string& key,
                   const std::string& source) {
  if (!object.is_object())
    throw fileError(source, (parent.empty() ? "the document" : "\"" + parent + "\"") +
                                " must be a JSON object");
  const auto found = object.find(key);
  if (found == object.end())
    throw fileError(source, "missing \"" + (parent.empty() ? key : parent + "." + key) + "\"");
  return *found;
}

double finiteNumber(const json& value, const std::string& name, const std::string& source) {
  if (!value.is_number()) throw fileError(source, "\"" + name + "\" must be a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) throw fileError(source, "\"" + name + "\" is not finite");
  return number;
}

double numberMember(const json& object, const std::string& parent, const std::string& key,
                    const std::string& source) {
  return finiteNumber(member(object, parent, key, source), parent + "." + key, source);
}

Eigen::Vector3d vector3(const json& value, const std::string& name, const std::string& source) {
  if (!value.is_array() || value.size() != 3)
    throw fileError(source, "\"" + name + "\" must be an array of 3 numbers");
  return {finiteNumber(value[0], name, source), finiteNumber(value[1], name, source),
          finiteNumber(value[2], name, source)};
}

Eigen::Matrix3d matrix3(const json& value, const std::string& name, const std::string& source) {
  if (!value.is_array() || value.size() != 3)
    throw fileError(source, "\"" + name + "\" must be 3 rows of 3 numbers");
  Eigen::Matrix3d matrix;
  for (int r = 0; r < 3; ++r)
    matrix.row(r) = vector3(value[r], name + "[" + std::to_string(r) + "]", source).transpose();
  return matrix;
}

GeodeticPoint parseOrigin(const json& geo, const std::string& source) {
  const json& origin = member(geo, "", "origin", source);
  GeodeticPoint point;
  point.lat = numberMember(origin, "origin", "lat", source);
  point.lon = numberMember(origin, "origin", "lon", source);
  point.height = numberMember(origin, "origin", "height", source);
  if (std::abs(point.lat) > 90)
    throw fileError(source, "\"origin.lat\" is " + formatNumber(point.lat) + ", outside -90..90");
  if (std::abs(point.lon) > 180)
    throw fileError(source, "\"origin.lon\" is " + formatNumber(point.lon) + ", outside -180..180");
  return point;
}

Similarity3 parseSimilarity(const json& geo, const std::string& source) {
  const json& transform = member(geo, "", "model_to_enu", source);
  Similarity3 similarity;
  similarity.scale = numberMember(transform, "model_to_enu", "scale", source);
  similarity.rotation = matrix3(member(transform, "model_to_enu", "rotation", source),
                                "model_to_enu.rotation", source);
  similarity.translation = vector3(member(transform, "model_to_enu", "translation", source),
                                   "model_to_enu.translation", source);
  try {
    similarity.validate();
  } catch (const Error& e) {
    throw fileError(source, std::string("\"model_to_enu\": ") + e.what());
  }
  return similarity;
}

Crs utmCrsOfOrigin(const GeodeticPoint& origin) {
  const int zone = standardUtmZone(origin.lat, origin.lon);
  if (zone == 0)
    throw Error("the origin (latitude " + formatNumber(origin.lat) +
                ") lies outside UTM coverage (80°S to 84°N); choose a UTM zone as EPSG:326zz / "
                "EPSG:327zz or \"enu\"");
  return utmCrs(zone, origin.lat >= 0);
}

// The CRS of a non-empty request (see Georeference::resolveCrs).
Crs parseCrsRequest(const std::string& request, const GeodeticPoint& origin) {
  const std::string lower = lowercase(request);
  if (lower == "utm") return utmCrsOfOrigin(origin);
  if (lower == "enu") return localEnuCrs(origin);
  std::string problem = "not a CRS name";
  if (lower.rfind("epsg:", 0) == 0) {
    try {
      return crsFromDefinition(request);
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  throw Error("unsupported CRS \"" + request + "\" (" + problem +
              "): supported are EPSG:n (any projected CRS in metres, e.g. EPSG:32650 for WGS 84 / UTM "
              "50N or EPSG:7415 for RD New + NAP height), EPSG:h+v (a projected CRS with a vertical one), "
              "\"utm\" (the UTM zone of the origin) and \"enu\" (local East-North-Up)");
}

}  // namespace

Georeference::Georeference(const GeodeticPoint& origin, const Similarity3& model_to_enu,
                           std::optional<Crs> forced_crs, const std::string& source_for_errors)
    : origin_(origin),
      model_to_enu_(model_to_enu),
      enu_to_model_(model_to_enu.inverse()),
      enu_frame_(origin.lat, origin.lon, origin.height),
      forced_crs_(std::move(forced_crs)) {
  try {
    default_crs_ = forced_crs_ ? *forced_crs_ : utmCrsOfOrigin(origin_);
  } catch (const Error& e) {
    throw fileError(source_for_errors, e.what());
  }
}

Georeference Georeference::fromJsonFile(const std::filesystem::path& path) {
  return fromJson(readJsonFile(path), path.string());
}

Georeference Georeference::fromJson(const json& geo, const std::string& source) {
  if (!geo.is_object()) throw fileError(source, "the document must be a JSON object");
  const GeodeticPoint origin = parseOrigin(geo, source);
  const Similarity3 model_to_enu = parseSimilarity(geo, source);
  std::optional<Crs> forced_crs;
  if (const auto crs = geo.find("crs"); crs != geo.end()) {
    if (!crs->is_string() || crs->get<std::string>().empty())
      throw fileError(source, "\"crs\" must be a non-empty string such as \"EPSG:32650\"");
    try {
      forced_crs = parseCrsRequest(crs->get<std::string>(), origin);
    } catch (const Error& e) {
      throw fileError(source, std::string("\"crs\": ") + e.what());
    }
  }
  Georeference georeference(origin, model_to_enu, std::move(forced_crs), source);
  if (const auto provenance = geo.find("provenance"); provenance != geo.end()) {
    if (!provenance->is_object()) throw fileError(source, "\"provenance\" must be a JSON object");
    if (provenance->contains("scale_known") && !provenance->at("scale_known").is_boolean())
      throw fileError(source, "\"provenance.scale_known\" must be true or false");
    georeference.provenance_ = *provenance;
  }
  return georeference;
}

Georeference Georeference::atOrigin(double lat, double lon, double height, std::optional<Crs> crs) {
  return fromModelToEnu({lat, lon, height}, Similarity3::identity(), std::move(crs));
}

Georeference Georeference::fromModelToEnu(const GeodeticPoint& origin, const Similarity3& model_to_enu,
                                          std::optional<Crs> crs) {
  const std::string source = "georeference";
  json geo = {{"origin", {{"lat", origin.lat}, {"lon", origin.lon}, {"height", origin.height}}}};
  try {
    model_to_enu.validate();
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  return Georeference(parseOrigin(geo, source), model_to_enu, std::move(crs), source);
}

json Georeference::toJson() const {
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back(
        {model_to_enu_.rotation(r, 0), model_to_enu_.rotation(r, 1), model_to_enu_.rotation(r, 2)});
  const Eigen::Vector3d& t = model_to_enu_.translation;
  json geo = {{"origin", {{"lat", origin_.lat}, {"lon", origin_.lon}, {"height", origin_.height}}},
              {"model_to_enu",
               {{"scale", model_to_enu_.scale},
                {"rotation", rotation},
                {"translation", {t.x(), t.y(), t.z()}}}}};
  if (forced_crs_) geo["crs"] = forced_crs_->code();
  if (!provenance_.empty()) geo["provenance"] = provenance_;
  return geo;
}

Eigen::Vector3d Georeference::modelToEnu(const Eigen::Vector3d& model) const {
  return model_to_enu_.apply(model);
}

Eigen::Vector3d Georeference::enuToModel(const Eigen::Vector3d& enu) const {
  return enu_to_model_.apply(enu);
}

GeodeticPoint Georeference::enuToGeodetic(const Eigen::Vector3d& enu) const {
  GeodeticPoint point;
  enu_frame_.Reverse(enu.x(), enu.y(), enu.z(), point.lat, point.lon, point.height);
  return point;
}

Eigen::Vector3d Georeference::geodeticToEnu(const GeodeticPoint& point) const {
  Eigen::Vector3d enu;
  enu_frame_.Forward(point.lat, point.lon, point.height, enu.x(), enu.y(), enu.z());
  return enu;
}

Crs Georeference::resolveCrs(const std::string& request) const {
  return request.empty() ? default_crs_ : parseCrsRequest(request, origin_);
}

}  // namespace aerial_lift
