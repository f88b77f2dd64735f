#include "whole_files.h"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/pointcloud/las_reader.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "aerial_lift/scene/colmap_model_io.h"
#include "aerial_lift/scene/depth_map.h"
#include "draco_checks.h"
#include "open_mesh_reading.h"
#include "test_support.h"

namespace aerial_lift::testing {
namespace {
namespace fs = std::filesystem;

// Each check throws (or returns a problem) when the file is not whole.
using Check = std::function<std::string(const fs::path&)>;

std::string wholeJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::accept(in) ? "" : "not a whole JSON document";
}

std::string wholeLas(const fs::path& file) {
  LasReader reader(file);
  std::vector<LasPointRecord> records;
  std::uint64_t read = 0;
  while (reader.readRecords(65536, records)) read += records.size();
  return read == reader.count() ? "" : std::to_string(read) + " of " + std::to_string(reader.count()) + " points";
}

std::string plyHeader(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  return header;
}

// A point cloud through our reader; a mesh (it has faces) through OpenMesh.
std::string wholePly(const fs::path& file) {
  if (plyHeader(file).find("element face") != std::string::npos)
    return readWithOpenMesh(file).read ? "" : "OpenMesh cannot read it";
  PlyReader reader(file);
  PointChunk chunk;
  std::uint64_t read = 0;
  while (reader.read(65536, chunk)) read += chunk.size();
  return read == reader.count() ? "" : std::to_string(read) + " of " + std::to_string(reader.count()) + " points";
}

std::string wholeObj(const fs::path& file) {
  const std::string text = readFile(file);
  if (text.empty() || text.back() != '\n') return "does not end with a whole line";
  return readWithOpenMesh(file).read ? "" : "OpenMesh cannot read it";
}

std::string wholeDraco(const fs::path& file) {
  TempDir dir;
  dracoDecodeToPly(file, dir / "decoded.ply");
  return "";
}

std::string wholeDepthMap(const fs::path& file) {
  return readColmapDepthMap(file).empty() ? "an empty depth map" : "";
}

std::string wholeImage(const fs::path& file) {
  return cv::imread(file.string(), cv::IMREAD_UNCHANGED).empty() ? "OpenCV cannot read it" : "";
}

// GeoPackage, CSV, GeoJSON: every feature through GDAL.
std::string wholeVector(const fs::path& file) {
  GDALAllRegister();
  CPLErrorReset();
  const auto close = [](GDALDataset* d) { GDALClose(d); };
  std::unique_ptr<GDALDataset, decltype(close)> dataset(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY),
                                                        close);
  if (!dataset) return "GDAL cannot open it: " + std::string(CPLGetLastErrorMsg());
  for (OGRLayer* layer : dataset->GetLayers()) {
    layer->ResetReading();
    while (OGRFeature* feature = layer->GetNextFeature()) OGRFeature::DestroyFeature(feature);
    if (CPLGetLastErrorType() >= CE_Failure) return "GDAL: " + std::string(CPLGetLastErrorMsg());
  }
  return "";
}

std::string wholeGeoJson(const fs::path& file) {
  const std::string problem = wholeJson(file);
  return problem.empty() ? wholeVector(file) : problem;
}

std::string wholeHtml(const fs::path& file) {
  return readFile(file).find("</html>") != std::string::npos ? "" : "no </html>";
}

std::string wholeCheckpoint(const fs::path& file) {
  (void)Checkpoint::read(file);
  return "";
}

// A binary glTF: its header's length is the file's, the JSON chunk parses and the binary chunk
// holds the buffer the JSON announces.
std::string wholeGlb(const fs::path& file) {
  const std::string bytes = readFile(file);
  const auto word = [&](std::size_t at) {
    std::uint32_t value = 0;
    if (at + 4 <= bytes.size()) std::memcpy(&value, bytes.data() + at, 4);
    return value;
  };
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || word(4) != 2) return "not a glTF 2.0 binary";
  if (word(8) != bytes.size()) return "header announces " + std::to_string(word(8)) + " bytes, the file has " + std::to_string(bytes.size());
  const std::uint32_t json_length = word(12);
  if (20 + static_cast<std::size_t>(json_length) > bytes.size()) return "the JSON chunk runs past the end";
  const nlohmann::json json = nlohmann::json::parse(bytes.substr(20, json_length));
  const std::size_t bin = 20 + json_length;
  const std::uint64_t buffer = json.contains("buffers") ? json["buffers"][0].value("byteLength", std::uint64_t{0}) : 0;
  if (buffer > 0 && (bin + 8 > bytes.size() || word(bin) < buffer)) return "the binary chunk is shorter than the buffer";
  return "";
}

