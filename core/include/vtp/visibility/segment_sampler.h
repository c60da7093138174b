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

}  // namespace vtp
