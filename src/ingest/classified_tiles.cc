#include "aerial_lift/ingest/classified_tiles.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/geometry/polygon_boolean.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/ply_reader.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

constexpr std::size_t kChunk = std::size_t{1} << 18;
constexpr double kCoverageStepM = 5.0;  // the tile rectangles' edges are bent by the projection
// Tiles of one delivery meet along seams that their points' rectangles leave open by up to a point
// spacing: each rectangle grows by this for the union (which the cloud's own rectangle then bounds).
constexpr double kSeamM = 1.0;

struct TileRead {
  ClassifiedTile tile;
  PointChunk points;                // input CRS
  std::vector<std::uint8_t> codes;  // LAS classification codes
};

std::string lowercaseExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

// The CRS a LAS file records: GeoTIFF keys (a vertical key makes it EPSG:h+v), else its WKT.
std::string lasCrs(const LasReader& reader) {
  const LasCrs& crs = reader.crs();
  if (crs.geotiff && crs.geotiff->epsg() != 0) {
    const int vertical = crs.geotiff->verticalEpsg();
    return "EPSG:" + std::to_string(crs.geotiff->epsg()) + (vertical ? "+" + std::to_string(vertical) : "");
  }
  return crs.wkt;
}

TileRead readLas(const fs::path& path) {
  LasReader reader(path);
  TileRead read;
  read.tile.crs = lasCrs(reader);
  PointChunk chunk;
  std::vector<std::uint8_t> codes;
  while (reader.read(kChunk, chunk, codes)) {
    read.points.append(chunk);
    read.codes.insert(read.codes.end(), codes.begin(), codes.end());
  }
  return read;
}

// Our labelled PLY names its class ids' LAS codes in comments: "class <id> las_class <code> <name>".
std::map<int, int> lasCodesOfClassComments(const PlyReader& reader) {
  std::map<int, int> codes;
  for (const std::string& comment : reader.comments()) {
    std::istringstream words(comment);
    std::string keyword, las_keyword;
    int id = -1, code = -1;
    if (words >> keyword >> id >> las_keyword >> code && keyword == "class" && las_keyword == "las_class") codes[id] = code;
  }
  return codes;
}

TileRead readPly(const fs::path& path, TileClasses classes) {
  PlyReader reader(path);
  const bool classified = reader.hasProperty("class") || reader.hasProperty("classification") || reader.hasProperty("scalar_Classification");
  if (!classified && classes == TileClasses::required)
    throw fileError(path, "has no classification property (classification, scalar_Classification or class)");
  TileRead read;
  for (const std::string& comment : reader.comments())
    if (comment.rfind("crs ", 0) == 0) read.tile.crs = comment.substr(4);
  const std::map<int, int> class_codes = lasCodesOfClassComments(reader);
  PointChunk chunk;
  while (reader.read(kChunk, chunk)) {
    if (!classified) chunk.classes.assign(chunk.size(), 0);
    for (std::uint8_t value : chunk.classes) {
      const auto code = class_codes.find(value);
      read.codes.push_back(code == class_codes.end() ? value : static_cast<std::uint8_t>(code->second));
    }
    chunk.classes.clear();
    chunk.building_ids.clear();
    chunk.confidences.clear();
    chunk.normals.clear();  // an outside cloud's normals are not trusted to be oriented; estimated later
    read.points.append(chunk);
  }
  return read;
}

TileRead readTile(const fs::path& path, TileClasses classes) {
  if (!fs::exists(path)) throw fileError(path, "not found");
  const std::string extension = lowercaseExtension(path);
  TileRead read;
  if (extension == ".las" || extension == ".laz") read = readLas(path);
  else if (extension == ".ply") read = readPly(path, classes);
  else throw fileError(path, "is neither .las, .laz nor .ply");
  if (read.points.empty()) throw fileError(path, "holds no points");
  read.tile.path = path;
  read.tile.points = read.points.size();
  for (const Eigen::Vector3d& p : read.points.positions) read.tile.bounds.extend(p);
  return read;
}

