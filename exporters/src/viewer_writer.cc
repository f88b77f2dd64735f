#include "aerial_lift/exporters/viewer_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/exporters/gltf_writer.h"
#include "aerial_lift/exporters/projected_building.h"
#include "top_view.h"
#include "viewer_assets.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kReadChunk = std::size_t{1} << 18;

// One point as the tiling pass stores it before the tile is shuffled.
#pragma pack(push, 1)
struct TiledPoint {
  float x, y, z;
  std::uint32_t building_id;
  std::uint8_t r, g, b, cls, raw, confidence;
};
#pragma pack(pop)

nlohmann::json vector3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

struct CloudExtent {
  std::uint64_t count = 0;
  Eigen::AlignedBox3d bounds;
  bool colors = false;
};

CloudExtent measureCloud(const ViewerInput& input) {
  CloudExtent extent;
  const std::unique_ptr<PointSource> source = input.open_points();
  extent.colors = source->hasColors();
  Progress progress("viewer: extent", source->count(), "points");
  PointChunk chunk;
  while (source->read(kReadChunk, chunk)) {
    for (const Eigen::Vector3d& p : chunk.positions) extent.bounds.extend(p);
    extent.count += chunk.size();
    progress.advance(chunk.size());
  }
  return extent;
}

// The ground-plan grid of tiles: square-ish cells, about kViewerPointsPerTile points each on average
// (more for a cloud that would need over kViewerMaxTiles, so that the scatter pass keeps few files open).
struct TileGrid {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  double cell = 1.0;
  int columns = 1, rows = 1;

  TileGrid(const Eigen::AlignedBox3d& bounds, std::uint64_t count) {
    if (bounds.isEmpty()) return;
    min = bounds.min().head<2>();
    const Eigen::Vector2d size = (bounds.max() - bounds.min()).head<2>().cwiseMax(1e-3);
    const double tiles = std::clamp(std::ceil(static_cast<double>(count) / kViewerPointsPerTile), 1.0, kViewerMaxTiles);
    cell = std::sqrt(size.x() * size.y() / tiles);
    columns = std::max(1, static_cast<int>(std::ceil(size.x() / cell)));
    rows = std::max(1, static_cast<int>(std::ceil(size.y() / cell)));
  }
  int tileOf(const Eigen::Vector3d& p) const {
    const int column = std::clamp(static_cast<int>((p.x() - min.x()) / cell), 0, columns - 1);
    const int row = std::clamp(static_cast<int>((p.y() - min.y()) / cell), 0, rows - 1);
    return row * columns + column;
  }
  int tiles() const { return columns * rows; }
};

// Pass 2: every point appended to its tile's scratch file. Returns the points per tile.
// The top view of the points is drawn on the way.
std::vector<std::uint64_t> scatterIntoTiles(const ViewerInput& input, const TileGrid& grid, const Eigen::Vector3d& origin,
                                            const fs::path& scratch, TopView& top) {
  std::vector<std::unique_ptr<AtomicFile>> files(static_cast<std::size_t>(grid.tiles()));
  std::vector<std::uint64_t> counts(files.size(), 0);
  const std::unique_ptr<PointSource> source = input.open_points();
  Progress progress("viewer: tiles", source->count(), "points");
  PointChunk chunk;
  std::uint64_t index = 0;
  while (source->read(kReadChunk, chunk)) {
    for (std::size_t i = 0; i < chunk.size(); ++i, ++index) {
      const Eigen::Vector3d relative = chunk.positions[i] - origin;
      TiledPoint point{static_cast<float>(relative.x()), static_cast<float>(relative.y()), static_cast<float>(relative.z()),
                       chunk.building_ids.empty() ? 0u : chunk.building_ids[i], 200, 200, 200,
                       chunk.classes.empty() ? std::uint8_t{0} : chunk.classes[i], 0,
                       chunk.confidences.empty() ? std::uint8_t{0} : chunk.confidences[i]};
      if (!chunk.colors.empty()) point.r = chunk.colors[i][0], point.g = chunk.colors[i][1], point.b = chunk.colors[i][2];
      if (!input.raw_classes.empty()) {
        if (index >= input.raw_classes.size()) throw Error("viewer: more points than raw labels");
        point.raw = input.raw_classes[index];
      }
      top.add(chunk.positions[i], chunk.colors.empty() ? nullptr : &chunk.colors[i]);
      const auto tile = static_cast<std::size_t>(grid.tileOf(chunk.positions[i]));
      if (!files[tile]) files[tile] = std::make_unique<AtomicFile>(scratch / (std::to_string(tile) + ".part"));
      files[tile]->stream().write(reinterpret_cast<const char*>(&point), sizeof(point));
      ++counts[tile];
    }
    progress.advance(chunk.size());
  }
  for (const std::unique_ptr<AtomicFile>& file : files)
    if (file) file->commit();
  return counts;
}

