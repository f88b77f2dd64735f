#include "fuzzed_readers.h"

#include <algorithm>
#include <fstream>

#include <Eigen/Geometry>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/instance_prototypes.h"
#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/ingest/footprint_reader.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/class_table.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "aerial_lift/scene/sam_masks.h"
#include "aerial_lift/scene/segmenter_protocol.h"
#include "aerial_lift/scene/split.h"

namespace aerial_lift::fuzz {
namespace {

void readLas(const std::filesystem::path& folder) {
  LasReader records(folder / "points.las");
  std::vector<LasPointRecord> batch;
  while (records.readRecords(512, batch))
    for (const LasExtraBytesField& field : records.extraBytes())
      for (int element = 0; element < field.elementCount(); ++element) records.extraBytesValue(batch.front(), field.name, element);
  LasReader points(folder / "points.las");
  PointChunk chunk;
  std::vector<std::uint8_t> classifications;
  while (points.read(512, chunk, classifications)) {
  }
}

// LAZ: the chunk table, every chunk decoded as raw records and as points.
void readLaz(const std::filesystem::path& folder) {
  LasReader records(folder / "points.laz");
  std::vector<std::uint8_t> raw;
  while (records.readRawRecords(512, raw)) {
  }
  LasReader points(folder / "points.laz");
  PointChunk chunk;
  while (points.read(512, chunk)) {
  }
}

void readPly(const std::filesystem::path& folder) {
  PlyReader reader(folder / "points.ply");
  PointChunk chunk;
  while (reader.read(512, chunk)) {
  }
}

// As the instance checkpoint's reader does (trained_fields.cc): its errors name the file.
void readPrototypes(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / "prototypes.json";
  const nlohmann::json json = readJsonFile(path);
  InstancePrototypes prototypes;
  try {
    prototypes = InstancePrototypes::fromJson(json, 8);
  } catch (const Error& e) {
    throw fileError(path, e.what());
  }
  const float output[8] = {0.5f, -0.5f, 0.25f, 0.0f, 1.0f, 0.0f, -1.0f, 0.125f};
  prototypes.id(output, {0.0, 0.0});
}

void readFootprintsNearDelft(const std::filesystem::path& folder) {
  const Georeference georeference = Georeference::atOrigin(52.0, 4.37, 0.0);
  readFootprints((folder / "footprints.geojson").string(), "id", georeference, 0.0,
                 Eigen::AlignedBox2d(Eigen::Vector2d(-5000.0, -5000.0), Eigen::Vector2d(5000.0, 5000.0)));
}

}  // namespace

const std::vector<FuzzedReader>& fuzzedReaders() {
  using Path = const std::filesystem::path&;
  static const std::vector<FuzzedReader> readers = {
      {"las_reader", {"points.las"}, readLas},
      {"laz_reader", {"points.laz"}, readLaz},
      {"ply_reader", {"points.ply"}, readPly},
      {"colmap_text", {"cameras.txt", "images.txt", "points3D.txt"},
       [](Path f) { validateSparseModel(readSparseModelText(f), f, ColmapFormat::Text); }},
      {"colmap_binary", {"cameras.bin", "images.bin", "points3D.bin"},
       [](Path f) { validateSparseModel(readSparseModelBinary(f), f, ColmapFormat::Binary); }},
      {"colmap_depth", {"view.png.geometric.bin"}, [](Path f) { readColmapDepthMap(f / "view.png.geometric.bin"); }},
      {"sam_png", {"view.png"}, [](Path f) { readSamMasks(f / "view.png").toIdMap(); }},
      {"sam_json", {"view.json"}, [](Path f) { readSamMasks(f / "view.json").toIdMap(); }},
      {"geo_json", {"geo.json"}, [](Path f) { Georeference::fromJsonFile(f / "geo.json"); }},
      {"split_json", {"split.json"}, [](Path f) { Split::fromJsonFile(f / "split.json", {"a.png", "b.png", "c.png"}); }},
      {"classes_json", {"classes.json"}, [](Path f) { ClassTable::fromJsonFile(f / "classes.json"); }},
      {"segmenter_cameras", {"cameras.json"}, [](Path f) { readSegmenterCameras(f / "cameras.json"); }},
      {"inventory", {"inventory.json"}, [](Path f) { readInventory(f / "inventory.json"); }},
      {"prototypes", {"prototypes.json"}, readPrototypes},
      {"footprints", {"footprints.geojson"}, readFootprintsNearDelft},
  };
  return readers;
}

const FuzzedReader& fuzzedReader(const std::string& name) {
  for (const FuzzedReader& reader : fuzzedReaders())
    if (reader.name == name) return reader;
  throw Error("no fuzzed reader \"" + name + "\"");
}

void writeInput(const FuzzedReader& reader, const std::filesystem::path& folder, const std::uint8_t* data, std::size_t size) {
  const std::string separator = kFileSeparator;
  const std::uint8_t* begin = data;
  const std::uint8_t* end = data + size;
  for (std::size_t k = 0; k < reader.files.size(); ++k) {
    const std::uint8_t* next = k + 1 < reader.files.size() ? std::search(begin, end, separator.begin(), separator.end()) : end;
    std::ofstream out(folder / reader.files[k], std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(begin), static_cast<std::streamsize>(next - begin));
    begin = next == end ? end : next + separator.size();
  }
}

}  // namespace aerial_lift::fuzz
