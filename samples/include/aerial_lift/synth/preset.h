#pragma once
// The synthetic scene presets (tiny, small, medium): image size, survey geometry (altitude, rig,
// lawn-mower grid and overlaps), city limits and the amounts of simulated MVS data.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

struct SynthPreset {
  std::string name;
  int width = 320, height = 240;
  double nadir_hfov_deg = 70.0;
  double nadir_radial_k = -0.02;      // SIMPLE_RADIAL k of the nadir camera
  double oblique_focal_factor = 1.15; // oblique focal length / nadir focal length
  double oblique_tilt_deg = 40.0;     // from the vertical, forward/back/left/right
  double altitude = 110.0;            // camera height above the terrain at the origin, metres
  int flight_lines = 3;
  int stations_per_line = 4;
  double forward_overlap = 0.75;      // nadir image overlap along a line
  double side_overlap = 0.70;         // nadir image overlap between lines
  double max_building_height = 50.0;  // ≤ altitude − 60
  double terrain_slope = 0.005;       // magnitude of the terrain gradient
  double central_block = 74.0;        // span of the block under the survey centre, metres
  int samples_per_side = 2;           // anti-aliasing: samples_per_side² stratified rays per pixel
  int sparse_points_per_view = 200;
  int dense_stride = 2;               // dense fusion samples every dense_stride-th pixel

  double nadirFocal() const;              // pixels
  double nadirGsd() const;                // metres per pixel on flat ground
  Eigen::Vector2d nadirFootprint() const; // metres (across, along the flight line)
  double lineSpacing() const;
  double stationSpacing() const;
  // Half extents of the area the nadir images cover (centred on the origin).
  Eigen::Vector2d surveyHalfExtent() const;
  int imageCount() const { return 5 * flight_lines * stations_per_line; }
};

// Error naming the known presets for an unknown name.
SynthPreset synthPreset(const std::string& name);
std::vector<std::string> synthPresetNames();

}  // namespace aerial_lift
