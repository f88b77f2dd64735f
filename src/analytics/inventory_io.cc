#include "aerial_lift/analytics/inventory_io.h"

#include <cmath>
#include <limits>
#include <optional>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {
namespace {

using nlohmann::json;

constexpr const char* kType = "aerial_lift building inventory";
constexpr int kVersion = 4;  // 2: footprint ids and skipped footprints; 3: quality figures, survey edge; 4: roof parts

const char* surfaceName(SurfaceType surface) {
  switch (surface) {
    case SurfaceType::Ground: return "ground";
    case SurfaceType::Wall: return "wall";
    case SurfaceType::Roof: return "roof";
  }
  return "roof";
}

json ringToJson(const Ring& ring) {
  json points = json::array();
  for (const Eigen::Vector2d& p : ring.points) points.push_back({p.x(), p.y()});
  return points;
}

json meshToJson(const BuildingMesh& mesh) {
  json vertices = json::array(), triangles = json::array(), surfaces = json::array();
  for (const Eigen::Vector3d& v : mesh.vertices) vertices.push_back({v.x(), v.y(), v.z()});
  for (const auto& t : mesh.triangles) triangles.push_back({t[0], t[1], t[2]});
  for (SurfaceType s : mesh.surfaces) surfaces.push_back(surfaceName(s));
  return {{"vertices", vertices}, {"triangles", triangles}, {"surfaces", surfaces}};
}

json multiPolygonToJson(const MultiPolygon& polygons) {
  json parts = json::array();
  for (const Polygon& part : polygons) {
    json rings = json::array({ringToJson(part.outer)});
    for (const Ring& hole : part.holes) rings.push_back(ringToJson(hole));
    parts.push_back(rings);
  }
  return parts;
}

// NaN and absent figures are null.
json figure(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }
template <typename T>
json figure(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

json qualityToJson(const BuildingQuality& q) {
  return {{"rmse_lod12_m", figure(q.rmse_lod12_m)},
          {"rmse_lod22_m", figure(q.rmse_lod22_m)},
          {"lod12_validity", q.lod12_validity},
          {"lod22_validity", q.lod22_validity},
          {"roof_nodata_fraction", figure(q.roof_nodata_fraction)},
          {"mean_confidence", figure(q.mean_confidence)},
          {"photos", figure(q.photos)},
          {"walls_seen_fraction", figure(q.walls_seen_fraction)},
          {"in_survey_area", figure(q.in_survey_area)},
          {"in_survey_area_by_a_roof_part", q.in_survey_area_by_a_roof_part},
          {"grade", q.grade},
          {"notes", q.notes}};
}

json buildingToJson(const Building& b) {
  const json footprint = multiPolygonToJson(b.footprint);
  json planes = json::array();
  for (const RoofPlane& p : b.roof_planes)
    planes.push_back({{"plane", {p.plane[0], p.plane[1], p.plane[2], p.plane[3]}},
                      {"slope_deg", p.slope_deg},
                      {"area_m2", p.area_m2},
                      {"points", p.points}});
  json parts = json::array();
  for (const RoofPart& p : b.roof_parts)
    parts.push_back({{"centroid", {p.centroid.x(), p.centroid.y()}}, {"area_m2", p.area_m2}, {"roof_z_50p", p.roof_z_50p}});
  return {{"id", b.id},
          {"footprint_id", b.footprint_id},
          {"footprint", footprint},
          {"ground_z", b.ground_z},
          {"roof_z_min", b.roof_z_min},
          {"roof_z_50p", b.roof_z_50p},
          {"roof_z_70p", b.roof_z_70p},
          {"roof_z_max", b.roof_z_max},
          {"height", b.height},
          {"height_70p", b.height_70p},
          {"footprint_area_m2", b.footprint_area_m2},
          {"roof_area_m2", b.roof_area_m2},
          {"volume_m3", b.volume_m3},
          {"n_points", b.n_points},
          {"point_density_per_m2", b.point_density_per_m2},
          {"centroid", {{"lat", b.centroid.lat}, {"lon", b.centroid.lon}, {"height", b.centroid.height}}},
          {"roof_type", b.roof_type},
          {"roof_planes", planes},
          {"roof_parts", parts},
          {"lod12", meshToJson(b.lod12)},
          {"lod22", b.lod22 ? meshToJson(*b.lod22) : json(nullptr)},
          {"quality", qualityToJson(b.quality)}};
}

// Reading: every accessor names what it reads in the error ("<source>: building 3: ...").
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw Error(source_ + ": " + where + ": " + problem);
  }

