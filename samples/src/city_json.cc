#include "aerial_lift/synth/city_json.h"

#include <cmath>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {
namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;

std::string surfaceName(SurfaceKind kind) { return kind == SurfaceKind::Plaza ? "plaza" : "grass"; }

template <typename Vector>
json vectorJson(const Vector& v) {
  json array = json::array();
  for (int k = 0; k < v.size(); ++k) array.push_back(v[k]);
  return array;
}

// Reads fields of one JSON object, naming the object path in errors ("buildings[3].xs").
class FieldReader {
 public:
  FieldReader(const json& object, std::string where, const std::string& source)
      : object_(object), where_(std::move(where)), source_(source) {
    if (!object_.is_object()) fail(where_.empty() ? "the document must be a JSON object" : "must be an object");
  }

  const json& member(const std::string& key) const {
    const auto found = object_.find(key);
    if (found == object_.end()) throw fileError(source_, "missing \"" + name(key) + "\"");
    return *found;
  }
  double number(const std::string& key) const { return finite(member(key), name(key)); }
  bool boolean(const std::string& key) const {
    const json& value = member(key);
    if (!value.is_boolean()) throw fileError(source_, "\"" + name(key) + "\" must be true or false");
    return value.get<bool>();
  }
  std::string text(const std::string& key) const {
    const json& value = member(key);
    if (!value.is_string()) throw fileError(source_, "\"" + name(key) + "\" must be a string");
    return value.get<std::string>();
  }
  std::uint64_t unsignedInteger(const std::string& key) const {
    const json& value = member(key);
    if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0))
      throw fileError(source_, "\"" + name(key) + "\" must be a non-negative integer");
    return value.get<std::uint64_t>();
  }
  std::vector<double> numbers(const std::string& key, std::size_t expected = 0) const {
    const json& value = member(key);
    if (!value.is_array() || (expected && value.size() != expected))
      throw fileError(source_, "\"" + name(key) + "\" must be an array of " +
                                   (expected ? std::to_string(expected) + " " : std::string()) + "numbers");
    std::vector<double> result;
    for (const json& v : value) result.push_back(finite(v, name(key)));
    return result;
  }
  Eigen::Vector2d vector2(const std::string& key) const {
    const auto v = numbers(key, 2);
    return {v[0], v[1]};
  }
  Eigen::Vector3d vector3(const std::string& key) const {
    const auto v = numbers(key, 3);
    return {v[0], v[1], v[2]};
  }
  Eigen::Vector3f colour(const std::string& key) const {
    const Eigen::Vector3d c = vector3(key);
    if ((c.array() < 0).any() || (c.array() > 1).any())
      throw fileError(source_, "\"" + name(key) + "\" must hold values in 0..1");
    return c.cast<float>();
  }
  const json& array(const std::string& key) const {
    const json& value = member(key);
    if (!value.is_array()) throw fileError(source_, "\"" + name(key) + "\" must be an array");
    return value;
  }
  std::string name(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw fileError(source_, (where_.empty() ? "" : "\"" + where_ + "\" ") + problem);
  }

 private:
  double finite(const json& value, const std::string& field) const {
    if (!value.is_number()) throw fileError(source_, "\"" + field + "\" must be a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) throw fileError(source_, "\"" + field + "\" is not finite");
    return number;
  }

  const json& object_;
  std::string where_;
  const std::string& source_;
};

void requireIncreasing(const FieldReader& reader, const std::vector<double>& values, const std::string& key) {
  if (values.size() < 2 || values.size() > 64) reader.fail("\"" + key + "\" must hold 2 to 64 breakpoints");
  for (std::size_t k = 1; k < values.size(); ++k)
    if (!(values[k] > values[k - 1])) reader.fail("\"" + key + "\" must be strictly increasing");
}

