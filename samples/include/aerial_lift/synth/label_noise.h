#pragma once
// The label-noise model of the synthetic scenes (DESIGN.md §6): from the exact per-pixel truth of
// one view it makes the 2-D labels a real segmenter would give — Mask2Former-like semantic maps
// (large roofs labelled ground, missed cars, dilated or eroded tree crowns, jittered borders) and
// SAM-like instance masks (buildings cut into pieces, nested rooftop structures, occasional
// merges of touching buildings, a mask per car and tree, ground cut into patches). SAM styles
// (withSamStyle) make the building masks behave as real SAM's do on large roofs: many pieces cut
// differently in every view, cuts along ridges and height steps, two buildings in one mask, parts
// of a roof in no mask. Every draw is
// keyed by (scene seed, camera, object), so the noise is independent across views yet
// reproducible. Parameters live in gt/noise.json.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "aerial_lift/synth/renderer.h"

namespace aerial_lift {

struct LabelNoiseModel {
  // Roof <-> ground confusion: p = p_max · clamp((a − a0) / (a1 − a0), 0, 1) for flat grey roofs,
  // p · other_roof_factor otherwise; a confused roof loses coverage ∈ [coverage_min, coverage_max]
  // of its visible pixels to ground, in 1..max_patches connected patches.
  double p_max = 0.9, a0 = 0.03, a1 = 0.25;
  double other_roof_factor = 0.5;
  double coverage_min = 0.5, coverage_max = 1.0;
  int max_patches = 2;
  double car_miss_probability = 0.4;
  int tree_morphology_min_px = 1, tree_morphology_max_px = 2;
  int border_jitter_px = 1;
  // SAM: 1 + floor(a / piece_area) pieces per building, at most max_pieces.
  double sam_piece_area = 0.04;
  int sam_max_pieces = 6;
  double sam_merge_probability = 0.05;
  int sam_ground_patch_px = 48;  // typical side of a ground patch
  // A building's mask first cut along its roof facets and height steps (neighbouring pixels whose
  // normals differ by more than 15 degrees or whose depths by more than 0.5 m), per view.
  double sam_facet_cut_probability = 0.0;
  // A building's mask loses one patch of a fraction in [min, max] of its pixels (in no mask), per view.
  double sam_missing_probability = 0.0;
  double sam_missing_min = 0.1, sam_missing_max = 0.4;
  std::string sam_style = "default";  // the style these SAM parameters came from

  double confusionProbability(double roof_fraction, bool grey_flat_roof) const;
  int samPieces(double roof_fraction) const;

  // {"roof_confusion": {"p_max", "a0", "a1", "other_roof_factor", "coverage": [min, max],
  //  "max_patches"}, "cars": {"miss_probability"}, "trees": {"morphology_px": [min, max]},
  //  "borders": {"jitter_px"}, "sam": {"piece_area", "max_pieces", "merge_touching_probability",
  //  "ground_patch_px", "facet_cut_probability", "missing_probability", "missing_fraction": [min, max],
  //  "style"}}
  nlohmann::json toJson() const;
  // Keys may be left out (defaults); unknown keys, wrong types and out-of-range values are errors
  // that name the source and the key.
  static LabelNoiseModel fromJson(const nlohmann::json& json, const std::string& source_for_errors);
  static LabelNoiseModel fromJsonFile(const std::filesystem::path& path);

  // This model with the SAM parameters of a style (samStyleNames(); an unknown name is an error):
  // default (DESIGN.md §6); pieces (a roof cut into 1 + a / 1 % pieces, up to 12); ridges (cut along
  // facets and height steps in three views of four); merged (touching buildings share a mask one
  // time in three); partial (a tenth to four tenths of a roof in no mask, one time in three);
  // heavy (all of them).
  LabelNoiseModel withSamStyle(const std::string& style) const;
};

const std::vector<std::string>& samStyleNames();

// Identity of a camera for the noise draws: name, size, intrinsics and model-frame pose (x_cam =
// R x_model + t), rounded so that a copy read back from text files gives the same key.
std::uint64_t cameraNoiseKey(const std::string& name, int width, int height, double fx, double fy, double cx,
                             double cy, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// Fraction of the image covered by each building's visible roof (roof and rooftop-structure
// pixels), by building id.
std::map<std::uint16_t, double> visibleRoofFractions(const CityViewTruth& truth);

// grey_flat_roof[id] != 0 for buildings with a flat roof of asphalt-like albedo (index 0 unused).
cv::Mat1b simulateSemanticLabels(const CityViewTruth& truth, const std::vector<std::uint8_t>& grey_flat_roof,
                                 const LabelNoiseModel& model, std::uint64_t seed, std::uint64_t camera_key);
cv::Mat1w simulateSamMasks(const CityViewTruth& truth, const LabelNoiseModel& model, std::uint64_t seed,
                           std::uint64_t camera_key);

}  // namespace aerial_lift
