#pragma once
// What a photogrammetry pipeline would hand over for a synthetic scene, simulated from the exact
// geometry: MVS depth maps (true depth + range-proportional Gaussian noise, holes along occlusion
// edges and on textureless areas), a sparse SfM point set (true surface points seen in at least
// two views, observations with sub-pixel noise) and a fused dense cloud (noisy depths kept where
// another view agrees, voxel-thinned, noisy normals, ~1 % outliers) with its true labels.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "aerial_lift/pointcloud/point_chunk.h"
#include "aerial_lift/scene/camera.h"
#include "aerial_lift/synth/renderer.h"

namespace aerial_lift {

// One view as the MVS simulation sees it (ENU metres throughout).
struct MvsView {
  const Camera* camera = nullptr;
  const RayTable* rays = nullptr;  // normalised coordinates of the pixel centres
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // ENU -> camera
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  cv::Mat1f true_depth;  // camera-frame z
  cv::Mat1f mvs_depth;   // simulateMvsDepth's output
  cv::Mat3b image;
  cv::Mat1b classes;
  cv::Mat1w buildings;
  cv::Mat3f normals;
};

struct MvsDepthNoise {
  double relative_sigma = 0.001;  // σ of the depth noise as a fraction of the depth
  double edge_jump = 0.02;        // relative depth step that counts as an occlusion edge
  double min_texture = 0.5;       // mean grey-level gradient (per pixel, 7×7) below which MVS fails
  double dropout = 0.003;         // further isolated missing pixels
};

cv::Mat1f simulateMvsDepth(const cv::Mat1f& true_depth, const cv::Mat3b& image, std::uint64_t key,
                           const MvsDepthNoise& noise = {});

struct SparseObservation {
  int view = 0;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // COLMAP pixel coordinates
};

struct SparsePoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // ENU, on the true surface
  Rgb8 color{0, 0, 0};
  double error = 0.0;  // mean observation noise, pixels
  std::vector<SparseObservation> observations;  // ≥ 2, at most one per view
};

// Up to points_per_view textured pixels per view, lifted with the true depth and kept where at
// least two views see them; observations are true projections + N(0, pixel_sigma²) noise.
std::vector<SparsePoint> simulateSparsePoints(const std::vector<MvsView>& views, int points_per_view,
                                              std::uint64_t seed, double pixel_sigma = 0.3);

struct DensePoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // ENU
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  Rgb8 color{0, 0, 0};
  std::uint8_t semantic_class = 0;  // true class; 0 for outliers
  std::uint32_t building_id = 0;    // true building id; 0 for outliers
};

// Every stride-th pixel of each view's MVS depth, lifted and kept when a neighbouring view's
// depth agrees within 1 % (seen in ≥ 2 views), thinned to one point per voxel (first come, in
// view order), normals perturbed by ~3°, and outlier_fraction outliers scattered 1–8 m off the
// surface. Deterministic whatever the thread count.
std::vector<DensePoint> fuseDenseCloud(const std::vector<MvsView>& views, int stride, double voxel,
                                       std::uint64_t seed, double outlier_fraction = 0.01);

}  // namespace aerial_lift
