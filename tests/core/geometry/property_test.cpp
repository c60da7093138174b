// Property tests: 100,000 seeded random cases per exact query against the independent
// oracles of oracle.h. A failure prints the case's seed; `vtp predicate --random 1
// --seed S` style replay: randomCase(seed, kind) rebuilds it.

#include <gtest/gtest.h>

#include <cstdlib>

#include <cstdio>
#include <map>
#include <vector>

#include "oracle.h"
#include "vtp/geometry/ccc.h"
#include "vtp/geometry/oblique_cone.h"
#include "vtp/geometry/random_cases.h"
#include "vtp/geometry/segment.h"
#include "vtp/geometry/shadow_frustum.h"

namespace vtp {
namespace {

// 100,000 per property; VTP_PROPERTY_CASES lowers it where each case is slow (the asan
// preset's CI run uses 5,000).
int propertyCases() {
  const char* env = std::getenv("VTP_PROPERTY_CASES");
  const int n = env != nullptr ? std::atoi(env) : 0;
  return n > 0 ? n : 100'000;
}
const int kCases = propertyCases();
// Verdicts within this distance of touching are not judged: a few times kTouchTolerance
// (core counts distances below 1e-7 times the case's scale, at most about 3, as touching).
constexpr double kBand = 1e-6;
constexpr std::uint64_t kBaseSeed = 0x5eed'0000;

std::uint64_t seedOf(int i) {
  return kBaseSeed + static_cast<std::uint64_t>(i);
}

// The oracle for case i: a full bracket for every 8th case (its distance is checked
// too), otherwise one that may stop at cheap bounds when they decide the verdict.
oracle::Bracket bracketFor(int i, const ClippedDisk& a, const ClippedDisk& b, const Ball& ball) {
  if (i % 8 == 0) return oracle::hullDistance(a, b, ball.center);
  return oracle::hullDistance(a, b, ball.center, &ball.radius, kBand);
}

struct Tally {
  int decided = 0;
  int undecided = 0;
  int disagreements = 0;
  void report(const char* what) const {
    std::printf("[ %s ] decided %d, undecided (within %.0e of touching) %d, disagreements %d\n",
                what, decided, kBand, undecided, disagreements);
  }
};

// Checks a verdict and a distance against the oracle's bracket for one case.
void judge(Tally& t, const oracle::Bracket& br, double radius, bool got, double gotDistance,
           std::uint64_t seed, const char* what) {
  const int want = oracle::verdict(br, radius, kBand);
  if (want < 0) {
    ++t.undecided;
  } else {
    ++t.decided;
    if (got != (want == 1)) {
      ++t.disagreements;
      ADD_FAILURE() << what << ": seed " << seed << " got " << got << ", oracle bracket ["
                    << br.lower << ", " << br.upper << "], radius " << radius;
    }
  }
  if (gotDistance >= 0.0 && br.lower > kBand) {
    EXPECT_GE(gotDistance, br.lower - kBand) << what << " distance, seed " << seed;
    EXPECT_LE(gotDistance, br.upper + kBand) << what << " distance, seed " << seed;
  }
}

TEST(HullProperty, CircleCircleAgainstOracle) {
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
    const Ccc ccc{c.diskA, c.diskB};
    const auto br = bracketFor(i, ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB), c.ball);
    const double d =
        distanceToHull(ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB), c.ball.center)
            .distance;
    judge(t, br, c.ball.radius, intersectsHull(ccc, c.ball), d, seed, "hull");
    if (t.disagreements > 20) break;
  }
  t.report("hull circle-circle");
  EXPECT_LT(t.undecided, kCases / 4);  // a third of the cases are within 1e-9 to 1e-3 of touching
}

TEST(HullProperty, PointCircleAgainstOracle) {
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::PointCircle);
    const auto a = ClippedDisk::point(c.pointA), b = ClippedDisk::whole(c.diskB);
    const auto br = bracketFor(i, a, b, c.ball);
    const double d = distanceToHull(a, b, c.ball.center).distance;
    judge(t, br, c.ball.radius, intersects(ObliqueCone{c.pointA, c.diskB}, c.ball), d, seed,
          "cone");
    if (t.disagreements > 20) break;
  }
  t.report("oblique cone");
  EXPECT_LT(t.undecided, kCases / 4);  // a third of the cases are within 1e-9 to 1e-3 of touching
}

TEST(HullProperty, PointPointAgainstOracle) {
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::PointPoint);
    const auto a = ClippedDisk::point(c.pointA), b = ClippedDisk::point(c.pointB);
    const auto br = bracketFor(i, a, b, c.ball);
    judge(t, br, c.ball.radius, intersects(Segment{c.pointA, c.pointB}, c.ball),
          distanceToHull(a, b, c.ball.center).distance, seed, "segment");
    if (t.disagreements > 20) break;
  }
  t.report("segment");
}

