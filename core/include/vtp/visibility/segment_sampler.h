#pragma once
// The ray distribution of the visibility table (SPEC 2.4): segments between a uniform
// point of ball a and a uniform point of ball b. Each pair (i, j) seeds its own generator
// with pairSeed(seed, i, j), so a table does not depend on the order or thread that
// computes its pairs. `vtp bench-rays` draws the same segments.
//
// Points of a segment: one 64-bit draw picks two of kBallPoints fixed points of the unit
// ball (4096 float points: the first kBallPoints points of the R3 low-discrepancy sequence in [-1,
// 1]^3 that fall in the ball), scaled into the two balls. A discrete stand-in for the uniform
// distribution whose discrepancy is far below the K-ray noise (a volume fraction of the
// ball is reproduced to a few 1e-3); it makes a segment cost a few ns instead of the
// 40-60 ns of rejection sampling, which matters next to 70-150 ns per Embree ray. The
// visibility tests check it against exact uniform sampling (Rng::inBall).
// Deterministic on every platform.

#include <algorithm>
#include <array>
#include <cstdint>

#include "vtp/geometry/ball.h"
#include "vtp/support/splitmix.h"

namespace vtp {

class SegmentSampler : public SplitMix64 {
 public:
  explicit SegmentSampler(std::uint64_t seed) : SplitMix64(seed) {}

  Vec3 inBall(const Ball& b) {
    for (;;) {
      const Vec3 u{symmetric(), symmetric(), symmetric()};
      if (lengthSquared(u) <= 1.0) return b.center + u * b.radius;
    }
  }
  static constexpr int kBallBits = 12;
  static constexpr std::uint32_t kBallPoints = 1u << kBallBits;
  struct UnitPoint {
    float x, y, z;
  };
  static const std::array<UnitPoint, kBallPoints>& ballPoints();  // 48 KB: stays in cache
  static Vec3 toVec3(const UnitPoint& u) {
    return {static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(u.z)};
  }

  void segment(const Ball& a, const Ball& b, Vec3& pa, Vec3& pb) {
    const std::array<UnitPoint, kBallPoints>& u = ballPoints();
    const std::uint64_t r = next();
    const UnitPoint& ua = u[r & (kBallPoints - 1)];
    const UnitPoint& ub = u[(r >> kBallBits) & (kBallPoints - 1)];
    pa = a.center + toVec3(ua) * a.radius;
    pb = b.center + toVec3(ub) * b.radius;
  }
};

inline const std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints>&
SegmentSampler::ballPoints() {
  static const std::array<UnitPoint, kBallPoints> points = [] {
    // R3 generators 1/phi^k (phi the plastic number) in 64-bit fixed point.
    constexpr std::uint64_t alpha[3] = {0xd1b54a32d192ed03ULL, 0xabc98388fb8fac02ULL,
                                        0x8cb92ba72f3d8dd7ULL};
    std::array<UnitPoint, kBallPoints> out{};
    std::uint64_t x[3] = {0x8000000000000000ULL, 0x8000000000000000ULL, 0x8000000000000000ULL};
    for (std::uint32_t k = 0; k < kBallPoints;) {
      for (int d = 0; d < 3; ++d)
        x[d] += alpha[d];
      const auto c = [](std::uint64_t v) { return static_cast<double>(v >> 11) * 0x1.0p-52 - 1.0; };
      const Vec3 p{c(x[0]), c(x[1]), c(x[2])};
      if (lengthSquared(p) <= 1.0) {
        out[k++] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
      }
    }
    return out;
  }();
  return points;
}

// The table's default ray order: ray r of a pair is point (sA + r g1) of ball a and point
// (sB + r g2) of ball b, read from the same 4096 unit-ball points sorted along a 3D Hilbert
// curve, where (g1, g2) is the R2 low-discrepancy generator (Roberts 2018) and (sA, sB) a
// random shift drawn from the pair's seed (a Cranley-Patterson rotation). Every ray on its own
// is uniform over the 4096 points, as with SegmentSampler, so every estimate stays unbiased;
// but the first k rays of a pair are spread over both balls (each ball's points fall in
// different stretches of the Hilbert curve, so in different parts of the ball) instead of
// independent, which lowers the spread of the K-ray estimate of a partly visible pair and
// makes a small free or blocked part harder to miss (docs/visibility.md has the figures).
// Ray r does not depend on how many rays were cast before it.
class StratifiedSegments {
 public:
  explicit StratifiedSegments(std::uint64_t seed) {
    SplitMix64 mix(seed);
    shiftA_ = mix.next();
    shiftB_ = mix.next();
  }
  static const std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints>& hilbertPoints();

  void segment(std::uint32_t r, const Ball& a, const Ball& b, Vec3& pa, Vec3& pb) const {
    // R2: 1 / rho and 1 / rho^2 (rho the plastic number) in 64-bit fixed point.
    constexpr std::uint64_t g1 = 0xC13FA9A902A6328FULL, g2 = 0x91E10DA5C79E7B1DULL;
    constexpr int shift = 64 - SegmentSampler::kBallBits;
    const std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints>& u = hilbertPoints();
    const SegmentSampler::UnitPoint& ua = u[(shiftA_ + r * g1) >> shift];
    const SegmentSampler::UnitPoint& ub = u[(shiftB_ + r * g2) >> shift];
    pa = a.center + SegmentSampler::toVec3(ua) * a.radius;
    pb = b.center + SegmentSampler::toVec3(ub) * b.radius;
  }

 private:
  std::uint64_t shiftA_ = 0, shiftB_ = 0;
};

namespace detail {
// The index of (x, y, z), each of `bits` bits, along the 3D Hilbert curve (Skilling 2004).
inline std::uint64_t hilbertIndex3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t m = 1u << (bits - 1);
  for (std::uint32_t q = m; q > 1; q >>= 1) {  // inverse undo
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= p;
      } else {
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t;
        X[i] ^= t;
      }
    }
  }
  for (int i = 1; i < 3; ++i)  // Gray encode
    X[i] ^= X[i - 1];
  std::uint32_t t = 0;
  for (std::uint32_t q = m; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (std::uint32_t& v : X)
    v ^= t;
  std::uint64_t index = 0;
  for (int bit = bits - 1; bit >= 0; --bit)
    for (const std::uint32_t v : X)
      index = (index << 1) | ((v >> bit) & 1u);
  return index;
}
}  // namespace detail

inline const std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints>&
StratifiedSegments::hilbertPoints() {
  static const std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints> points = [] {
    std::array<SegmentSampler::UnitPoint, SegmentSampler::kBallPoints> out =
        SegmentSampler::ballPoints();
    constexpr int bits = 10;
    const auto cell = [](float v) {
      const auto c = static_cast<std::int64_t>((static_cast<double>(v) + 1.0) * 0.5 * (1 << bits));
      return static_cast<std::uint32_t>(std::clamp<std::int64_t>(c, 0, (1 << bits) - 1));
    };
    const auto key = [&](const SegmentSampler::UnitPoint& p) {
      return detail::hilbertIndex3(cell(p.x), cell(p.y), cell(p.z), bits);
    };
    std::stable_sort(out.begin(), out.end(),
                     [&](const auto& a, const auto& b) { return key(a) < key(b); });
    return out;
  }();
  return points;
}

}  // namespace vtp