  const json& member(const json& object, const char* key, const std::string& where) const {
    if (!object.is_object()) fail(where, "is not an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("has no \"") + key + "\"");
    return *it;
  }
  const json& array(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, "is not an array");
    return value;
  }
  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "is not a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, "is not finite");
    return x;
  }
  double number(const json& object, const char* key, const std::string& where) const {
    return number(member(object, key, where), where + "." + key);
  }
  std::uint64_t count(const json& value, const std::string& where, std::uint64_t limit) const {
    if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0))
      fail(where, "is not a non-negative integer");
    const auto x = value.get<std::uint64_t>();
    if (x > limit) fail(where, "is " + std::to_string(x) + ", more than " + std::to_string(limit));
    return x;
  }
  std::string text(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "is not a string");
    return value.get<std::string>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& value, const std::string& where) const {
    array(value, where);
    if (value.size() != N) fail(where, "does not hold " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(value[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
    return v;
  }

  Ring ring(const json& value, const std::string& where) const {
    Ring ring;
    array(value, where);
    if (value.size() < 3) fail(where, "has fewer than 3 points");
    for (std::size_t i = 0; i < value.size(); ++i)
      ring.points.push_back(vector<2>(value[i], where + "[" + std::to_string(i) + "]"));
    return ring;
  }

  BuildingMesh mesh(const json& value, const std::string& where) const {
    BuildingMesh mesh;
    const json& vertices = array(member(value, "vertices", where), where + ".vertices");
    for (std::size_t i = 0; i < vertices.size(); ++i)
      mesh.vertices.push_back(vector<3>(vertices[i], where + ".vertices[" + std::to_string(i) + "]"));
    const json& triangles = array(member(value, "triangles", where), where + ".triangles");
    const std::uint64_t last_vertex = mesh.vertices.empty() ? 0 : mesh.vertices.size() - 1;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const std::string at = where + ".triangles[" + std::to_string(i) + "]";
      if (!triangles[i].is_array() || triangles[i].size() != 3) fail(at, "is not an array of 3 vertex indices");
      if (mesh.vertices.empty()) fail(at, "refers to a vertex of a mesh without vertices");
      std::array<std::uint32_t, 3> t{};
      for (std::size_t k = 0; k < 3; ++k)
        t[k] = static_cast<std::uint32_t>(count(triangles[i][k], at + "[" + std::to_string(k) + "]", last_vertex));
      mesh.triangles.push_back(t);
    }
    const json& surfaces = array(member(value, "surfaces", where), where + ".surfaces");
    if (surfaces.size() != mesh.triangles.size())
      fail(where + ".surfaces", "holds " + std::to_string(surfaces.size()) + " types for " +
                                    std::to_string(mesh.triangles.size()) + " triangles");
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const std::string at = where + ".surfaces[" + std::to_string(i) + "]";
      const std::string name = text(surfaces[i], at);
      if (name == "ground") mesh.surfaces.push_back(SurfaceType::Ground);
      else if (name == "wall") mesh.surfaces.push_back(SurfaceType::Wall);
      else if (name == "roof") mesh.surfaces.push_back(SurfaceType::Roof);
      else fail(at, "is \"" + name + "\", not ground, wall or roof");
    }
    return mesh;
  }

  MultiPolygon multiPolygon(const json& value, const std::string& where) const {
    MultiPolygon polygons;
    array(value, where);
    for (std::size_t p = 0; p < value.size(); ++p) {
      const std::string at = where + "[" + std::to_string(p) + "]";
      const json& rings = array(value[p], at);
      if (rings.empty()) fail(at, "has no outer ring");
      Polygon polygon;
      polygon.outer = ring(rings[0], at + "[0]");
      for (std::size_t r = 1; r < rings.size(); ++r) polygon.holes.push_back(ring(rings[r], at + "[" + std::to_string(r) + "]"));
      polygons.push_back(std::move(polygon));
    }
    return polygons;
  }

  // null is NaN.
  double figure(const json& object, const char* key, const std::string& where) const {
    const json& value = member(object, key, where);
    return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : number(value, where + "." + key);
  }

  BuildingQuality quality(const json& value, const std::string& where) const {
    BuildingQuality q;
    q.rmse_lod12_m = figure(value, "rmse_lod12_m", where);
    q.rmse_lod22_m = figure(value, "rmse_lod22_m", where);
    q.lod12_validity = text(member(value, "lod12_validity", where), where + ".lod12_validity");
    q.lod22_validity = text(member(value, "lod22_validity", where), where + ".lod22_validity");
    q.roof_nodata_fraction = figure(value, "roof_nodata_fraction", where);
    q.mean_confidence = figure(value, "mean_confidence", where);
    if (const json& photos = member(value, "photos", where); !photos.is_null())
      q.photos = static_cast<int>(count(photos, where + ".photos", std::numeric_limits<int>::max()));
    if (const double walls = figure(value, "walls_seen_fraction", where); std::isfinite(walls)) q.walls_seen_fraction = walls;
    if (const json& inside = member(value, "in_survey_area", where); !inside.is_null()) {
      if (!inside.is_boolean()) fail(where + ".in_survey_area", "is neither true, false nor null");
      q.in_survey_area = inside.get<bool>();
    }
    const json& by_a_part = member(value, "in_survey_area_by_a_roof_part", where);
    if (!by_a_part.is_boolean()) fail(where + ".in_survey_area_by_a_roof_part", "is neither true nor false");
    q.in_survey_area_by_a_roof_part = by_a_part.get<bool>();
    q.grade = text(member(value, "grade", where), where + ".grade");
    q.notes = text(member(value, "notes", where), where + ".notes");
    return q;
  }

  SurveyEdge survey(const json& value, const std::string& where) const {
    SurveyEdge survey;
    survey.area = multiPolygon(member(value, "area", where), where + ".area");
    survey.source = text(member(value, "source", where), where + ".source");
    survey.within = text(member(value, "within", where), where + ".within");
    survey.left_out = count(member(value, "left_out", where), where + ".left_out", std::numeric_limits<std::uint64_t>::max());
    return survey;
  }

  // The array `key` of `object`, each item read by read(item, "where.key[i]").
  template <typename Item, typename ReadItem>
  std::vector<Item> list(const json& object, const char* key, const std::string& where, ReadItem read) const {
    const json& items = array(member(object, key, where), where + "." + key);
    std::vector<Item> read_items;
    for (std::size_t i = 0; i < items.size(); ++i) read_items.push_back(read(items[i], where + "." + key + "[" + std::to_string(i) + "]"));
    return read_items;
  }

  Building building(const json& value, const std::string& where) const {
    Building b;
    b.id = static_cast<std::uint32_t>(count(member(value, "id", where), where + ".id", std::numeric_limits<std::uint32_t>::max()));
    b.footprint_id = text(member(value, "footprint_id", where), where + ".footprint_id");
    b.footprint = multiPolygon(member(value, "footprint", where), where + ".footprint");
    b.ground_z = number(value, "ground_z", where);
    b.roof_z_min = number(value, "roof_z_min", where);
    b.roof_z_50p = number(value, "roof_z_50p", where);
    b.roof_z_70p = number(value, "roof_z_70p", where);
    b.roof_z_max = number(value, "roof_z_max", where);
    b.height = number(value, "height", where);
    b.height_70p = number(value, "height_70p", where);
    b.footprint_area_m2 = number(value, "footprint_area_m2", where);
    b.roof_area_m2 = number(value, "roof_area_m2", where);
    b.volume_m3 = number(value, "volume_m3", where);
    b.n_points = count(member(value, "n_points", where), where + ".n_points", std::numeric_limits<std::uint64_t>::max());
    b.point_density_per_m2 = number(value, "point_density_per_m2", where);
    const json& centroid = member(value, "centroid", where);
    b.centroid.lat = number(centroid, "lat", where + ".centroid");
    b.centroid.lon = number(centroid, "lon", where + ".centroid");
    b.centroid.height = number(centroid, "height", where + ".centroid");
    b.roof_type = text(member(value, "roof_type", where), where + ".roof_type");
    b.roof_planes = list<RoofPlane>(value, "roof_planes", where, [&](const json& item, const std::string& at) {
      RoofPlane plane;
      plane.plane = vector<4>(member(item, "plane", at), at + ".plane");
      plane.slope_deg = number(item, "slope_deg", at);
      plane.area_m2 = number(item, "area_m2", at);
      plane.points = count(member(item, "points", at), at + ".points", std::numeric_limits<std::uint64_t>::max());
      return plane;
    });
    b.roof_parts = list<RoofPart>(value, "roof_parts", where, [&](const json& item, const std::string& at) {
      RoofPart part;
      part.centroid = vector<2>(member(item, "centroid", at), at + ".centroid");
      part.area_m2 = number(item, "area_m2", at);
      part.roof_z_50p = number(item, "roof_z_50p", at);
      return part;
    });
    b.lod12 = mesh(member(value, "lod12", where), where + ".lod12");
    const json& lod22 = member(value, "lod22", where);
    if (!lod22.is_null()) b.lod22 = mesh(lod22, where + ".lod22");
    b.quality = quality(member(value, "quality", where), where + ".quality");
    return b;
  }

  SkippedFootprint skipped(const json& value, const std::string& where) const {
    SkippedFootprint s;
    s.footprint_id = text(member(value, "footprint_id", where), where + ".footprint_id");
    s.points = count(member(value, "points", where), where + ".points", std::numeric_limits<std::uint64_t>::max());
    s.reason = text(member(value, "reason", where), where + ".reason");
    return s;
  }

 private:
  std::string source_;
};

}  // namespace