CityBuilding readBuilding(const json& object, std::size_t index, const std::string& source) {
  const FieldReader r(object, "buildings[" + std::to_string(index) + "]", source);
  CityBuilding b;
  b.id = static_cast<std::uint32_t>(r.unsignedInteger("id"));
  if (b.id != index + 1) r.fail("has id " + std::to_string(b.id) + ", expected " + std::to_string(index + 1));
  b.origin = r.vector2("origin");
  b.angle = r.number("angle");
  b.xs = r.numbers("xs");
  b.ys = r.numbers("ys");
  requireIncreasing(r, b.xs, "xs");
  requireIncreasing(r, b.ys, "ys");
  const std::size_t cells = static_cast<std::size_t>(b.nx() * b.ny());
  const json& inside = r.array("inside");
  if (inside.size() != cells) r.fail("\"inside\" must hold " + std::to_string(cells) + " cells");
  bool any = false;
  for (const json& cell : inside) {
    if (!cell.is_number_integer() || (cell.get<int>() != 0 && cell.get<int>() != 1))
      r.fail("\"inside\" must hold 0 or 1 per cell");
    b.inside.push_back(static_cast<std::uint8_t>(cell.get<int>()));
    any |= b.inside.back() != 0;
  }
  if (!any) r.fail("has no cell inside its footprint");
  b.roof_z = r.numbers("roof_z", cells);
  const std::string shape = r.text("roof_shape");
  if (shape == "flat") b.roof_shape = RoofShape::Flat;
  else if (shape == "gable") b.roof_shape = RoofShape::Gable;
  else if (shape == "hip") b.roof_shape = RoofShape::Hip;
  else r.fail("\"roof_shape\" must be flat, gable or hip");
  if (b.roof_shape != RoofShape::Flat && cells != 1) r.fail("a pitched roof needs a single-cell footprint");
  b.ridge_along_x = r.boolean("ridge_along_x");
  b.ridge_z = r.number("ridge_z");
  b.ground_z = r.number("ground_z");
  b.base_z = r.number("base_z");
  b.grey_roof = r.boolean("grey_roof");
  b.roof_albedo = r.colour("roof_albedo");
  b.wall_albedo = r.colour("wall_albedo");
  const json& structures = r.array("structures");
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const FieldReader s(structures[k], r.name("structures[" + std::to_string(k) + "]"), source);
    RooftopStructure structure;
    structure.center = s.vector2("center");
    structure.half_size = s.vector2("half_size");
    structure.base_z = s.number("base_z");
    structure.top_z = s.number("top_z");
    if ((structure.half_size.array() <= 0).any() || structure.top_z <= structure.base_z)
      s.fail("must have a positive size and height");
    b.structures.push_back(structure);
  }
  return b;
}

}  // namespace

json cityToJson(const City& city) {
  json streets = {{"origin", vectorJson(city.streets.origin)},
                  {"angle", city.streets.angle},
                  {"pavement_width", city.streets.pavement_width},
                  {"road_u", city.streets.road_u},
                  {"road_u_width", city.streets.road_u_width},
                  {"road_v", city.streets.road_v},
                  {"road_v_width", city.streets.road_v_width}};
  json surfaces = json::array();
  for (SurfaceKind kind : city.streets.block_surface) surfaces.push_back(surfaceName(kind));
  streets["block_surface"] = surfaces;

  json buildings = json::array();
  for (const CityBuilding& b : city.buildings) {
    json structures = json::array();
    for (const auto& s : b.structures)
      structures.push_back({{"center", vectorJson(s.center)},
                            {"half_size", vectorJson(s.half_size)},
                            {"base_z", s.base_z},
                            {"top_z", s.top_z}});
    json inside = json::array();
    for (std::uint8_t cell : b.inside) inside.push_back(static_cast<int>(cell));
    buildings.push_back({{"id", b.id},
                         {"origin", vectorJson(b.origin)},
                         {"angle", b.angle},
                         {"xs", b.xs},
                         {"ys", b.ys},
                         {"inside", inside},
                         {"roof_z", b.roof_z},
                         {"roof_shape", roofShapeName(b.roof_shape)},
                         {"ridge_along_x", b.ridge_along_x},
                         {"ridge_z", b.ridge_z},
                         {"ground_z", b.ground_z},
                         {"base_z", b.base_z},
                         {"grey_roof", b.grey_roof},
                         {"roof_albedo", vectorJson(b.roof_albedo)},
                         {"wall_albedo", vectorJson(b.wall_albedo)},
                         {"structures", structures}});
  }
  json trees = json::array();
  for (const Tree& t : city.trees)
    trees.push_back({{"id", t.id},
                     {"position", vectorJson(t.position)},
                     {"ground_z", t.ground_z},
                     {"trunk_radius", t.trunk_radius},
                     {"crown_center_z", t.crown_center_z},
                     {"crown_radii", vectorJson(t.crown_radii)},
                     {"albedo", vectorJson(t.albedo)}});
  json cars = json::array();
  for (const Car& c : city.cars)
    cars.push_back({{"id", c.id},
                    {"center", vectorJson(c.center)},
                    {"heading", c.heading},
                    {"length", c.length},
                    {"width", c.width},
                    {"body_height", c.body_height},
                    {"cabin_height", c.cabin_height},
                    {"cabin_length", c.cabin_length},
                    {"ground_z", c.ground_z},
                    {"color", vectorJson(c.color)}});
  return {{"generator", kSynthGeneratorName},
          {"format_version", kFormatVersion},
          {"preset", city.preset},
          {"seed", city.seed},
          {"units", "ENU metres (x east, y north, z up) at the origin of geo.json"},
          {"texture_detail_m", city.texture_detail},
          {"terrain", {{"slope_x", city.terrain.slope_x}, {"slope_y", city.terrain.slope_y},
                       {"half_extent", city.terrain.half_extent}}},
          {"sun", {{"azimuth_deg", city.sun.azimuth_deg}, {"elevation_deg", city.sun.elevation_deg}}},
          {"survey_area", {{"min", vectorJson(city.survey_min)}, {"max", vectorJson(city.survey_max)}}},
          {"streets", streets},
          {"buildings", buildings},
          {"trees", trees},
          {"cars", cars}};
}

