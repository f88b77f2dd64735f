#include "aerial_lift/synth/preset.h"

#include <cmath>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

double SynthPreset::nadirFocal() const {
  return 0.5 * width / std::tan(0.5 * nadir_hfov_deg * M_PI / 180.0);
}

double SynthPreset::nadirGsd() const { return altitude / nadirFocal(); }

Eigen::Vector2d SynthPreset::nadirFootprint() const {
  return {width * nadirGsd(), height * nadirGsd()};
}

double SynthPreset::lineSpacing() const { return (1.0 - side_overlap) * nadirFootprint().x(); }

double SynthPreset::stationSpacing() const { return (1.0 - forward_overlap) * nadirFootprint().y(); }

Eigen::Vector2d SynthPreset::surveyHalfExtent() const {
  const Eigen::Vector2d footprint = nadirFootprint();
  return {0.5 * (flight_lines - 1) * lineSpacing() + 0.5 * footprint.x(),
          0.5 * (stations_per_line - 1) * stationSpacing() + 0.5 * footprint.y()};
}

SynthPreset synthPreset(const std::string& name) {
  SynthPreset p;
  p.name = name;
  if (name == "tiny") {
    p.width = 160, p.height = 120;
    p.altitude = 100.0;
    p.flight_lines = 1, p.stations_per_line = 2;
    p.max_building_height = 40.0;
    p.terrain_slope = 0.004;
    p.central_block = 54.0;
    p.sparse_points_per_view = 120;
  } else if (name == "small") {
    p.width = 320, p.height = 240;
    p.altitude = 110.0;
    p.flight_lines = 3, p.stations_per_line = 4;
    p.max_building_height = 50.0;
    p.terrain_slope = 0.005;
    p.central_block = 74.0;
    p.sparse_points_per_view = 250;
  } else if (name == "medium") {
    p.width = 640, p.height = 480;
    p.altitude = 140.0;
    p.flight_lines = 5, p.stations_per_line = 8;
    p.max_building_height = 80.0;
    p.terrain_slope = 0.006;
    p.central_block = 86.0;
    p.sparse_points_per_view = 400;
    p.dense_stride = 3;
  } else if (name == "large") {
    // The scale of the paper's largest UrbanBIS scenes (999 photos over up to 550 m x 530 m): medium's
    // photos and city over about 780 m x 770 m, 990 photos, for surveys in blocks.
    p = synthPreset("medium");
    p.name = name;
    p.flight_lines = 11, p.stations_per_line = 18;
  } else {
    throw Error("unknown preset \"" + name + "\" (expected tiny, small, medium or large)");
  }
  return p;
}

std::vector<std::string> synthPresetNames() { return {"tiny", "small", "medium", "large"}; }

}  // namespace aerial_lift
