#pragma once
// Closest-hit and occlusion queries against a triangle mesh with Embree 3 (Debian's libembree).
// Thread-safe: many threads may trace at once. Directions need not be unit length: distances are
// in units of the direction's length (a camera ray (x, y, 1) rotated to the world gives the
// camera-frame depth directly).

#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "aerial_lift/synth/city_mesh.h"

typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;

namespace aerial_lift {

struct RayHit {
  bool hit = false;
  double distance = 0.0;           // ray parameter t of the hit
  std::uint32_t triangle = 0;      // index into the mesh
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit geometric normal (either side)
};

class RayTracer {
 public:
  explicit RayTracer(TriangleMesh mesh);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  RayHit intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near = 0.0,
                   double t_far = std::numeric_limits<double>::infinity()) const;
  bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near = 0.0,
                double t_far = std::numeric_limits<double>::infinity()) const;

  const TriangleMesh& mesh() const { return mesh_; }
  const TriangleTag& tag(std::uint32_t triangle) const { return mesh_.tags[triangle]; }

 private:
  TriangleMesh mesh_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace aerial_lift
