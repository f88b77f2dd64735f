#include "aerial_lift/fusion/view_projection.h"

#include <cmath>

#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift {

Eigen::Vector3d backProject(const DepthView& view, int pixel) {
  const Eigen::Vector3f& d = view.rays->direction(pixel);
  const float z = view.depth(pixel / view.depth.cols, pixel % view.depth.cols);
  return view.view->center + view.view->rotation.transpose() * (d.cast<double>() * (z / d.z()));
}

bool project(const View& view, const Eigen::Vector3d& enu, Projection& out) {
  const Eigen::Vector3d c = view.toCamera(enu);
  if (c.z() <= 1e-6) return false;
  const Eigen::Vector2d pixel = view.camera->normalizedToPixel(c.head<2>() / c.z());
  if (!(pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < view.width() && pixel.y() < view.height())) return false;
  out.column = static_cast<int>(pixel.x());
  out.row = static_cast<int>(pixel.y());
  out.z = c.z();
  return true;
}

bool projectVisible(const DepthView& view, const Eigen::Vector3d& enu, Projection& out, double absolute,
                    double relative) {
  if (!project(*view.view, enu, out)) return false;
  const float depth = view.depth(out.row, out.column);
  return depth > 0 && std::abs(depth - out.z) <= std::max(absolute, relative * out.z);
}

}  // namespace aerial_lift