// Expected region of p from SPEC 3.1, computed here from the definition.
int expectedRegion(const Ccc& c, const Vec3& p) {
  const Vec3 m = (c.a.center + c.b.center) * 0.5;
  const double sigma1 = dot(c.a.normal, m - c.a.center) < 0.0 ? -1.0 : 1.0;
  const double sigma2 = dot(c.b.normal, m - c.b.center) < 0.0 ? -1.0 : 1.0;
  const double s1 = sigma1 * dot(c.a.normal, p - c.a.center);
  const double s2 = sigma2 * dot(c.b.normal, p - c.b.center);
  if (s1 >= 0 && s2 >= 0) return 1;
  if (s1 <= 0 && s2 <= 0) return 3;
  return s1 < 0 ? 2 : 4;
}

TEST(RegionProperty, RegionOfPointsAndRegionHulls) {
  int checked = 0, inRegions = 0;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
    const Ccc ccc{c.diskA, c.diskB};
    const Vec3 p = c.ball.center;
    const double zero = 0.0;
    const auto br = oracle::hullDistance(ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB),
                                         p, &zero, kBand);
    const int got = region(ccc, p);
    // Outside V by a margin: region 0. Inside by a margin: 1 without regions, else the signs.
    if (br.lower > kBand) {
      EXPECT_EQ(got, 0) << "seed " << seed;
      ++checked;
      continue;
    }
    if (oracle::verdict(br, 0.0, kBand) != 1) continue;  // not certified inside: boundary
    ++checked;
    if (!hasRegions(ccc)) {
      EXPECT_EQ(got, 1) << "seed " << seed;
      continue;
    }
    // Skip points within the band of a dividing plane.
    const double off1 = std::abs(planeOffset(ccc.a, p)), off2 = std::abs(planeOffset(ccc.b, p));
    if (off1 < kBand || off2 < kBand) continue;
    const int want = expectedRegion(ccc, p);
    EXPECT_EQ(got, want) << "seed " << seed;
    // The region's hull (regionPieces) holds the point, and the opposite region's does not
    // hold it by more than the band.
    const auto pieces = regionPieces(ccc, want);
    const auto inOwn = oracle::hullDistance(pieces[0], pieces[1], p);
    EXPECT_LE(inOwn.lower, kBand) << "region hull misses its point, seed " << seed;
    ++inRegions;
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("[ regions ] points judged %d, of them inside split volumes %d\n", checked,
              inRegions);
  EXPECT_GT(inRegions, kCases / 100);  // 13.6 % of 5,000 cases
}

TEST(Regions13Property, AgainstOracle) {
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
    const Ccc ccc{c.diskA, c.diskB};
    oracle::Bracket br;
    if (!hasRegions(ccc)) {
      br = bracketFor(i, ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB), c.ball);
    } else {
      const auto r1 = regionPieces(ccc, 1), r3 = regionPieces(ccc, 3);
      const auto b1 = bracketFor(i, r1[0], r1[1], c.ball);
      const auto b3 = bracketFor(i, r3[0], r3[1], c.ball);
      // The union meets the ball when either region does; it misses when both miss.
      const int v1 = oracle::verdict(b1, c.ball.radius, kBand);
      const int v3 = oracle::verdict(b3, c.ball.radius, kBand);
      br = v1 == 1 ? b1 : (v3 == 1 ? b3 : (v1 == 0 && v3 == 0 ? b1 : oracle::Bracket{}));
      if (v1 != 1 && v3 != 1 && !(v1 == 0 && v3 == 0)) {
        br.lower = -1.0;  // undecided: a bracket that straddles every radius
        br.upper = 1e300;
      }
    }
    judge(t, br, c.ball.radius, intersectsRegions13(ccc, c.ball), -1.0, seed, "regions13");
    if (t.disagreements > 20) break;
  }
  t.report("regions13");
}

