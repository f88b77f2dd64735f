#pragma once
// The drone survey of a synthetic scene: a five-camera rig (nadir SIMPLE_RADIAL camera and four
// PINHOLE obliques tilted forward, backward, left and right) flown on a serpentine lawn-mower
// grid at the preset's altitude and overlaps, with small position and attitude jitter.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/scene/camera.h"
#include "aerial_lift/synth/preset.h"
#include "aerial_lift/synth/renderer.h"

namespace aerial_lift {

inline constexpr int kRigCameras = 5;
// Rig camera names, also the image name prefixes: nadir, forward, backward, left, right.
const char* rigCameraName(int rig_camera);

struct SurveyImage {
  std::string name;   // "<rig camera>_<station, 4 digits>.png", e.g. "nadir_0003.png"
  int rig_camera = 0; // 0 nadir, 1 forward, 2 backward, 3 left, 4 right
  int station = 0;    // 0-based capture station
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // ENU -> camera
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // ENU
};

struct Survey {
  std::vector<Camera> cameras;      // COLMAP cameras; cameras[k] has id k + 1 (rig camera k)
  std::vector<SurveyImage> images;  // in capture order (station-major)

  TraceCamera traceCamera(const SurveyImage& image) const;
};

Survey planSurvey(const SynthPreset& preset, std::uint64_t seed);

// Camera rotation (ENU -> camera) looking along the unit vector `view` with the image x axis
// horizontal (to the right of the view) — for views that are not vertical.
Eigen::Matrix3d lookRotation(const Eigen::Vector3d& view, const Eigen::Vector3d& image_right);

}  // namespace aerial_lift
