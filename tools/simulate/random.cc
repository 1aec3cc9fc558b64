#include "tools/simulate/random.h"

#include <array>
#include <cmath>

namespace scanforge::simulate {
namespace {

uint64_t SplitMix64(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// The ziggurat: 128 layers of equal area kArea under exp(-x^2 / 2); layer i spans [0, x[i]]
// between heights f(x[i]) and f(x[i + 1]); layer 0 is the base strip with the tail beyond kR.
constexpr int kLayers = 128;
constexpr double kR = 3.442619855899;
constexpr double kArea = 9.91256303526217e-3;

double Density(double x) { return std::exp(-0.5 * x * x); }

struct Ziggurat {
  Ziggurat() {
    x[0] = kArea / Density(kR);
    x[1] = kR;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2 * std::log(kArea / x[i - 1] + Density(x[i - 1])));
    }
    x[kLayers] = 0;
    for (int i = 0; i <= kLayers; ++i) f[i] = Density(x[i]);
  }
  std::array<double, kLayers + 1> x;
  std::array<double, kLayers + 1> f;
};

const Ziggurat& Tables() {
  static const Ziggurat* const tables = new Ziggurat();
  return *tables;
}

}  // namespace

uint64_t StreamSeed(uint64_t seed, uint64_t stream) {
  uint64_t state = seed ^ SplitMix64(&stream);
  return SplitMix64(&state);
}

Random::Random(uint64_t seed) {
  for (uint64_t& word : s_) word = SplitMix64(&seed);
}

uint64_t Random::Next() {
  const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

double Random::Normal() {
  const Ziggurat& z = Tables();
  while (true) {
    const uint64_t bits = Next();
    const int layer = static_cast<int>(bits & (kLayers - 1));
    const double sign = (bits & kLayers) != 0 ? -1.0 : 1.0;
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    const double x = u * z.x[layer];
    if (x < z.x[layer + 1]) return sign * x;  // inside the layer's inner rectangle
    if (layer == 0) {
      // The tail beyond kR, by Marsaglia's method.
      double a, b;
      do {
        a = -std::log(1 - Uniform()) / kR;
        b = -std::log(1 - Uniform());
      } while (2 * b < a * a);
      return sign * (kR + a);
    }
    // The wedge between the rectangle and the curve.
    if (z.f[layer] + Uniform() * (z.f[layer + 1] - z.f[layer]) < Density(x)) return sign * x;
  }
}

}  // namespace scanforge::simulate