TEST(FrustumProperty, CoveredFractionAgainstSampling) {
  constexpr int kSamples = 4000;
  int checked = 0;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    const PredicateCase c = randomCase(seed, CaseKind::SegmentFrustum);
    std::vector<ShadowFrustum> frusta;
    for (const Ball& b : c.balls) {
      if (auto f = makeShadowFrustum(*c.focus, b)) frusta.push_back(*f);
    }
    const Segment seg{c.pointA, c.pointB};
    const CoveredFraction got = coveredFraction(frusta, seg);
    // Oracle: midpoint samples, inside test written from SPEC 3 directly.
    int inside = 0;
    for (int k = 0; k < kSamples; ++k) {
      const Vec3 x = lerp(seg.a, seg.b, (k + 0.5) / kSamples);
      for (const Ball& b : c.balls) {
        const Vec3 fc = b.center - *c.focus;
        const double d = length(fc);
        if (d <= b.radius || b.radius <= 0) continue;
        const Vec3 axis = fc / d;
        const Vec3 w = x - *c.focus;
        const double along = dot(axis, w);
        const double cosA = std::sqrt(d * d - b.radius * b.radius) / d;
        if (along >= (d * d - b.radius * b.radius) / d && along >= length(w) * cosA) {
          ++inside;
          break;
        }
      }
    }
    const double want = double(inside) / kSamples;
    // Each interval end can shift the sampled fraction by one sample.
    const double tol = (2.0 * frusta.size() + 1.0) / kSamples;
    if (lengthSquared(seg.b - seg.a) > 0.0) {
      EXPECT_NEAR(got.fraction, want, tol) << "seed " << seed;
    } else {
      EXPECT_EQ(got.fraction, want) << "zero-length segment, seed " << seed;
    }
    ++checked;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(checked, kCases);
}

// What the thesis's procedures guarantee, and how often they disagree with the exact tests.
TEST(ThesisProperty, GuaranteesAndDisagreementRates) {
  struct Counts {
    int cases = 0, vsHull = 0, vsRegions13 = 0, falsePos = 0, falseNeg = 0;
    std::map<int, int> byStep;
  };
  Counts ccc, cone;
  for (int i = 0; i < kCases; ++i) {
    const auto seed = seedOf(i);
    {
      const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
      const Ccc v{c.diskA, c.diskB};
      const ThesisVerdict th = thesisTest(v, c.ball);
      // The guarantees concern steps 1 to 6; the oracle is consulted for those.
      const int want = th.step <= 6
                           ? oracle::verdict(bracketFor(1, ClippedDisk::whole(c.diskA),
                                                        ClippedDisk::whole(c.diskB), c.ball),
                                             c.ball.radius, kBand)
                           : -1;
      if (th.step == 1) {
        EXPECT_NE(want, 1) << "step 1 rejected a real hit, seed " << seed;
      }
      if (th.step >= 2 && th.step <= 6) {
        EXPECT_TRUE(th.intersects);
        EXPECT_NE(want, 0) << "step " << th.step << " claimed a hit that is none, seed " << seed;
      }
      const bool hull = intersectsHull(v, c.ball), r13 = intersectsRegions13(v, c.ball);
      ++ccc.cases;
      if (th.intersects != hull) {
        ++ccc.vsHull;
        ++ccc.byStep[th.step];
        (th.intersects ? ccc.falsePos : ccc.falseNeg)++;
      }
      if (th.intersects != r13) ++ccc.vsRegions13;
    }
    {
      const PredicateCase c = randomCase(seed, CaseKind::PointCircle);
      const ObliqueCone k{c.pointA, c.diskB};
      const ThesisVerdict th = thesisTest(k, c.ball);
      const int want = th.step <= 4
                           ? oracle::verdict(bracketFor(1, ClippedDisk::point(c.pointA),
                                                        ClippedDisk::whole(c.diskB), c.ball),
                                             c.ball.radius, kBand)
                           : -1;
      if (th.step == 1) {
        EXPECT_NE(want, 1) << "cone step 1 rejected a real hit, seed " << seed;
      }
      if (th.step >= 2 && th.step <= 4) {
        EXPECT_NE(want, 0) << "cone step " << th.step << " claimed a false hit, seed " << seed;
      }
      ++cone.cases;
      if (th.intersects != intersects(k, c.ball)) {
        ++cone.vsHull;
        ++cone.byStep[th.step];
        (th.intersects ? cone.falsePos : cone.falseNeg)++;
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
  auto print = [](const char* what, const Counts& c) {
    std::printf(
        "[ thesis %s ] %d cases: disagrees with hull %d (%.2f%%: %d false hits, %d "
        "missed), with regions13 %d (%.2f%%); by deciding step:",
        what, c.cases, c.vsHull, 100.0 * c.vsHull / c.cases, c.falsePos, c.falseNeg, c.vsRegions13,
        100.0 * c.vsRegions13 / c.cases);
    for (const auto& [step, n] : c.byStep)
      std::printf(" step %d: %d", step, n);
    std::printf("\n");
  };
  print("circle-circle", ccc);
  print("point-circle", cone);
}

}  // namespace
}  // namespace vtp
