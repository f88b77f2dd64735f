#include "aerial_lift/field/volume_rendering.h"

#include <cmath>

namespace aerial_lift {

std::size_t liveSampleCount(std::size_t count, const float* sigma, const float* delta) {
  float transmittance = 1.0f;
  for (std::size_t i = 0; i < count; ++i) {
    if (transmittance < kTerminationTransmittance) return i;
    transmittance *= std::exp(-sigma[i] * delta[i]);
  }
  return count;
}

RenderedRay renderRay(std::size_t count, const float* sigma, const float* rgb, const float* t,
                      const float* delta, const Eigen::Vector3f& background, float t_far) {
  RenderedRay out;
  float transmittance = 1.0f;
  for (std::size_t i = 0; i < count; ++i) {
    const float alpha = 1.0f - std::exp(-sigma[i] * delta[i]);
    const float w = transmittance * alpha;
    out.rgb += w * Eigen::Vector3f(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    out.depth += w * t[i];
    transmittance *= 1.0f - alpha;
  }
  out.rgb += transmittance * background;
  out.depth += transmittance * t_far;
  out.opacity = 1.0f - transmittance;
  return out;
}

// With C the rendered colour, dC/dsigma_i = delta_i (T_{i+1} c_i - (C - sum_{j<=i} w_j c_j)),
// where the remainder includes the background term; the same holds for depth with t_i, t_far.
// Returns d(loss)/d(background) = T_end * d_rgb.
Eigen::Vector3f renderRayBackward(std::size_t count, const float* sigma, const float* rgb, const float* t,
                                  const float* delta, const RenderedRay& rendered, const Eigen::Vector3f& d_rgb,
                                  float d_depth, float* d_sigma, float* d_sample_rgb) {
  float transmittance = 1.0f;
  Eigen::Vector3f colour_so_far = Eigen::Vector3f::Zero();
  float depth_so_far = 0.0f;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3f c(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    const float alpha = 1.0f - std::exp(-sigma[i] * delta[i]);
    const float w = transmittance * alpha;
    const float next = transmittance * (1.0f - alpha);
    colour_so_far += w * c;
    depth_so_far += w * t[i];
    const Eigen::Vector3f colour_rest = rendered.rgb - colour_so_far;
    const float depth_rest = rendered.depth - depth_so_far;
    d_sigma[i] = delta[i] * (d_rgb.dot(next * c - colour_rest) + d_depth * (next * t[i] - depth_rest));
    for (int k = 0; k < 3; ++k) d_sample_rgb[3 * i + k] = w * d_rgb[k];
    transmittance = next;
  }
  return transmittance * d_rgb;
}

}  // namespace aerial_lift
