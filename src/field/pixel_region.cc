#include "aerial_lift/field/pixel_region.h"

#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/sparse_depth.h"

namespace aerial_lift {

cv::Mat1b pixelsInRegion(const View& view, const CameraRays& rays, const cv::Mat1f& depth_z, const SceneBox& region) {
  cv::Mat1b inside(view.height(), view.width(), std::uint8_t{0});
  const Eigen::Matrix3d to_enu = view.rotation.transpose();
  const Eigen::AlignedBox3d box(region.min, region.max);
  for (int r = 0; r < view.height(); ++r)
    for (int c = 0; c < view.width(); ++c) {
      const Eigen::Vector3f& d = rays.direction(r * view.width() + c);
      const Eigen::Vector3d direction = to_enu * d.cast<double>();
      const float z = depth_z.empty() ? 0.0f : depth_z(r, c);
      double t_near, t_far;
      if (z > 0) inside(r, c) = box.contains(view.center + (z / d.z()) * direction);
      else inside(r, c) = region.clip(view.center, direction, t_near, t_far);
    }
  return inside;
}

cv::Mat1b pixelsInRegion(const Scene& scene, const View& view, const SceneBox& region) {
  cv::Mat1f depth = scene.loadDepth(view);
  if (depth.empty()) depth = sparseDepthGuide(sparseDepthSamples(scene, view), view.width(), view.height());
  return pixelsInRegion(view, CameraRays(*view.camera), depth, region);
}

}  // namespace aerial_lift
