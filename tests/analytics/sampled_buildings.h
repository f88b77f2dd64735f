#pragma once
// Hand-made labelled point sets with known answers for the analytics tests: prismatic buildings
// sampled on their roofs and walls the way a dense MVS cloud samples them (jittered grid, normals,
// optional noise and outliers still labelled as the building), and ground around them.

#include <cstdint>
#include <functional>
#include <random>

#include <Eigen/Core>

#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift::testing {

struct SamplingOptions {
  double spacing = 0.6;           // metres between samples
  double noise_m = 0.0;           // Gaussian σ added to every coordinate
  double normal_noise = 0.0;      // Gaussian σ added to every normal component before normalising
  double outlier_fraction = 0.0;  // extra building points displaced 1–8 m in a random direction
  std::uint32_t seed = 1;
};

// Roof height above a point of the footprint.
using RoofFunction = std::function<double(const Eigen::Vector2d&)>;

class SampledScene {
 public:
  explicit SampledScene(const SamplingOptions& options = {});

  // Roof (jittered grid over the footprint) and walls (every ring, from ground_z up to the roof);
  // the footprint is oriented first. Class 1 (building), building id `id`.
  void addBuilding(std::uint32_t id, Polygon footprint, double ground_z, const RoofFunction& roof);
  // Class 2 (ground) points on a jittered grid over the box at height z, except inside buildings.
  void addGround(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double z);

  const PointChunk& points() const { return points_; }

 private:
  void add(const Eigen::Vector3d& position, Eigen::Vector3d normal, std::uint8_t class_id, std::uint32_t id);
  double jitter();

  SamplingOptions options_;
  std::mt19937 random_;
  PointChunk points_;
  MultiPolygon buildings_;
};

// Footprints of the tests.
Polygon rectangle(double x0, double y0, double x1, double y1);
// The rectangle turned by `angle` radians about its centre.
Polygon rotatedRectangle(const Eigen::Vector2d& centre, double width, double depth, double angle);
RoofFunction flatRoof(double z);
// Ridge parallel to x through y = ridge_y; eaves at eave_z at y = ridge_y ± half_span.
RoofFunction gableRoof(double ridge_y, double half_span, double eave_z, double ridge_z);
// Hip roof over the rectangle [x0, x1] × [y0, y1] (x1 - x0 >= y1 - y0), all faces at one slope.
RoofFunction hipRoof(double x0, double y0, double x1, double y1, double eave_z, double ridge_z);

}  // namespace aerial_lift::testing
