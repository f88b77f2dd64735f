#pragma once
// The georeference of a structure-from-motion model from the photos' GPS: a similarity from the
// camera centres (model frame) to the GPS positions in a local East-North-Up frame, found robustly
// (RANSAC over minimal sets of three, Eigen::umeyama on each and on the final inliers) so that a
// photo with a bad fix does not bend the survey, with the residuals reported.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/geo/similarity.h"

namespace aerial_lift {

struct GpsAlignmentOptions {
  double inlier_threshold_m = 10.0;  // a camera centre within this of its GPS position (after the fit) is an inlier
  int iterations = 2000;
  std::uint64_t seed = 1;
};

struct GpsAlignment {
  Similarity3 model_to_enu;
  std::vector<bool> inlier;      // per pair
  std::vector<double> residual_m;  // per pair: |s R c + t - gps|
  double median_residual_m = 0.0;
  double rms_horizontal_m = 0.0, rms_vertical_m = 0.0;  // over the inliers
};

// `model` and `enu` hold the camera centres and their GPS positions, pair by pair. Error when fewer
// than three pairs are given, when the GPS positions lie (nearly) on one line (the rotation about it
// would be unknown) or when no three pairs agree.
GpsAlignment alignToGps(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector3d>& enu,
                        const GpsAlignmentOptions& options = {});

}  // namespace aerial_lift
