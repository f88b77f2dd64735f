#pragma once
// Per-point features of a cloud for a supervised point classifier (the paper's 3-D baseline, in
// RandLA-Net's place): height above a ground model (ground_model.h); at several scales, the
// eigenvalue features of the point's neighbourhood (Weinmann et al. 2015: linearity, planarity,
// scattering, omnivariance, eigenentropy, change of curvature, verticality) with its spread, height
// range and radius, the neighbourhoods taken as the k nearest cells of a voxel grid per scale
// (Hackel et al. 2016's multi-scale pyramid, so that a scale costs the same in sparse and dense
// parts); and the colour, where the cloud has one. Nothing here depends on photos: LiDAR and MVS
// clouds alike.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "aerial_lift/classify/ground_model.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

struct PointFeatureOptions {
  std::vector<double> voxel_sizes_m = {0.5, 1.0, 2.0, 4.0};  // one neighbourhood scale each
  int neighbours = 16;                                        // voxel cells per neighbourhood
  bool colour = true;                                         // colour features (the cloud must have colours)
  GroundModelOptions ground;
};

// Names of the feature columns, in order.
std::vector<std::string> pointFeatureNames(const PointFeatureOptions& options);

class PointFeatureExtractor {
 public:
  // Builds the ground model and one voxel grid with its k-d tree per scale over `points`, which must
  // outlive the extractor. Error for no points, a scale or neighbour count out of range, or colour
  // features asked of a cloud without colours.
  PointFeatureExtractor(const PointChunk& points, const PointFeatureOptions& options);
  ~PointFeatureExtractor();
  PointFeatureExtractor(const PointFeatureExtractor&) = delete;
  PointFeatureExtractor& operator=(const PointFeatureExtractor&) = delete;

  std::size_t featureCount() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  const GroundModel& ground() const { return ground_; }
  // Features of the points `indices` (one CV_32F row each), on every thread.
  cv::Mat1f features(const std::vector<std::size_t>& indices) const;
  // Features of the points [begin, end).
  cv::Mat1f features(std::size_t begin, std::size_t end) const;

 private:
  struct Scale;
  void computeRow(std::size_t point, float* row) const;

  const PointChunk& points_;
  PointFeatureOptions options_;
  std::vector<std::string> names_;
  GroundModel ground_;
  std::vector<std::unique_ptr<Scale>> scales_;
};

}  // namespace aerial_lift
