#pragma once
// Nadir views over flat ground (z = 0) for the fusion tests: a 40x30 pinhole looking down from a
// given height, with its exact depth map.

#include <deque>

#include "aerial_lift/field/training_pixels.h"
#include "aerial_lift/fusion/view_projection.h"
#include "aerial_lift/scene/scene.h"

namespace aerial_lift::testing {

class FlatViews {
 public:
  // A nadir view centred over (x, y) at `height` metres; returns its DepthView.
  DepthView add(double x, double y, double height) {
    cameras_.push_back(Camera::pinhole(static_cast<std::uint32_t>(cameras_.size() + 1), 40, 30, 30, 30, 20, 15));
    View view;
    view.index = views_.size();
    view.name = "v" + std::to_string(views_.size()) + ".png";
    view.stem = "v" + std::to_string(views_.size());
    view.camera = &cameras_.back();
    view.rotation << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    view.center = {x, y, height};
    views_.push_back(view);
    rays_.emplace_back(cameras_.back());
    return {&views_.back(), &rays_.back(), cv::Mat1f(30, 40, static_cast<float>(height))};
  }

 private:
  std::deque<Camera> cameras_;
  std::deque<View> views_;
  std::deque<CameraRays> rays_;
};

}  // namespace aerial_lift::testing
