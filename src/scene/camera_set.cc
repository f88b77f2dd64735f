#include "aerial_lift/scene/camera_set.h"

#include <filesystem>

namespace aerial_lift {

void setViewPose(View& view, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                 const Similarity3& model_to_enu) {
  // x_cam = R x_model + t with x_model = R_s^T (x_enu - t_s) / s; in metres the camera frame is
  // scaled by s, which leaves its rotation R R_s^T and moves its centre to S(-R^T t).
  view.rotation = rotation * model_to_enu.rotation.transpose();
  view.center = model_to_enu.apply(-(rotation.transpose() * translation));
}

void modelPose(const View& view, const Similarity3& model_to_enu, Eigen::Matrix3d& rotation,
               Eigen::Vector3d& translation) {
  rotation = view.rotation * model_to_enu.rotation;
  const Eigen::Vector3d centre = model_to_enu.inverse().apply(view.center);
  translation = -(rotation * centre);
}

CameraSet::CameraSet(const std::vector<SegmenterCamera>& cameras, const Similarity3& model_to_enu) {
  for (const SegmenterCamera& c : cameras) {
    cameras_.push_back(Camera::pinhole(static_cast<std::uint32_t>(1000000 + cameras_.size()), c.width, c.height,
                                       c.fx, c.fy, c.cx, c.cy));
    View view;
    view.index = views_.size();
    view.name = c.name;
    view.stem = std::filesystem::path(c.name).replace_extension("").string();
    view.camera = &cameras_.back();
    setViewPose(view, c.rotation, c.translation, model_to_enu);
    views_.push_back(view);
  }
}

}  // namespace aerial_lift
