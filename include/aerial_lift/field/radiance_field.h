#pragma once
// The radiance field of the paper, sized for a CPU: a hash-grid encoding, a density network (one
// hidden layer, its first output the log-density, all outputs the geometry features), and a colour
// network on the geometry features, the view direction's spherical harmonics and a learned
// per-photo appearance code (sigmoid output). The appearance codes (NeRF-W, Mega-NeRF) absorb what
// changes from photo to photo — exposure, white balance, two camera bodies — so that it does not
// become geometry; a view without a code of its own (a held-out or far view) takes their mean.
// Density is exp(raw - log(box size)) so that a fresh field is nearly transparent whatever the
// scene's size (instant-ngp's behaviour in its unit cube).

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "aerial_lift/field/hash_grid.h"
#include "aerial_lift/field/mlp.h"
#include "aerial_lift/field/scene_box.h"

namespace aerial_lift {

struct RadianceFieldConfig {
  HashGridConfig grid;
  int density_hidden = 64;
  int geometry_features = 16;
  int colour_hidden = 64;
  int colour_hidden_layers = 2;
  int appearance_dims = 8;     // length of each photo's appearance code; 0: none
  int appearance_images = 0;   // photos with a code (the training views, in their order)

  nlohmann::json toJson() const;
  static RadianceFieldConfig fromJson(const nlohmann::json& json);
};

class RadianceField {
 public:
  RadianceField(const RadianceFieldConfig& config, const SceneBox& box, std::uint64_t seed);

  const RadianceFieldConfig& config() const { return config_; }
  HashGridEncoding& grid() { return grid_; }
  const HashGridEncoding& grid() const { return grid_; }
  Mlp& densityNetwork() { return density_; }
  const Mlp& densityNetwork() const { return density_; }
  Mlp& colourNetwork() { return colour_; }
  const Mlp& colourNetwork() const { return colour_; }
  std::vector<float>& background() { return background_; }  // RGB seen where rays leave the box
  Eigen::Vector3f backgroundColour() const { return {background_[0], background_[1], background_[2]}; }
  // appearance_images x appearance_dims codes, photo after photo.
  std::vector<float>& appearanceCodes() { return appearance_; }
  const std::vector<float>& appearanceCodes() const { return appearance_; }
  // Photo `image`'s code, or (image < 0) the mean of all codes; empty without appearance codes.
  Eigen::VectorXf appearanceCode(int image) const;

  // Density of a geometry-network output row (trunc_exp as instant-ngp: exp with its argument
  // clamped to [-15, 15]); derivative = the density itself inside the clamp.
  float density(float raw) const;

  // Encoded positions (grid outputs x n), geometry features (geometry_features x n) and densities.
  struct Geometry {
    Eigen::MatrixXf encoded;
    Eigen::MatrixXf features;
    std::vector<float> sigma;
  };
  void evaluateGeometry(const float* positions, std::size_t n, Geometry& out, Mlp::Cache* cache) const;
  // Densities only (occupancy updates, transmittance passes).
  void evaluateDensity(const std::vector<float>& positions, std::vector<float>& sigma) const;
  // Colour network input ([features; SH(direction); appearance]) and RGB in [0,1] (3 x n).
  // `appearance` holds each sample's code (appearance_dims x n), or one code for all (one column),
  // or nothing when the field has no codes.
  void evaluateColour(const Eigen::MatrixXf& features, const float* directions, const Eigen::MatrixXf& appearance,
                      Eigen::MatrixXf& input, Eigen::MatrixXf& rgb, Mlp::Cache* cache) const;
  // The first row of the appearance code in the colour network's input (its gradient rows).
  int appearanceInputRow() const;

 private:
  RadianceFieldConfig config_;
  float density_bias_;
  HashGridEncoding grid_;
  Mlp density_;
  Mlp colour_;
  std::vector<float> background_{0.5f, 0.5f, 0.5f};
  std::vector<float> appearance_;
};

}  // namespace aerial_lift