City cityFromJson(const json& document, const std::string& source) {
  const FieldReader top(document, "", source);
  if (top.text("generator") != kSynthGeneratorName)
    top.fail(std::string("\"generator\" must be \"") + kSynthGeneratorName + "\"");
  if (top.unsignedInteger("format_version") != kFormatVersion)
    top.fail("\"format_version\" must be " + std::to_string(kFormatVersion));
  City city;
  city.preset = top.text("preset");
  city.seed = top.unsignedInteger("seed");
  city.texture_detail = top.number("texture_detail_m");
  if (city.texture_detail <= 0) top.fail("\"texture_detail_m\" must be positive");

  const FieldReader terrain(top.member("terrain"), "terrain", source);
  city.terrain.slope_x = terrain.number("slope_x");
  city.terrain.slope_y = terrain.number("slope_y");
  city.terrain.half_extent = terrain.number("half_extent");
  if (city.terrain.half_extent <= 0 || std::hypot(city.terrain.slope_x, city.terrain.slope_y) > 0.2)
    terrain.fail("must have a positive extent and a slope below 20 %");

  const FieldReader sun(top.member("sun"), "sun", source);
  city.sun.azimuth_deg = sun.number("azimuth_deg");
  city.sun.elevation_deg = sun.number("elevation_deg");
  if (city.sun.elevation_deg <= 0 || city.sun.elevation_deg > 90) sun.fail("elevation must be in (0, 90]");

  const FieldReader survey(top.member("survey_area"), "survey_area", source);
  city.survey_min = survey.vector2("min");
  city.survey_max = survey.vector2("max");

  const FieldReader streets(top.member("streets"), "streets", source);
  StreetGrid& grid = city.streets;
  grid.origin = streets.vector2("origin");
  grid.angle = streets.number("angle");
  grid.pavement_width = streets.number("pavement_width");
  grid.road_u = streets.numbers("road_u");
  grid.road_u_width = streets.numbers("road_u_width", grid.road_u.size());
  grid.road_v = streets.numbers("road_v");
  grid.road_v_width = streets.numbers("road_v_width", grid.road_v.size());
  for (const auto* lines : {&grid.road_u, &grid.road_v})
    for (std::size_t k = 1; k < lines->size(); ++k)
      if (!((*lines)[k] > (*lines)[k - 1])) streets.fail("road positions must be strictly increasing");
  const json& surfaces = streets.array("block_surface");
  if (surfaces.size() != (grid.road_u.size() + 1) * (grid.road_v.size() + 1))
    streets.fail("\"block_surface\" must hold one entry per block");
  for (const json& s : surfaces) {
    if (s == "grass") grid.block_surface.push_back(SurfaceKind::Grass);
    else if (s == "plaza") grid.block_surface.push_back(SurfaceKind::Plaza);
    else streets.fail("\"block_surface\" entries must be \"grass\" or \"plaza\"");
  }

  const json& buildings = top.array("buildings");
  if (buildings.size() > 65535) top.fail("holds more than 65535 buildings");
  for (std::size_t k = 0; k < buildings.size(); ++k) city.buildings.push_back(readBuilding(buildings[k], k, source));

  const json& trees = top.array("trees");
  for (std::size_t k = 0; k < trees.size(); ++k) {
    const FieldReader r(trees[k], "trees[" + std::to_string(k) + "]", source);
    Tree t;
    t.id = static_cast<std::uint32_t>(r.unsignedInteger("id"));
    if (t.id != k + 1) r.fail("has the wrong id");
    t.position = r.vector2("position");
    t.ground_z = r.number("ground_z");
    t.trunk_radius = r.number("trunk_radius");
    t.crown_center_z = r.number("crown_center_z");
    t.crown_radii = r.vector3("crown_radii");
    t.albedo = r.colour("albedo");
    if (t.trunk_radius <= 0 || (t.crown_radii.array() <= 0).any()) r.fail("must have positive sizes");
    city.trees.push_back(t);
  }
  const json& cars = top.array("cars");
  for (std::size_t k = 0; k < cars.size(); ++k) {
    const FieldReader r(cars[k], "cars[" + std::to_string(k) + "]", source);
    Car c;
    c.id = static_cast<std::uint32_t>(r.unsignedInteger("id"));
    if (c.id != k + 1) r.fail("has the wrong id");
    c.center = r.vector2("center");
    c.heading = r.number("heading");
    c.length = r.number("length");
    c.width = r.number("width");
    c.body_height = r.number("body_height");
    c.cabin_height = r.number("cabin_height");
    c.cabin_length = r.number("cabin_length");
    c.ground_z = r.number("ground_z");
    c.color = r.colour("color");
    if (c.length <= 0 || c.width <= 0 || c.body_height <= 0 || c.cabin_height <= 0 || c.cabin_length <= 0 ||
        c.cabin_length > c.length)
      r.fail("must have positive sizes (cabin no longer than the car)");
    city.cars.push_back(c);
  }
  return city;
}

void writeCityJson(const std::filesystem::path& path, const City& city) { writeJsonFile(path, cityToJson(city)); }

City readCityJson(const std::filesystem::path& path) {
  requireReadableFile(path);
  return cityFromJson(readJsonFile(path), path.string());
}

}  // namespace aerial_lift
