#pragma once
// Counter-based random numbers for the synthetic scenes: every draw is a pure function of a key
// hashed from (seed, stream, view, object, ...), so results never depend on the thread count or on
// the order in which work items run.

#include <cstdint>
#include <initializer_list>
#include <string>

namespace aerial_lift {

// Independent streams of one seed (a key's first part after the seed).
enum class RandomStream : std::uint64_t {
  City = 1,
  Texture,
  ModelFrame,
  Sampling,
  DepthNoise,
  SemanticNoise,
  SamMasks,
  SparsePoints,
  DenseCloud,
};

// SplitMix64's finaliser: a bijective avalanche of 64 bits.
std::uint64_t mixBits(std::uint64_t x);
// One key from several parts (order matters).
std::uint64_t hashKey(std::initializer_list<std::uint64_t> parts);
std::uint64_t hashKey(std::uint64_t seed, RandomStream stream, std::initializer_list<std::uint64_t> parts);
// FNV-1a of the bytes, then mixed.
std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t basis = 0);
std::uint64_t hashString(const std::string& text);

// A uniform double in [0, 1) from the top 53 bits of a hash.
inline double unitInterval(std::uint64_t hash) { return static_cast<double>(hash >> 11) * 0x1.0p-53; }

// A SplitMix64 sequence started from a key; cheap to create per object or per pixel.
class KeyedRandom {
 public:
  explicit KeyedRandom(std::uint64_t key) : state_(mixBits(key)) {}

  std::uint64_t next();
  double uniform() { return unitInterval(next()); }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // An integer in [low, high] (inclusive).
  int uniformInt(int low, int high);
  bool bernoulli(double probability) { return uniform() < probability; }
  // Standard normal (Box–Muller).
  double normal();

 private:
  std::uint64_t state_;
};

}  // namespace aerial_lift
