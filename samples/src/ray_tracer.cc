#include "aerial_lift/synth/ray_tracer.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <string>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

float farValue(double t_far) {
  return t_far >= static_cast<double>(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::infinity()
                                                                         : static_cast<float>(t_far);
}

void fillRay(RTCRay& ray, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near,
             double t_far) {
  ray.org_x = static_cast<float>(origin.x());
  ray.org_y = static_cast<float>(origin.y());
  ray.org_z = static_cast<float>(origin.z());
  ray.dir_x = static_cast<float>(direction.x());
  ray.dir_y = static_cast<float>(direction.y());
  ray.dir_z = static_cast<float>(direction.z());
  ray.tnear = static_cast<float>(t_near);
  ray.tfar = farValue(t_far);
  ray.time = 0.0f;
  ray.mask = ~0u;
  ray.id = 0;
  ray.flags = 0;
}

}  // namespace

RayTracer::RayTracer(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("Embree: cannot create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh_.vertices.size()));
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh_.triangles.size()));
  if (!vertices || !indices) {
    rtcReleaseGeometry(geometry);
    rtcReleaseDevice(device_);
    throw Error("Embree: out of memory for " + std::to_string(mesh_.triangles.size()) + " triangles");
  }
  for (std::size_t k = 0; k < mesh_.vertices.size(); ++k)
    std::memcpy(vertices + 3 * k, mesh_.vertices[k].data(), 3 * sizeof(float));
  for (std::size_t k = 0; k < mesh_.triangles.size(); ++k)
    std::memcpy(indices + 3 * k, mesh_.triangles[k].data(), 3 * sizeof(std::uint32_t));
  rtcCommitGeometry(geometry);
  scene_ = rtcNewScene(device_);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  const RTCError error = rtcGetDeviceError(device_);
  if (error != RTC_ERROR_NONE) {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw Error("Embree: building the scene failed (error " + std::to_string(static_cast<int>(error)) + ")");
  }
}

RayTracer::~RayTracer() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

RayHit RayTracer::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near,
                            double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  fillRay(query.ray, origin, direction, t_near, t_far);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.primID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &query);
  RayHit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.distance = query.ray.tfar;
  hit.triangle = query.hit.primID;
  const Eigen::Vector3d normal(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z);
  hit.normal = normal.normalized();
  return hit;
}

bool RayTracer::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near,
                         double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  fillRay(ray, origin, direction, t_near, t_far);
  rtcOccluded1(scene_, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace aerial_lift
