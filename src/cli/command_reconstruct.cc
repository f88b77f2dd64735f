// aerial_lift reconstruct IMAGES --out SCENE [--origin LAT,LON[,H]] [--max-size PX]: COLMAP's
// structure from motion on a folder of survey photos, georeferenced from their GPS, as a scene folder.

#include <cstdio>
#include <memory>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/reconstruct/sfm_reconstruction.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct ReconstructCommandOptions {
  std::string photos, out, origin;
  ReconstructOptions reconstruction;
};

GeodeticPoint parseOrigin(const std::string& text) {
  std::vector<double> values;
  std::istringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw Error("--origin \"" + text + "\": expected LAT,LON or LAT,LON,HEIGHT in degrees and metres");
    }
  }
  if (values.size() < 2 || values.size() > 3 || std::abs(values[0]) > 90 || std::abs(values[1]) > 180)
    throw Error("--origin \"" + text + "\": expected LAT,LON or LAT,LON,HEIGHT (latitude -90..90, longitude -180..180)");
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

void setupReconstruct(CLI::App& app, const GlobalOptions& globals) {
  auto o = std::make_shared<ReconstructCommandOptions>();
  CLI::App* command = app.add_subcommand("reconstruct", "COLMAP structure from motion on survey photos, georeferenced from their GPS");
  command->add_option("images", o->photos, "Folder of photos (JPEG/PNG/TIFF, GPS in EXIF)")->required();
  command->add_option("--out", o->out, "Scene folder to create")->required();
  command->add_option("--origin", o->origin, "LAT,LON[,H]: the local ENU origin (default: the photos' mean GPS position); without GPS, where the "
                      "cameras' centroid is placed (scale unknown)");
  command->add_option("--max-size", o->reconstruction.max_size, "Downscale photos whose longest side exceeds this (pixels)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--matcher", o->reconstruction.matcher, "auto (exhaustive up to 200 photos; above, spatial on the GPS where half the photos have it, else "
                      "sequential), exhaustive, spatial or sequential")
      ->check(CLI::IsMember({"auto", "exhaustive", "spatial", "sequential"}));
  command->add_option("--max-features", o->reconstruction.max_features, "SIFT features per photo (CPU matching time grows with its square)")
      ->check(CLI::PositiveNumber);
  command->add_option("--camera-model", o->reconstruction.camera_model, "COLMAP camera model per camera body")
      ->check(CLI::IsMember({"SIMPLE_RADIAL", "RADIAL", "OPENCV", "PINHOLE", "SIMPLE_PINHOLE"}));
  command->add_option("--min-registered", o->reconstruction.min_registered_fraction,
                      "Fewest registered photos, as a fraction of all, below which the reconstruction fails")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--gps-inlier", o->reconstruction.gps.inlier_threshold_m,
                      "Metres within which a camera centre must fit its GPS position to count in the georeference")
      ->check(CLI::PositiveNumber);
  command->add_option("--altitude-offset", o->reconstruction.altitude_offset_m,
                      "Metres added to every EXIF GPS altitude (photos whose altitude is above the take-off point, as "
                      "older DJI drones write it: the take-off's height above sea level)");
  command->callback([o, &globals] {
    if (!o->origin.empty()) o->reconstruction.origin = parseOrigin(o->origin);
    o->reconstruction.threads = globals.threads;
    const nlohmann::json report = reconstructScene(o->photos, o->out, o->reconstruction);
    const nlohmann::json& model = report["model"];
    const nlohmann::json& geo = report["georeference"];
    char summary[512];
    std::snprintf(summary, sizeof summary,
                  "%d of %d photos registered, %d points, mean reprojection error %.3f px, mean track length %.2f",
                  model["registered"].get<int>(), report["photos"].get<int>(), model["points"].get<int>(),
                  model["mean_reprojection_error_px"].get<double>(), model["mean_track_length"].get<double>());
    Progress::message("reconstruct", summary);
    if (geo["method"] == "gps") {
      std::snprintf(summary, sizeof summary,
                    "georeferenced on the GPS of %d photos (%d inliers): camera centre vs GPS median %.2f m, max %.2f m, "
                    "RMS horizontal %.2f m, vertical %.2f m",
                    geo["photos_with_gps"].get<int>(), geo["inliers"].get<int>(), geo["median_residual_m"].get<double>(),
                    geo["max_residual_m"].get<double>(), geo["rms_horizontal_m"].get<double>(),
                    geo["rms_vertical_m"].get<double>());
      Progress::message("reconstruct", summary);
    }
    const nlohmann::json& seconds = report["seconds"];
    std::snprintf(summary, sizeof summary, "scene %s written; COLMAP took %.0f s (features %.0f, matching %.0f, mapping %.0f)",
                  o->out.c_str(),
                  seconds["features"].get<double>() + seconds["matching"].get<double>() + seconds["mapping"].get<double>(),
                  seconds["features"].get<double>(), seconds["matching"].get<double>(), seconds["mapping"].get<double>());
    Progress::message("reconstruct", summary);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(reconstruct, setupReconstruct);

}  // namespace aerial_lift::cli