json inventoryToJson(const BuildingInventory& inventory) {
  json buildings = json::array();
  for (const Building& b : inventory.buildings) buildings.push_back(buildingToJson(b));
  json skipped = json::array();
  for (const SkippedFootprint& s : inventory.skipped)
    skipped.push_back({{"footprint_id", s.footprint_id}, {"points", s.points}, {"reason", s.reason}});
  const SurveyEdge& survey = inventory.survey;
  return {{"type", kType}, {"version", kVersion}, {"frame", "ENU metres"}, {"buildings", buildings},
          {"skipped_footprints", skipped},
          {"survey", {{"area", multiPolygonToJson(survey.area)}, {"source", survey.source},
                      {"within", survey.within}, {"left_out", survey.left_out}}}};
}

BuildingInventory inventoryFromJson(const json& value, const std::string& source_for_errors) {
  const Reader reader(source_for_errors);
  const std::string type = reader.text(reader.member(value, "type", "inventory"), "inventory.type");
  if (type != kType) reader.fail("inventory.type", "is \"" + type + "\", not \"" + kType + "\"");
  const auto version = reader.count(reader.member(value, "version", "inventory"), "inventory.version", 1000000);
  if (version != kVersion)
    reader.fail("inventory.version", "is " + std::to_string(version) + "; this build reads version " + std::to_string(kVersion));
  BuildingInventory inventory;
  const json& buildings = reader.array(reader.member(value, "buildings", "inventory"), "inventory.buildings");
  for (std::size_t i = 0; i < buildings.size(); ++i)
    inventory.buildings.push_back(reader.building(buildings[i], "building " + std::to_string(i)));
  const json& skipped = reader.array(reader.member(value, "skipped_footprints", "inventory"), "inventory.skipped_footprints");
  for (std::size_t i = 0; i < skipped.size(); ++i)
    inventory.skipped.push_back(reader.skipped(skipped[i], "skipped footprint " + std::to_string(i)));
  inventory.survey = reader.survey(reader.member(value, "survey", "inventory"), "inventory.survey");
  return inventory;
}

void writeInventory(const std::filesystem::path& path, const BuildingInventory& inventory) {
  writeTextFileAtomically(path, inventoryToJson(inventory).dump() + "\n");
}

bool isCurrentInventory(const std::filesystem::path& path) {
  try {
    const json document = readJsonFile(path);
    return document.is_object() && document.value("type", json()) == kType && document.value("version", json()) == kVersion;
  } catch (const Error&) {
    return false;
  }
}

BuildingInventory readInventory(const std::filesystem::path& path) {
  return inventoryFromJson(readJsonFile(path), path.string());
}

}  // namespace aerial_lift
