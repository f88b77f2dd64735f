#pragma once
// A depth prior without MVS: the structure-from-motion points a view observes, each at the pixel
// where it projects with the view's pose, with its camera-frame depth and a weight that trusts long
// tracks and small reprojection errors. It feeds the same depth loss and depth-guided sampling as
// MVS depth, for the views that have none (a CPU machine cannot run COLMAP's patch_match_stereo).

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace aerial_lift {

class Scene;
struct View;

struct SparseDepthSample {
  int pixel = 0;         // row * width + column
  float depth_z = 0.0f;  // camera-frame depth, ENU metres
  float weight = 0.0f;   // 0..1
};

struct SparseDepthOptions {
  // weight = min(1, (track length - 1) / (full_weight_track - 1)) * exp(-(error / error_scale_px)^2 / 2)
  int full_weight_track = 5;
  double error_scale_px = 1.0;
  double max_error_px = 4.0;  // points with a larger mean reprojection error are left out
};

// One sample per pixel (the heaviest where two points project into one pixel), by pixel.
std::vector<SparseDepthSample> sparseDepthSamples(const Scene& scene, const View& view, const SparseDepthOptions& options = {});

// Where the surface is to be looked for at every pixel of a view with only sparse depth: the median
// depth of the samples in each square cell, empty cells taking their nearest filled cell's, at full
// resolution (0 everywhere when there are no samples). The cells hold about four samples each on
// average (8 to 64 pixels a side). Guides the sampling of rays along the depth; never supervises it.
cv::Mat1f sparseDepthGuide(const std::vector<SparseDepthSample>& samples, int width, int height);

}  // namespace aerial_lift