// JavaScript (the viewer's modules): node's syntax check, as an ES module.
std::string wholeJavaScript(const fs::path& file) {
  const TempDir dir;
  fs::copy_file(file, dir / "module.mjs");
  const CommandResult check = runCommand("node --check " + shellQuote((dir / "module.mjs").string()));
  return check.exit_code == 0 ? "" : "node --check: " + check.err.substr(0, 200);
}

std::string wholeText(const fs::path& file) {
  const std::string text = readFile(file);
  return !text.empty() && text.back() == '\n' ? "" : "does not end with a whole line";
}

// A viewer's point tile (data/tiles/<k>.bin beside data/manifest.json): the size its manifest
// entry's point count gives; any other .bin is a COLMAP depth map.
std::string wholeBinary(const fs::path& file) {
  const fs::path manifest = file.parent_path().parent_path() / "manifest.json";
  if (file.parent_path().filename() != "tiles" || !fs::exists(manifest)) return wholeDepthMap(file);
  const nlohmann::json points = readJsonFile(manifest).at("points");
  const std::string name = "tiles/" + file.filename().string();
  for (const auto& tile : points.at("tiles"))
    if (tile.at("file") == name) {
      const std::uint64_t expected = tile.at("count").get<std::uint64_t>() * (points.at("raw_classes").get<bool>() ? 22 : 21);
      return fs::file_size(file) == expected ? "" : std::to_string(fs::file_size(file)) + " bytes, " + std::to_string(expected) + " expected";
    }
  return "not in the viewer's manifest";
}

// A COLMAP text model is checked whole, once, through its cameras.txt.
std::string wholeColmapText(const fs::path& file) {
  if (file.filename() != "cameras.txt" && fs::exists(file.parent_path() / "cameras.txt")) return "";
  (void)readSparseModelText(file.parent_path());
  return "";
}

const std::map<std::string, Check>& checks() {
  static const std::map<std::string, Check> by_extension = {
      {".json", wholeJson},    {".geojson", wholeGeoJson}, {".las", wholeLas},        {".ply", wholePly},
      {".obj", wholeObj},      {".drc", wholeDraco},       {".bin", wholeBinary},     {".png", wholeImage},
      {".gpkg", wholeVector},  {".csv", wholeVector},      {".html", wholeHtml},      {".ckpt", wholeCheckpoint},
      {".txt", wholeColmapText}, {".glb", wholeGlb},       {".js", wholeJavaScript},  {".LICENSE", wholeText}};
  return by_extension;
}

}  // namespace

std::vector<std::string> problemsWithOutputs(const fs::path& folder, bool temporaries_allowed) {
  std::vector<std::string> problems;
  auto it = fs::recursive_directory_iterator(folder);
  for (; it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& path = it->path();
    const std::string name = path.filename().string();
    if (temporaryWriter(name)) {
      if (!temporaries_allowed) problems.push_back(path.string() + ": a temporary of an interrupted write is left");
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || name == ".lock") continue;  // the run lock's holder
    const auto check = checks().find(path.extension().string());
    if (check == checks().end()) {
      problems.push_back(path.string() + ": no check for files like this (add one to tests/support/whole_files.cc)");
      continue;
    }
    std::string problem;
    try {
      problem = check->second(path);
    } catch (const std::exception& e) {
      problem = e.what();
    }
    if (!problem.empty()) problems.push_back(path.string() + ": " + problem);
  }
  return problems;
}

}  // namespace aerial_lift::testing
