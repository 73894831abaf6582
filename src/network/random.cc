#include "network/random.h"

#include <cmath>

namespace gelnet {
namespace {

// GCC and Clang's 128-bit integer, for the 64 x 64 -> 128-bit product.
__extension__ typedef unsigned __int128 Uint128;

inline uint64_t RotateLeft(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

}  // namespace

uint64_t SplitMix64::Next() {
  uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Xoshiro256StarStar::Xoshiro256StarStar(uint64_t seed) {
  SplitMix64 expander(seed);
  for (uint64_t& word : s_) word = expander.Next();
}

uint64_t Xoshiro256StarStar::Next() {
  const uint64_t result = RotateLeft(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = RotateLeft(s_[3], 45);
  return result;
}

double Xoshiro256StarStar::UniformDouble() {
  return static_cast<double>(Next() >> 11) * 0x1.0p-53;
}

double Xoshiro256StarStar::UniformDoubleOpen() {
  return (static_cast<double>(Next() >> 12) + 0.5) * 0x1.0p-52;
}

uint64_t Xoshiro256StarStar::UniformInt(uint64_t bound) {
  // Lemire's multiply-shift with the rejection step that removes the bias.
  Uint128 product = static_cast<Uint128>(Next()) * static_cast<Uint128>(bound);
  uint64_t low = static_cast<uint64_t>(product);
  if (low < bound) {
    const uint64_t threshold = (0 - bound) % bound;
    while (low < threshold) {
      product = static_cast<Uint128>(Next()) * static_cast<Uint128>(bound);
      low = static_cast<uint64_t>(product);
    }
  }
  return static_cast<uint64_t>(product >> 64);
}

double RayleighFromUniform(double uniform, double gamma) {
  return std::sqrt(-std::log1p(-uniform) / gamma);
}

double MaxwellRestLength(Xoshiro256StarStar* rng, double gamma) {
  const double uniform = rng->UniformDoubleOpen();
  double v1 = 0.0, s = 0.0;
  do {
    v1 = 2.0 * rng->UniformDouble() - 1.0;
    const double v2 = 2.0 * rng->UniformDouble() - 1.0;
    s = v1 * v1 + v2 * v2;
  } while (!(s > 0.0 && s < 1.0));
  const double normal_squared = v1 * v1 * (-2.0 * std::log(s) / s);
  return std::sqrt((-std::log1p(-uniform) + 0.5 * normal_squared) / gamma);
}

uint64_t DeriveSeed(uint64_t base, uint64_t a, uint64_t b, uint64_t stream) {
  // Chain SplitMix64 finalisers so every input bit affects every output bit.
  uint64_t h = SplitMix64(base).Next();
  h = SplitMix64(h ^ a).Next();
  h = SplitMix64(h ^ b).Next();
  h = SplitMix64(h ^ stream).Next();
  return h;
}

}  // namespace gelnet
