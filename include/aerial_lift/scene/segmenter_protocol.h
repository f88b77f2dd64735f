#pragma once
// The segmenter command protocol (DESIGN.md §4): aerial_lift writes the images to segment into a
// folder IN with cameras.json, runs the user's command with {in} and {out} replaced, and reads back
// OUT/<stem>.png class-id maps. This header holds the cameras.json side shared by both ends.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

// One image to segment: a pinhole camera (no distortion) with its world-to-camera pose in the
// model frame (x_cam = R x_model + t).
struct SegmenterCamera {
  std::string name;  // image file name inside IN, e.g. "far_0001.png"; labels come back as <stem>.png
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

// cameras.json: {"images": [{"name", "width", "height", "fx", "fy", "cx", "cy", "R": [[3x3]], "t": [3]}]}
void writeSegmenterCameras(const std::filesystem::path& path, const std::vector<SegmenterCamera>& cameras);
std::vector<SegmenterCamera> readSegmenterCameras(const std::filesystem::path& path);

}  // namespace aerial_lift