Crs crsOfTiles(const std::vector<TileRead>& tiles, const std::string& request) {
  if (!request.empty()) return crsFromDefinition(request);
  std::optional<Crs> crs;
  for (const TileRead& read : tiles) {
    if (read.tile.crs.empty())
      throw fileError(read.tile.path, "records no CRS: give it with --crs (e.g. EPSG:7415 for RD New + NAP height)");
    Crs own;
    try {
      own = crsFromDefinition(read.tile.crs);
    } catch (const Error& e) {
      throw fileError(read.tile.path, e.what());
    }
    if (crs && (own.horizontal_epsg != crs->horizontal_epsg || own.vertical_epsg != crs->vertical_epsg))
      throw fileError(read.tile.path, "is in " + own.code() + ", the first tile in " + crs->code() +
                                          ": tiles must share one CRS (or give --crs)");
    crs = own;
  }
  return *crs;
}

// The tile's horizontal rectangle with its edges cut every few metres, in ENU.
Polygon rectangleInEnu(const Eigen::AlignedBox3d& bounds, const CrsTransform& transform) {
  const Eigen::Vector2d low = bounds.min().head<2>(), high = bounds.max().head<2>();
  const Eigen::Vector2d corners[] = {low, {high.x(), low.y()}, high, {low.x(), high.y()}};
  std::vector<Eigen::Vector3d> ring;
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kCoverageStepM)));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / steps);
      ring.emplace_back(p.x(), p.y(), bounds.min().z());
    }
  }
  transform.toEnu(ring);
  Polygon polygon;
  for (const Eigen::Vector3d& p : ring) polygon.outer.points.push_back(p.head<2>());
  orient(polygon);
  return polygon;
}

}  // namespace

ClassifiedCloud readClassifiedTiles(const std::vector<fs::path>& files, const std::string& crs_request,
                                    const LasClassMap& class_map, TileClasses classes) {
  if (files.empty()) throw Error("no point files given");
  std::vector<TileRead> tiles;
  Progress progress("read tiles", files.size(), "files");
  for (const fs::path& file : files) {
    tiles.push_back(readTile(file, classes));
    progress.advance();
  }
  progress.finish();

  ClassifiedCloud cloud;
  cloud.crs = crsOfTiles(tiles, crs_request);
  Eigen::AlignedBox3d bounds;
  for (const TileRead& read : tiles) bounds.extend(read.tile.bounds);
  const Eigen::Vector3d centre(bounds.center().x(), bounds.center().y(), bounds.min().z());
  try {
    const GeodeticPoint origin = CrsTransform(Georeference::atOrigin(0, 0, 0), cloud.crs).toGeodetic(centre);
    cloud.georeference = Georeference::atOrigin(origin.lat, origin.lon, origin.height, cloud.crs);
  } catch (const Error& e) {
    throw fileError(tiles.front().tile.path, e.what());
  }
  const CrsTransform transform(*cloud.georeference, cloud.crs);

  const bool colours = std::all_of(tiles.begin(), tiles.end(), [](const TileRead& t) { return !t.points.colors.empty(); });
  MultiPolygon coverage;
  for (TileRead& read : tiles) {
    try {
      transform.toEnu(read.points.positions);
      Eigen::AlignedBox3d grown = read.tile.bounds;
      grown.min().head<2>().array() -= kSeamM;
      grown.max().head<2>().array() += kSeamM;
      coverage = unionOf(coverage, {rectangleInEnu(grown, transform)});
    } catch (const Error& e) {
      throw fileError(read.tile.path, e.what());
    }
    if (!colours) read.points.colors.clear();
    for (std::uint8_t code : read.codes) {
      read.points.classes.push_back(class_map.classOf(code));
      ++cloud.las_codes[code];
    }
    cloud.points.append(read.points);
    cloud.tiles.push_back(read.tile);
    read.points = PointChunk();
  }
  cloud.points.building_ids.assign(cloud.points.size(), 0);
  cloud.coverage = bounds.sizes().head<2>().minCoeff() > 0 ? intersection(coverage, {rectangleInEnu(bounds, transform)})
                                                           : MultiPolygon{};
  return cloud;
}

}  // namespace aerial_lift
