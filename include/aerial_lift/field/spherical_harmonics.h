#pragma once
// Real spherical harmonics of a unit direction up to degree 4 (16 values), the view-direction
// encoding of the colour network (as instant-ngp / tiny-cuda-nn's "SphericalHarmonics").

namespace aerial_lift {

constexpr int kShValues = 16;

// direction: unit vector (x, y, z); out: 16 values.
void sphericalHarmonicsDegree4(const float* direction, float* out);

}  // namespace aerial_lift
