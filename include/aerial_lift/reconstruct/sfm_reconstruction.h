#pragma once
// A folder of survey photos to a scene folder (DESIGN.md §2) on a CPU: the photos imported (upright,
// downscaled where asked, one camera per body), COLMAP's feature extraction, matching (exhaustive
// for small sets, spatial on the GPS priors for large ones) and mapping, the largest model kept, and
// the georeference from the photos' GPS (gps_alignment.h) — or, without GPS (or with GPS that no
// similarity fits: a warning), the model placed upright at a given origin with its scale unknown.
// Written to a temporary folder beside SCENE and renamed when complete; COLMAP's logs go to
// SCENE/colmap/logs, or stay in SCENE.colmap-logs when a step fails.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "aerial_lift/geo/geodetic_point.h"
#include "aerial_lift/reconstruct/gps_alignment.h"

namespace aerial_lift {

struct ReconstructOptions {
  int max_size = 0;                         // longest side of the scene's photos; 0: as they are
  std::optional<GeodeticPoint> origin;      // --origin: the ENU origin (the GPS mean if not given; required without GPS)
  // Added to every EXIF altitude: DJI's older bodies (FC300X, FC350) write the height above the
  // take-off point though the tag says sea level; the take-off's height above sea level fixes them.
  double altitude_offset_m = 0.0;
  std::string matcher = "auto";             // auto | exhaustive | spatial | sequential
  int exhaustive_limit = 200;               // auto: exhaustive up to this many photos, spatial above
  double min_registered_fraction = 0.5;     // fewer registered photos is an error
  std::string camera_model = "RADIAL";      // COLMAP camera model per body (wide drone lenses: RADIAL)
  // SIFT features per photo: COLMAP's CPU matcher compares them by brute force, so its time grows
  // with their square; 4096 keeps 57 photos of 800x600 to minutes on 2 cores.
  int max_features = 4096;
  int threads = 0;                          // 0: all cores
  GpsAlignmentOptions gps;
};

// Returns the reconstruction's figures (also written to SCENE/reconstruction.json): photos,
// registered, points, mean reprojection error and track length, the georeference's residuals,
// seconds per step. Errors (one line): SCENE exists, no photos, no GPS and no origin, COLMAP
// missing or failing, too few photos registered.
nlohmann::json reconstructScene(const std::filesystem::path& photos, const std::filesystem::path& scene,
                                const ReconstructOptions& options = {});

}  // namespace aerial_lift
