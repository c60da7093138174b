#pragma once
// The project's one seeded generator: SplitMix64 (Steele, Lea and Flood 2014). Small, fast
// and the same sequence on every platform and standard library (no std distributions,
// whose output differs between them). Every seeded thing derives from it: the sampler's
// candidates and coverage points, the visibility rays, the procedural scenes, random
// predicate cases.

#include <cstdint>

namespace vtp {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }   // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }  // [lo, hi)
  double symmetric() { return 2.0 * uniform() - 1.0; }                         // [-1, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

// An independent seed for item (i, j) of a seeded computation (a sphere pair's rays, a
// sampler stream), so results do not depend on the order or the thread that computes them.
inline std::uint64_t pairSeed(std::uint64_t seed, std::uint32_t i, std::uint32_t j) {
  SplitMix64 mix(seed ^ ((static_cast<std::uint64_t>(i) << 32) | j) * 0xd1b54a32d192ed03ULL);
  return mix.next();
}

}  // namespace vtp
