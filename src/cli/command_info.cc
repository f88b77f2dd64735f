// aerial_lift info SCENE [--json]: validates a scene folder and says what it holds.

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerial_lift/scene/scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct InfoOptions {
  std::string scene;
  bool json = false;
};

nlohmann::json describe(const Scene& scene) {
  const auto& model = scene.model();
  const auto& inventory = scene.inventory();
  std::map<std::string, int> models;
  for (const auto& [id, camera] : model.cameras) ++models[cameraModelName(camera.model)];
  std::map<std::string, int> sizes;
  for (const View& view : scene.views())
    ++sizes[std::to_string(view.width()) + "x" + std::to_string(view.height())];
  nlohmann::json classes = nlohmann::json::array();
  for (const auto& c : scene.classes().classes()) classes.push_back(c.name);
  const auto& origin = scene.georeference().origin();
  const Crs& crs = scene.georeference().defaultCrs();
  return {{"scene", scene.root().string()},
          {"cameras", model.cameras.size()},
          {"camera_models", models},
          {"image_files", inventory.image_files},
          {"registered_images", model.images.size()},
          {"train_images", scene.trainViews().size()},
          {"test_images", scene.testViews().size()},
          {"image_sizes", sizes},
          {"sparse_points", model.points.size()},
          {"sparse_reprojection_error_px", meanReprojectionError(model)},
          {"depth_maps", inventory.depth_maps},
          {"semantic_labels", inventory.semantic_labels},
          {"sam_masks", {{"png", inventory.sam_png}, {"json", inventory.sam_json}}},
          {"dense_points", inventory.dense_points},
          {"dense_file", inventory.dense_path.empty() ? "" : inventory.dense_path.filename().string()},
          {"classes", classes},
          {"origin", {{"lat", origin.lat}, {"lon", origin.lon}, {"height", origin.height}}},
          {"crs", {{"code", crs.code()}, {"name", crs.name}, {"epsg", crs.epsg}}},
          {"georeference", scene.georeference().provenance()},
          {"scale_known", scene.georeference().scaleKnown()},
          {"validation", {{"status", "ok"}, {"notes", inventory.notes}}}};
}

// {"PINHOLE": 2, "OPENCV": 1} -> "2 PINHOLE, 1 OPENCV" (with `of`: "2 of 640x480").
std::string joinCounts(const nlohmann::json& counts, const char* of = "") {
  std::string text;
  for (const auto& [key, value] : counts.items())
    text += (text.empty() ? "" : ", ") + value.dump() + " " + of + key;
  return text;
}

void printText(const nlohmann::json& d) {
  char origin[128];
  std::snprintf(origin, sizeof origin, "%.6f %s, %.6f %s, %.2f m", std::abs(d["origin"]["lat"].get<double>()),
                d["origin"]["lat"].get<double>() >= 0 ? "N" : "S", std::abs(d["origin"]["lon"].get<double>()),
                d["origin"]["lon"].get<double>() >= 0 ? "E" : "W", d["origin"]["height"].get<double>());
  std::ostringstream out;
  auto row = [&](const char* key, const std::string& value) { out << std::left << std::setw(18) << key << value << "\n"; };
  row("scene", d["scene"]);
  row("cameras", d["cameras"].dump() + " (" + joinCounts(d["camera_models"]) + ")");
  row("images", d["image_files"].dump() + " files, " + d["registered_images"].dump() + " registered (" +
                    d["train_images"].dump() + " train, " + d["test_images"].dump() + " test)");
  row("image sizes", joinCounts(d["image_sizes"], "of "));
  char error[64];
  std::snprintf(error, sizeof error, " (mean reprojection error %.3f px)", d["sparse_reprojection_error_px"].get<double>());
  row("sparse points", d["sparse_points"].dump() + error);
  row("depth maps", d["depth_maps"].dump());
  row("semantic labels", d["semantic_labels"].dump());
  row("SAM masks", std::to_string(d["sam_masks"]["png"].get<int>() + d["sam_masks"]["json"].get<int>()) +
                       " (png " + d["sam_masks"]["png"].dump() + ", json " + d["sam_masks"]["json"].dump() + ")");
  row("dense points", d["dense_file"].get<std::string>().empty()
                          ? std::string("none")
                          : d["dense_points"].dump() + " (" + d["dense_file"].get<std::string>() + ")");
  std::string classes;
  for (const auto& c : d["classes"]) classes += (classes.empty() ? "" : ", ") + c.get<std::string>();
  row("classes", classes);
  row("origin", origin);
  row("CRS", d["crs"]["code"].get<std::string>() + " (" + d["crs"]["name"].get<std::string>() + ")");
  const nlohmann::json& provenance = d["georeference"];
  if (provenance.value("method", "") == "gps") {
    char text[160];
    std::snprintf(text, sizeof text, "from the GPS of %d photos: camera centre vs GPS median %.2f m (RMS %.2f m horizontal, %.2f m vertical)",
                  provenance.value("photos_with_gps", 0), provenance.value("median_residual_m", 0.0),
                  provenance.value("rms_horizontal_m", 0.0), provenance.value("rms_vertical_m", 0.0));
    row("georeference", text);
  }
  if (!d["scale_known"].get<bool>())
    row("scale", "unknown: placed without GPS, distances are in model units, not metres");
  row("validation", "ok");
  for (const auto& note : d["validation"]["notes"]) row("  note", note.get<std::string>());
  std::cout << out.str();
}

void setupInfoCommand(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand("info", "Validate a scene folder and say what it holds");
  command->add_option("scene", options->scene, "Scene folder")->required();
  command->add_flag("--json", options->json, "Print a JSON object");
  command->callback([options] {
    const Scene scene = Scene::open(options->scene);
    const nlohmann::json description = describe(scene);
    if (options->json)
      std::cout << description.dump(2) << "\n";
    else
      printText(description);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(info, setupInfoCommand);

}  // namespace aerial_lift::cli
