#include "aerial_lift/fusion/view_projection.h"

#include <Eigen/Geometry>
#include <algorithm>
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

std::vector<std::vector<std::size_t>> overlappingViews(const std::vector<DepthView>& views, int max_neighbours) {
  std::vector<Eigen::AlignedBox2d> footprints(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const cv::Mat1f& depth = views[v].depth;
    for (int r = 0; r < depth.rows; r += 8)
      for (int c = 0; c < depth.cols; c += 8)
        if (depth(r, c) > 0) footprints[v].extend(backProject(views[v], r * depth.cols + c).head<2>());
  }
  std::vector<std::vector<std::size_t>> neighbours(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::vector<std::pair<double, std::size_t>> scored;
    for (std::size_t u = 0; u < views.size(); ++u) {
      if (u == v || footprints[u].isEmpty() || footprints[v].isEmpty()) continue;
      const Eigen::AlignedBox2d overlap = footprints[u].intersection(footprints[v]);
      if (overlap.isEmpty()) continue;
      const double ratio = overlap.volume() / std::min(footprints[u].volume(), footprints[v].volume());
      if (ratio > 0.2) scored.emplace_back(ratio, u);
    }
    std::sort(scored.rbegin(), scored.rend());
    for (std::size_t k = 0; k < scored.size() && static_cast<int>(k) < max_neighbours; ++k)
      neighbours[v].push_back(scored[k].second);
  }
  return neighbours;
}

}  // namespace aerial_lift
