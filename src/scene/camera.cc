#include "aerial_lift/scene/camera.h"

#include <array>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace aerial_lift {
namespace {

struct ModelEntry {
  CameraModel model;
  const char* name;
  int params;
};

constexpr std::array<ModelEntry, 5> kModels{{{CameraModel::SimplePinhole, "SIMPLE_PINHOLE", 3},
                                             {CameraModel::Pinhole, "PINHOLE", 4},
                                             {CameraModel::SimpleRadial, "SIMPLE_RADIAL", 4},
                                             {CameraModel::Radial, "RADIAL", 5},
                                             {CameraModel::OpenCV, "OPENCV", 8}}};

bool hasSingleFocal(CameraModel model) {
  return model == CameraModel::SimplePinhole || model == CameraModel::SimpleRadial ||
         model == CameraModel::Radial;
}

}  // namespace

std::string cameraModelName(CameraModel model) {
  for (const auto& e : kModels)
    if (e.model == model) return e.name;
  return "UNKNOWN";
}

std::optional<CameraModel> cameraModelFromName(const std::string& name) {
  for (const auto& e : kModels)
    if (name == e.name) return e.model;
  return std::nullopt;
}

std::optional<CameraModel> cameraModelFromId(int id) {
  for (const auto& e : kModels)
    if (static_cast<int>(e.model) == id) return e.model;
  return std::nullopt;
}

int cameraModelParamCount(CameraModel model) {
  for (const auto& e : kModels)
    if (e.model == model) return e.params;
  return 0;
}

bool isKnownColmapModelName(const std::string& name) {
  static const std::array<const char*, 11> kOthers{
      "OPENCV_FISHEYE", "FULL_OPENCV", "FOV",          "SIMPLE_RADIAL_FISHEYE",
      "RADIAL_FISHEYE", "THIN_PRISM_FISHEYE", "RAD_TAN_THIN_PRISM_FISHEYE", "SIMPLE_DIVISION",
      "DIVISION", "SIMPLE_FISHEYE", "FISHEYE"};
  if (cameraModelFromName(name)) return true;
  for (const char* other : kOthers)
    if (name == other) return true;
  return false;
}

double Camera::fx() const { return params.at(0); }
double Camera::fy() const { return hasSingleFocal(model) ? params.at(0) : params.at(1); }
double Camera::cx() const { return hasSingleFocal(model) ? params.at(1) : params.at(2); }
double Camera::cy() const { return hasSingleFocal(model) ? params.at(2) : params.at(3); }

Eigen::Vector4d Camera::distortion() const {
  switch (model) {
    case CameraModel::SimpleRadial:
      return {params.at(3), 0, 0, 0};
    case CameraModel::Radial:
      return {params.at(3), params.at(4), 0, 0};
    case CameraModel::OpenCV:
      return {params.at(4), params.at(5), params.at(6), params.at(7)};
    default:
      return Eigen::Vector4d::Zero();
  }
}

bool Camera::hasDistortion() const { return !distortion().isZero(0.0); }

// Distortion is OpenCV's model (k1, k2, p1, p2), which contains COLMAP's SIMPLE_RADIAL, RADIAL and
// OPENCV models exactly; undistortion uses OpenCV's iterative solver run to convergence.
std::vector<Eigen::Vector2d> Camera::pixelsToNormalized(const std::vector<Eigen::Vector2d>& pixels) const {
  std::vector<cv::Point2d> in(pixels.size()), out;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    in[i] = {(pixels[i].x() - cx()) / fx(), (pixels[i].y() - cy()) / fy()};
  std::vector<Eigen::Vector2d> result(pixels.size());
  if (!hasDistortion() || pixels.empty()) {
    for (std::size_t i = 0; i < in.size(); ++i) result[i] = {in[i].x, in[i].y};
    return result;
  }
  const Eigen::Vector4d d = distortion();
  const cv::Vec4d coefficients(d[0], d[1], d[2], d[3]);
  cv::undistortPoints(in, out, cv::Matx33d::eye(), coefficients, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (std::size_t i = 0; i < out.size(); ++i) result[i] = {out[i].x, out[i].y};
  return result;
}

Eigen::Vector2d Camera::pixelToNormalized(const Eigen::Vector2d& pixel) const {
  return pixelsToNormalized({pixel}).front();
}

Eigen::Vector2d Camera::normalizedToPixel(const Eigen::Vector2d& normalized) const {
  const Eigen::Vector4d d = distortion();
  const double u = normalized.x(), v = normalized.y();
  const double r2 = u * u + v * v;
  const double radial = d[0] * r2 + d[1] * r2 * r2;
  const double du = u * radial + 2 * d[2] * u * v + d[3] * (r2 + 2 * u * u);
  const double dv = v * radial + 2 * d[3] * u * v + d[2] * (r2 + 2 * v * v);
  return {fx() * (u + du) + cx(), fy() * (v + dv) + cy()};
}

std::string Camera::validationError() const {
  const int expected = cameraModelParamCount(model);
  if (static_cast<int>(params.size()) != expected)
    return "camera " + std::to_string(id) + " (" + cameraModelName(model) + ") has " +
           std::to_string(params.size()) + " parameters, expected " + std::to_string(expected);
  for (double p : params)
    if (!std::isfinite(p)) return "camera " + std::to_string(id) + " has a non-finite parameter";
  if (width <= 0 || height <= 0)
    return "camera " + std::to_string(id) + " has size " + std::to_string(width) + "x" +
           std::to_string(height);
  if (fx() <= 0 || fy() <= 0) return "camera " + std::to_string(id) + " has a non-positive focal length";
  return "";
}

Camera Camera::pinhole(std::uint32_t id, int width, int height, double fx, double fy, double cx,
                       double cy) {
  Camera camera;
  camera.id = id;
  camera.model = CameraModel::Pinhole;
  camera.width = width;
  camera.height = height;
  camera.params = {fx, fy, cx, cy};
  return camera;
}

}  // namespace aerial_lift
