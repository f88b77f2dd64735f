#pragma once
// Views of cameras that are not the scene's own — the pinhole cameras of the segmenter protocol,
// such as the raised "far" cameras of label fusion — in the scene's ENU frame, so that they render
// and project like scene views.

#include <deque>
#include <vector>

#include "aerial_lift/geo/similarity.h"
#include "aerial_lift/scene/scene.h"
#include "aerial_lift/scene/segmenter_protocol.h"

namespace aerial_lift {

// A view's ENU pose from a model-frame pose (x_cam = R x_model + t) and geo.json's similarity.
void setViewPose(View& view, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                 const Similarity3& model_to_enu);
// The inverse: the model-frame pose of an ENU view.
void modelPose(const View& view, const Similarity3& model_to_enu, Eigen::Matrix3d& rotation,
               Eigen::Vector3d& translation);

class CameraSet {
 public:
  CameraSet(const std::vector<SegmenterCamera>& cameras, const Similarity3& model_to_enu);
  const std::vector<View>& views() const { return views_; }

 private:
  std::deque<Camera> cameras_;  // stable addresses: views point at them
  std::vector<View> views_;
};

}  // namespace aerial_lift
