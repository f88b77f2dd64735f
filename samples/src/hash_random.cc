// Hand-written: the synthetic scenes need keyed (stateless) random draws so that output is
// bit-identical whatever the thread count; std:: engines are sequential and their distributions
// are implementation-defined, so neither gives reproducible files across standard libraries.
#include "aerial_lift/synth/hash_random.h"

#include <cmath>

namespace aerial_lift {

std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t hashKey(std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = 0x84222325cbf29ce4ull;
  for (std::uint64_t part : parts) h = mixBits(h ^ mixBits(part));
  return h;
}

std::uint64_t hashKey(std::uint64_t seed, RandomStream stream, std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = hashKey({seed, static_cast<std::uint64_t>(stream)});
  for (std::uint64_t part : parts) h = mixBits(h ^ mixBits(part));
  return h;
}

std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t basis) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t h = 0xcbf29ce484222325ull ^ basis;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 0x100000001b3ull;
  }
  return mixBits(h);
}

std::uint64_t hashString(const std::string& text) { return hashBytes(text.data(), text.size()); }

std::uint64_t KeyedRandom::next() {
  state_ += 0x9e3779b97f4a7c15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

int KeyedRandom::uniformInt(int low, int high) {
  if (high <= low) return low;
  const std::uint64_t span = static_cast<std::uint64_t>(high - low) + 1;
  return low + static_cast<int>(next() % span);
}

double KeyedRandom::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace aerial_lift
