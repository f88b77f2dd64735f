#pragma once
// Moving between views through depth: a pixel and its depth give an ENU point; an ENU point
// projects into a view (lens distortion included) and is visible there when the view's own depth
// at that pixel agrees with the point's (the occlusion test of label fusion and grouping).

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace aerial_lift {

struct View;
class CameraRays;

// A view with its rendered depth (camera-frame z in metres, 0 = nothing) and ray table.
struct DepthView {
  const View* view = nullptr;
  const CameraRays* rays = nullptr;
  cv::Mat1f depth;
};

Eigen::Vector3d backProject(const DepthView& view, int pixel);

struct Projection {
  int column = 0, row = 0;
  double z = 0.0;  // camera-frame depth of the point
};

// Projects into the view; false when behind it or outside the image.
bool project(const View& view, const Eigen::Vector3d& enu, Projection& out);
// Projected and not hidden: |depth - z| <= max(absolute, relative * z).
bool projectVisible(const DepthView& view, const Eigen::Vector3d& enu, Projection& out, double absolute = 1.0,
                    double relative = 0.02);

}  // namespace aerial_lift
