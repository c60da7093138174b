// Tests of the seeded case generator (random_cases.h): SplitMix64 and its distributions,
// determinism per seed, the mix of kinds, and the near-degenerate constellations it
// promises.

#include "vtp/geometry/random_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "vtp/geometry/ccc.h"
#include "vtp/geometry/oblique_cone.h"
#include "vtp/io/predicate_json.h"

namespace vtp {
namespace {

TEST(Rng, SplitMix64ReferenceValues) {
  // SplitMix64 (Steele, Lea, Flood 2014) from state 0: the published first outputs.
  Rng rng(0);
  EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.next(), 0x06c45d188009454fULL);
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next();
  }
  EXPECT_EQ(differ, 1000);
}

TEST(Rng, UniformIsInTheHalfOpenUnitInterval) {
  Rng rng(7);
  double sum = 0.0, lo = 1.0, hi = 0.0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  // Mean 1/2 with standard error sqrt(1/12 / n) = 6.5e-4.
  EXPECT_NEAR(sum / kN, 0.5, 4e-3);
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
}

TEST(Rng, UniformRangeBelowAndNormal) {
  Rng rng(11);
  std::vector<int> counts(7, 0);
  double sum = 0.0, sumSq = 0.0;
  constexpr int kN = 100000;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    const int k = rng.below(7);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 7);
    ++counts[k];
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sumSq += z * z;
  }
  for (int c : counts)
    EXPECT_NEAR(c, kN / 7.0, 0.05 * kN / 7.0);
  EXPECT_NEAR(sum / kN, 0.0, 0.02);
  EXPECT_NEAR(sumSq / kN, 1.0, 0.03);
}

TEST(Rng, UnitVectorsAndBallPoints) {
  Rng rng(3);
  int innerHalf = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    EXPECT_NEAR(length(rng.unitVector()), 1.0, 1e-12);
    const double r = length(rng.inBall(2.0));
    ASSERT_LE(r, 2.0);
    innerHalf += r <= 1.0;
  }
  // Uniform in volume: a fraction (1/2)³ = 1/8 lies within half the radius.
  EXPECT_NEAR(innerHalf / static_cast<double>(kN), 0.125, 0.01);
}

TEST(RandomCases, DeterministicInTheSeed) {
  for (std::uint64_t s = 0; s < 50; ++s) {
    EXPECT_EQ(toJson({randomCase(s)}), toJson({randomCase(s)})) << "seed " << s;
    EXPECT_EQ(toJson({randomCase(s, CaseKind::SegmentFrustum)}),
              toJson({randomCase(s, CaseKind::SegmentFrustum)}));
  }
  EXPECT_EQ(randomCase(17).id, "r17");
}

TEST(RandomCases, DifferentSeedsGiveDifferentCases) {
  std::set<std::string> texts;
  for (std::uint64_t s = 0; s < 200; ++s) {
    PredicateCase c = randomCase(s);
    c.id.clear();  // the id names the seed; compare the geometry
    texts.insert(toJson({c}));
  }
  EXPECT_EQ(texts.size(), 200u);
}

TEST(RandomCases, EveryKindIsProduced) {
  std::set<CaseKind> seen;
  for (std::uint64_t s = 0; s < 200; ++s)
    seen.insert(randomCase(s).kind);
  EXPECT_TRUE(seen.count(CaseKind::PointPoint));
  EXPECT_TRUE(seen.count(CaseKind::PointCircle));
  EXPECT_TRUE(seen.count(CaseKind::CircleCircle));
  // Asked for, each kind is produced as such, with its fields.
  for (CaseKind k : {CaseKind::PointPoint, CaseKind::PointCircle, CaseKind::CircleCircle,
                     CaseKind::SegmentFrustum}) {
    for (std::uint64_t s = 0; s < 50; ++s) {
      const PredicateCase c = randomCase(s, k);
      ASSERT_EQ(c.kind, k);
      if (k == CaseKind::SegmentFrustum) {
        ASSERT_TRUE(c.focus.has_value());
        EXPECT_GE(c.balls.size(), 1u);
      }
      if (k == CaseKind::CircleCircle) {
        EXPECT_NEAR(length(c.diskA.normal), 1.0, 1e-12);
        EXPECT_NEAR(length(c.diskB.normal), 1.0, 1e-12);
      }
      if (k == CaseKind::PointCircle) {
        EXPECT_NEAR(length(c.diskB.normal), 1.0, 1e-12);
      }
    }
  }
}

TEST(RandomCases, NearTangentConstellationsExist) {
  // Balls within 1e-9 to 1e-3 of touching: some have a positive hull gap below 1e-6.
  int nearTangent = 0, touching = 0, far = 0;
  for (std::uint64_t s = 0; s < 4000; ++s) {
    const PredicateCase c = randomCase(s);
    const PredicateResult r = evaluate(c);
    if (r.gap > 0.0 && r.gap < 1e-6) ++nearTangent;
    if (r.hull) ++touching;
    if (r.gap > 0.1) ++far;
  }
  EXPECT_GT(nearTangent, 10);
  EXPECT_GT(touching, 100);
  EXPECT_GT(far, 100);
}

TEST(RandomCases, DegenerateConstellationsExist) {
  int zeroRadius = 0, overlappingDisks = 0, parallel = 0, coplanar = 0, zeroLength = 0;
  for (std::uint64_t s = 0; s < 4000; ++s) {
    const PredicateCase c = randomCase(s);
    zeroRadius += c.ball.radius == 0.0;
    if (c.kind == CaseKind::PointPoint) zeroLength += c.pointA == c.pointB;
    if (c.kind != CaseKind::CircleCircle) continue;
    overlappingDisks += hasRegions(Ccc{c.diskA, c.diskB});
    const double sine = length(cross(c.diskA.normal, c.diskB.normal));
    parallel += sine < kParallelSine;
    coplanar += sine < kParallelSine && std::abs(planeOffset(c.diskA, c.diskB.center)) < 1e-12;
  }
  EXPECT_GT(zeroRadius, 50);
  EXPECT_GT(overlappingDisks, 100);
  EXPECT_GT(parallel, 10);
  EXPECT_GT(coplanar, 2);
  EXPECT_GT(zeroLength, 2);
}

}  // namespace
}  // namespace vtp
