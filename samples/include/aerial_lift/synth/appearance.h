#pragma once
// How the synthetic city looks: procedural albedo per surface (asphalt with lane marks and
// zebra crossings, paving tiles, grass, roof gravel with parapets, tiles, facades with windows,
// foliage, car paint) in world coordinates, and view-independent Lambertian shading by a sun
// (with shadow rays, traced by the caller) and a hemispherical sky. No per-image noise or
// exposure changes: a surface point has the same colour in every view.

#include <cstdint>

#include <Eigen/Core>

#include "aerial_lift/synth/city.h"

namespace aerial_lift {

struct SurfacePoint {
  SurfaceKind surface = SurfaceKind::None;  // ground zones resolved (never Ground)
  std::uint16_t building_id = 0;
  std::uint32_t part = 0;                   // tree id / car id / rooftop structure index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, facing the viewer
  GroundPoint ground;                       // for ground zones
};

// Linear RGB reflectance in [0, 1].
Eigen::Vector3f surfaceAlbedo(const City& city, const SurfacePoint& point);

// Linear radiance of a Lambertian point lit by the sun (when `sunlit`) and the sky.
Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& normal,
                           const Eigen::Vector3d& sun_direction, bool sunlit);
// Radiance of rays that escape the city.
Eigen::Vector3f skyRadiance();
// Linear [0, 1] to an 8-bit sRGB value.
std::uint8_t toSrgb8(float linear);

}  // namespace aerial_lift
