#pragma once
// Smooth procedural noise in world coordinates for the synthetic textures and label-noise shapes:
// value noise on an integer lattice (values hashed from a seed, quintic interpolation) and its
// multi-octave sum. Band-limited by construction: an octave of frequency f has its energy at
// wavelengths around 1/f, so textures stay learnable at a chosen ground sample distance.

#include <cstdint>

namespace aerial_lift {

// In [-1, 1]; lattice spacing 1.
float valueNoise2(std::uint64_t seed, double x, double y);
float valueNoise3(std::uint64_t seed, double x, double y, double z);

// Sum of `octaves` octaves, frequencies frequency·2^k and amplitudes 0.5^k, normalised to [-1, 1].
float fractalNoise2(std::uint64_t seed, double x, double y, double frequency, int octaves);
float fractalNoise3(std::uint64_t seed, double x, double y, double z, double frequency, int octaves);

}  // namespace aerial_lift
