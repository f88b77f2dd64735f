#pragma once
// Moving between views through depth: a pixel and its depth give an ENU point; an ENU point
// projects into a view (lens distortion included) and is visible there when the view's own depth
// at that pixel agrees with the point's (the occlusion test of label fusion and grouping); views
// overlap when their depth covers the same ground.

#include <Eigen/Core>
#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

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

// Views that overlap `views[v]`: the ground footprints (XY extent of the depth points) overlap by
// more than a fifth of the smaller one; at most max_neighbours, most overlapping first.
std::vector<std::vector<std::size_t>> overlappingViews(const std::vector<DepthView>& views, int max_neighbours);

}  // namespace aerial_lift
