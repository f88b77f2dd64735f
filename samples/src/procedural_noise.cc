// Hand-written: a few lines of hash-seeded value noise. Debian's libnoise is not a dependency of
// the project and its generators cannot be keyed per object the way the scenes need.
#include "aerial_lift/synth/procedural_noise.h"

#include <cmath>

#include "aerial_lift/synth/hash_random.h"

namespace aerial_lift {
namespace {

inline float lattice(std::uint64_t seed, std::int64_t i, std::int64_t j, std::int64_t k) {
  const std::uint64_t h = mixBits(seed ^ mixBits(static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ull ^
                                                 static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4full ^
                                                 static_cast<std::uint64_t>(k) * 0x165667b19e3779f9ull));
  return static_cast<float>(unitInterval(h) * 2.0 - 1.0);
}

inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

inline float mix(float a, float b, double t) { return static_cast<float>(a + (b - a) * t); }

}  // namespace

float valueNoise2(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double u = fade(x - fx), v = fade(y - fy);
  const float a = mix(lattice(seed, i, j, 0), lattice(seed, i + 1, j, 0), u);
  const float b = mix(lattice(seed, i, j + 1, 0), lattice(seed, i + 1, j + 1, 0), u);
  return mix(a, b, v);
}

float valueNoise3(std::uint64_t seed, double x, double y, double z) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy),
             k = static_cast<std::int64_t>(fz);
  const double u = fade(x - fx), v = fade(y - fy), w = fade(z - fz);
  float layer[2];
  for (int dz = 0; dz < 2; ++dz) {
    const float a = mix(lattice(seed, i, j, k + dz), lattice(seed, i + 1, j, k + dz), u);
    const float b = mix(lattice(seed, i, j + 1, k + dz), lattice(seed, i + 1, j + 1, k + dz), u);
    layer[dz] = mix(a, b, v);
  }
  return mix(layer[0], layer[1], w);
}

float fractalNoise2(std::uint64_t seed, double x, double y, double frequency, int octaves) {
  double sum = 0.0, norm = 0.0, amplitude = 1.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * valueNoise2(seed + static_cast<std::uint64_t>(o), x * frequency, y * frequency);
    norm += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return static_cast<float>(sum / norm);
}

float fractalNoise3(std::uint64_t seed, double x, double y, double z, double frequency, int octaves) {
  double sum = 0.0, norm = 0.0, amplitude = 1.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * valueNoise3(seed + static_cast<std::uint64_t>(o), x * frequency, y * frequency,
                                   z * frequency);
    norm += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return static_cast<float>(sum / norm);
}

}  // namespace aerial_lift