template <typename T>
void appendArray(std::string& bytes, const std::vector<T>& values) {
  bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Pass 3: one tile's points shuffled and written as arrays; returns its manifest entry.
nlohmann::json writeTile(const fs::path& part, const fs::path& destination, std::uint64_t count, bool raw, int tile) {
  std::vector<TiledPoint> points(count);
  {
    std::ifstream in(part, std::ios::binary);
    in.read(reinterpret_cast<char*>(points.data()), static_cast<std::streamsize>(count * sizeof(TiledPoint)));
    if (!in) throw Error("viewer: cannot read back " + part.string());
  }
  fs::remove(part);
  std::mt19937_64 random(static_cast<std::uint64_t>(tile) + 1);
  std::shuffle(points.begin(), points.end(), random);
  std::vector<float> positions;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> colors, classes, raws, confidences;
  Eigen::AlignedBox3d bounds;
  for (const TiledPoint& p : points) {
    positions.insert(positions.end(), {p.x, p.y, p.z});
    ids.push_back(p.building_id);
    colors.insert(colors.end(), {p.r, p.g, p.b});
    classes.push_back(p.cls);
    raws.push_back(p.raw);
    confidences.push_back(p.confidence);
    bounds.extend(Eigen::Vector3d(p.x, p.y, p.z));
  }
  std::string bytes;
  appendArray(bytes, positions);
  appendArray(bytes, ids);
  appendArray(bytes, colors);
  appendArray(bytes, classes);
  if (raw) appendArray(bytes, raws);
  appendArray(bytes, confidences);
  writeTextFileAtomically(destination, bytes);
  return {{"file", "tiles/" + destination.filename().string()},
          {"count", count},
          {"min", vector3(bounds.min())},
          {"max", vector3(bounds.max())}};
}

// The tiles' manifest entries; the top view goes to data/ground.png.
nlohmann::json writePointTiles(const ViewerInput& input, const CloudExtent& extent, const Eigen::Vector3d& origin,
                               const fs::path& data, TopView& top) {
  fs::create_directories(data / "tiles");
  const TileGrid grid(extent.bounds, extent.count);
  const std::vector<std::uint64_t> counts = scatterIntoTiles(input, grid, origin, data / "tiles", top);
  writeRgbaImage(data / "ground.png", top.image());
  nlohmann::json tiles = nlohmann::json::array();
  Progress progress("viewer: shuffle", static_cast<std::uint64_t>(grid.tiles()), "tiles");
  for (int tile = 0; tile < grid.tiles(); ++tile) {
    const std::uint64_t count = counts[static_cast<std::size_t>(tile)];
    if (count > 0)
      tiles.push_back(writeTile(data / "tiles" / (std::to_string(tile) + ".part"),
                                data / "tiles" / (std::to_string(tile) + ".bin"), count, !input.raw_classes.empty(), tile));
    progress.advance();
  }
  return tiles;
}

nlohmann::json ring(const Ring& ring, double z, const Eigen::Vector3d& origin) {
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector2d& p : ring.points) points.push_back({p.x() - origin.x(), p.y() - origin.y(), z - origin.z()});
  return points;
}

// buildings.glb, inventory.json and footprints.json; the number of buildings.
std::size_t writeBuildings(const BuildingExportContext& context, const Eigen::Vector3d& origin, const fs::path& data) {
  const std::vector<ProjectedBuilding> projected = projectBuildings(context, (data / "buildings.glb").string());
  nlohmann::json inventory = nlohmann::json::object(), footprints = nlohmann::json::array();
  std::vector<GltfBuilding> meshes;
  for (const ProjectedBuilding& building : projected) {
    const Building& source = *building.source;
    inventory[std::to_string(source.id)] = attributesJson(building.attributes);
    nlohmann::json rings = nlohmann::json::array();
    for (const Polygon& polygon : source.footprint) {
      rings.push_back(ring(polygon.outer, source.ground_z, origin));
      for (const Ring& hole : polygon.holes) rings.push_back(ring(hole, source.ground_z, origin));
    }
    footprints.push_back({{"building_id", source.id}, {"rings", rings}});
    meshes.push_back({source.id, source.lod22 ? &*source.lod22 : &source.lod12, building.attributes});
  }
  if (!meshes.empty()) {
    GltfPlacement placement;
    placement.origin = origin;
    writeTextFileAtomically(data / "buildings.glb", buildingsGlb(meshes, placement, {{"frame", "viewer"}}));
  }
  writeTextFileAtomically(data / "inventory.json", inventory.dump());
  writeTextFileAtomically(data / "footprints.json", footprints.dump());
  return meshes.size();
}

