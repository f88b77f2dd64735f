#pragma once
// A COLMAP camera (intrinsics and lens distortion) and the mapping between pixels and normalised
// image-plane coordinates. Pixel coordinates follow COLMAP: (0,0) is the top-left corner of the
// top-left pixel, so pixel (col,row) has its centre at (col+0.5, row+0.5).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

// The COLMAP camera models we support, with COLMAP's numeric ids.
enum class CameraModel {
  SimplePinhole = 0,  // f, cx, cy
  Pinhole = 1,        // fx, fy, cx, cy
  SimpleRadial = 2,   // f, cx, cy, k
  Radial = 3,         // f, cx, cy, k1, k2
  OpenCV = 4,         // fx, fy, cx, cy, k1, k2, p1, p2
};

std::string cameraModelName(CameraModel model);
std::optional<CameraModel> cameraModelFromName(const std::string& name);
std::optional<CameraModel> cameraModelFromId(int id);
// Number of parameters COLMAP stores for the model.
int cameraModelParamCount(CameraModel model);
// COLMAP's model names that exist but that aerial_lift does not support (for a clear error).
bool isKnownColmapModelName(const std::string& name);

struct Camera {
  std::uint32_t id = 0;
  CameraModel model = CameraModel::Pinhole;
  int width = 0;
  int height = 0;
  std::vector<double> params;

  double fx() const;
  double fy() const;
  double cx() const;
  double cy() const;
  // Radial k1, k2 and tangential p1, p2 (zero where the model has none).
  Eigen::Vector4d distortion() const;
  bool hasDistortion() const;

  // Normalised (undistorted) image-plane coordinates of a pixel position.
  Eigen::Vector2d pixelToNormalized(const Eigen::Vector2d& pixel) const;
  // The same for many pixels at once (one OpenCV call: use it for per-pixel ray tables).
  std::vector<Eigen::Vector2d> pixelsToNormalized(const std::vector<Eigen::Vector2d>& pixels) const;
  // Pixel position of normalised image-plane coordinates (distortion applied).
  Eigen::Vector2d normalizedToPixel(const Eigen::Vector2d& normalized) const;

  // Problem with the parameters (wrong count, non-finite, non-positive focal or size), or "".
  std::string validationError() const;

  static Camera pinhole(std::uint32_t id, int width, int height, double fx, double fy, double cx,
                        double cy);
};

}  // namespace aerial_lift
