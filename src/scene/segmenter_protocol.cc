#include "aerial_lift/scene/segmenter_protocol.h"

#include <nlohmann/json.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {
namespace {

// The longest image side cameras.json may give, in pixels (an aerial camera's is up to ~15 000).
constexpr std::int64_t kLargestImageSide = 1000000;

}  // namespace

void writeSegmenterCameras(const std::filesystem::path& path, const std::vector<SegmenterCamera>& cameras) {
  nlohmann::json images = nlohmann::json::array();
  for (const auto& c : cameras) {
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({c.rotation(r, 0), c.rotation(r, 1), c.rotation(r, 2)});
    images.push_back({{"name", c.name},
                      {"width", c.width},
                      {"height", c.height},
                      {"fx", c.fx},
                      {"fy", c.fy},
                      {"cx", c.cx},
                      {"cy", c.cy},
                      {"R", rotation},
                      {"t", {c.translation.x(), c.translation.y(), c.translation.z()}}});
  }
  writeJsonFile(path, {{"images", images}});
}

std::vector<SegmenterCamera> readSegmenterCameras(const std::filesystem::path& path) {
  const nlohmann::json json = readJsonFile(path);
  if (!json.is_object() || !json.contains("images") || !json["images"].is_array())
    throw fileError(path, "expected {\"images\": [...]}");
  std::vector<SegmenterCamera> cameras;
  try {
    for (const auto& entry : json["images"]) {
      SegmenterCamera c;
      c.name = entry.at("name").get<std::string>();
      c.width = static_cast<int>(integerIn(entry.at("width"), 1, kLargestImageSide, path, "image \"" + c.name + "\": width"));
      c.height = static_cast<int>(integerIn(entry.at("height"), 1, kLargestImageSide, path, "image \"" + c.name + "\": height"));
      c.fx = entry.at("fx").get<double>();
      c.fy = entry.at("fy").get<double>();
      c.cx = entry.at("cx").get<double>();
      c.cy = entry.at("cy").get<double>();
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) c.rotation(r, k) = entry.at("R").at(r).at(k).get<double>();
      for (int k = 0; k < 3; ++k) c.translation[k] = entry.at("t").at(k).get<double>();
      if (!(c.fx > 0) || !(c.fy > 0)) throw fileError(path, "image \"" + c.name + "\" has an invalid focal length");
      cameras.push_back(c);
    }
  } catch (const nlohmann::json::exception& e) {
    throw fileError(path, std::string("malformed camera entry: ") + e.what());
  }
  return cameras;
}

}  // namespace aerial_lift
