#pragma once
// `aerial_lift synth`: writes a complete synthetic scene folder (DESIGN.md §2) with its ground
// truth in gt/ — images, COLMAP text model, MVS depth maps, dense cloud, noisy semantic labels and
// SAM masks, geo.json and split.json — for a preset and a seed. The folder is written under a
// temporary name and renamed at the end; output is bit-identical for a seed whatever the thread
// count.

#include <cstdint>
#include <filesystem>
#include <string>

#include "aerial_lift/geo/geodetic_point.h"

namespace aerial_lift {

struct SynthOptions {
  std::string preset = "small";
  std::uint64_t seed = 1;
  std::filesystem::path out;
  GeodeticPoint origin{22.5431, 113.9366, 0.0};
  std::filesystem::path noise_file;  // label-noise parameters; empty: the defaults of DESIGN.md §6
  std::string sam_style;             // SAM style over those parameters (samStyleNames()); empty: theirs
};

struct SynthSummary {
  int images = 0;
  int width = 0, height = 0;
  std::size_t buildings = 0, trees = 0, cars = 0, triangles = 0;
  std::size_t sparse_points = 0, dense_points = 0;
  double depth_hole_fraction = 0.0;  // share of MVS depth pixels left empty
  double seconds = 0.0;
};

SynthSummary generateSyntheticScene(const SynthOptions& options);

// Throws unless `folder` does not exist, is empty, or holds a previous synth output (its
// gt/city.json names the synth generator).
void requireReplaceableSceneFolder(const std::filesystem::path& folder);

}  // namespace aerial_lift
