#pragma once
// Volume rendering of one ray (Max's quadrature, as NeRF): alpha_i = 1 - exp(-sigma_i delta_i),
// w_i = T_i alpha_i, colour = sum w_i c_i + T_end * background, training depth =
// sum w_i t_i + T_end * t_far; with early termination once transmittance drops below 1e-4. The
// backward pass gives d(loss)/d(sigma_i) and d(loss)/d(c_i) in closed form.

#include <Eigen/Core>
#include <cstddef>

namespace aerial_lift {

constexpr float kTerminationTransmittance = 1e-4f;

// How many leading samples matter before the ray terminates (transmittance < 1e-4).
std::size_t liveSampleCount(std::size_t count, const float* sigma, const float* delta);

struct RenderedRay {
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();
  float depth = 0.0f;    // sum w_i t_i + T_end * t_far (the quantity the depth prior supervises)
  float opacity = 0.0f;  // 1 - T_end
};

// rgb: 3 values per sample.
RenderedRay renderRay(std::size_t count, const float* sigma, const float* rgb, const float* t,
                      const float* delta, const Eigen::Vector3f& background, float t_far);

// Given d(loss)/d(colour) and d(loss)/d(depth) of the ray renderRay() rendered, writes
// d(loss)/d(sigma_i) and d(loss)/d(rgb_i) (3 per sample); returns d(loss)/d(background).
Eigen::Vector3f renderRayBackward(std::size_t count, const float* sigma, const float* rgb, const float* t,
                                  const float* delta, const RenderedRay& rendered, const Eigen::Vector3f& d_rgb,
                                  float d_depth, float* d_sigma, float* d_sample_rgb);

}  // namespace aerial_lift
