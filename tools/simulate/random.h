#ifndef SCANFORGE_TOOLS_SIMULATE_RANDOM_H_
#define SCANFORGE_TOOLS_SIMULATE_RANDOM_H_

#include <cstddef>
#include <cstdint>

namespace scanforge::simulate {

// An independent seed for one random stream (a generator, a scan, a block of rays) derived from
// the survey seed, by SplitMix64. Separate streams keep results stable where they should be:
// more clutter does not move the racks, and a block's noise does not depend on which thread
// computed it.
uint64_t StreamSeed(uint64_t seed, uint64_t stream);

// xoshiro256** with its own uniform and normal variates. The simulator does not use <random>'s
// distributions: their output is implementation-defined, so the same seed would give another
// warehouse with another standard library, and std::normal_distribution made up half the cost
// of a scan (two variates per point). Normal() is a 128-layer ziggurat (Marsaglia & Tsang),
// exact and a few nanoseconds a variate.
class Random {
 public:
  explicit Random(uint64_t seed);

  uint64_t Next();
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  bool Chance(double p) { return Uniform() < p; }
  size_t Index(size_t n) {  // [0, n)
    return static_cast<size_t>((static_cast<unsigned __int128>(Next()) * n) >> 64);
  }
  double Normal();  // standard normal

 private:
  uint64_t s_[4];
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_RANDOM_H_