nlohmann::json camerasJson(const std::vector<ViewerCamera>& cameras, const Eigen::Vector3d& origin) {
  nlohmann::json list = nlohmann::json::array();
  for (const ViewerCamera& camera : cameras) {
    const Eigen::Matrix3d to_enu = camera.rotation.transpose();  // camera axes in ENU, as columns
    list.push_back({{"name", camera.name},
                    {"center", vector3(camera.center - origin)},
                    {"right", vector3(to_enu.col(0))},
                    {"down", vector3(to_enu.col(1))},
                    {"ahead", vector3(to_enu.col(2))},
                    {"fx", camera.fx},
                    {"fy", camera.fy},
                    {"width", camera.width},
                    {"height", camera.height}});
  }
  return list;
}

void writeAssets(const fs::path& folder) {
  for (const ViewerAsset& asset : viewerAssets()) {
    const fs::path path = folder / asset.path;
    fs::create_directories(path.parent_path());
    writeTextFileAtomically(path, std::string(reinterpret_cast<const char*>(asset.begin),
                                              static_cast<std::size_t>(asset.end - asset.begin)));
  }
}

}  // namespace

ViewerSummary writeViewer(const fs::path& folder, const ViewerInput& input) {
  const CloudExtent extent = measureCloud(input);
  if (extent.count == 0) throw fileError(folder, "the run's labelled cloud has no point to show");
  if (!input.raw_classes.empty() && input.raw_classes.size() != extent.count)
    throw Error("viewer: " + std::to_string(input.raw_classes.size()) + " raw labels for " +
                std::to_string(extent.count) + " points");
  const Eigen::Vector3d origin = extent.bounds.center().array().round();
  ViewerSummary summary;
  summary.points = extent.count;
  writeDirectoryAtomically(folder, [&](const fs::path& temporary) {
    writeAssets(temporary);
    const fs::path data = temporary / "data";
    TopView top(extent.bounds, extent.count);
    const nlohmann::json tiles = writePointTiles(input, extent, origin, data, top);
    summary.tiles = tiles.size();
    summary.buildings = writeBuildings(*input.buildings, origin, data);
    nlohmann::json classes = nlohmann::json::array();
    for (const ClassInfo& info : input.classes->classes())
      classes.push_back({{"id", info.id}, {"name", info.name}, {"color", info.color}});
    const GeodeticPoint geo = input.buildings->georeference.enuToGeodetic(origin);
    const nlohmann::json manifest = {
        {"format", "aerial_lift viewer 1"},
        {"title", input.title},
        {"origin_enu", vector3(origin)},
        {"origin_wgs84", {{"lat", geo.lat}, {"lon", geo.lon}, {"height", geo.height}}},
        {"crs", input.buildings->crs.code()},
        {"bounds", {{"min", vector3(extent.bounds.min() - origin)}, {"max", vector3(extent.bounds.max() - origin)}}},
        {"classes", classes},
        {"base_layer", {{"image", "ground.png"},
                        {"min", {top.min().x() - origin.x(), top.min().y() - origin.y()}},
                        {"max", {top.max().x() - origin.x(), top.max().y() - origin.y()}},
                        {"z", extent.bounds.min().z() - origin.z()}}},
        {"points", {{"count", extent.count}, {"colors", extent.colors}, {"raw_classes", !input.raw_classes.empty()},
                    {"tiles", tiles}}},
        {"buildings", summary.buildings > 0 ? nlohmann::json({{"mesh", "buildings.glb"}, {"count", summary.buildings}})
                                            : nlohmann::json()},
        {"inventory", "inventory.json"},
        {"footprints", "footprints.json"},
        {"cameras", camerasJson(input.cameras, origin)},
    };
    writeTextFileAtomically(data / "manifest.json", manifest.dump(1));
  });
  return summary;
}

}  // namespace aerial_lift
