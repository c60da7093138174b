// The visibility table (SPEC 2.4) against brute force with many more rays, the stated
// early-stopping bound, exact cases, determinism across thread counts and the capacity
// limit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "vtp/geometry/random_cases.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/visibility/segment_sampler.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp {
namespace {

// Two triangles: the square [-s, s]^2 in the plane z = z0.
void addSquare(TriangleMesh& m, double z0, double s, double x0 = 0.0) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({x0 - s, -s, z0});
  m.vertices.push_back({x0 + s, -s, z0});
  m.vertices.push_back({x0 + s, s, z0});
  m.vertices.push_back({x0 - s, s, z0});
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

// Exact uniform sampling (the test's own generator, not the table's point set).
double bruteVisibility(const RayScene& scene, const Ball& a, const Ball& b, int rays,
                       std::uint64_t seed) {
  Rng rng(seed);
  int free = 0;
  for (int k = 0; k < rays; ++k) {
    const Vec3 pa = a.center + rng.inBall(a.radius);
    const Vec3 pb = b.center + rng.inBall(b.radius);
    free += scene.occluded(pa, pb) ? 0 : 1;
  }
  return static_cast<double>(free) / rays;
}

TEST(VisibilityTable, RawRowMatchesRaw) {
  for (const std::uint32_t n : {1u, 2u, 7u, 64u}) {
    VisibilityTable t(n);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        t.setRaw(i, j, static_cast<std::uint8_t>((i * 37 + j * 11) % 251));
    std::vector<std::uint8_t> row(n, 7);
    for (std::uint32_t i = 0; i < n; ++i) {
      t.rawRow(i, row.data());
      for (std::uint32_t j = 0; j < n; ++j)
        ASSERT_EQ(row[j], t.raw(i, j)) << "n " << n << " row " << i << " column " << j;
    }
  }
}

TEST(VisibilityTable, IndexQuantiseAndCapacity) {
  VisibilityTable t(5);
  EXPECT_EQ(t.data().size(), 10u);
  std::set<std::uint64_t> seen;
  for (std::uint32_t i = 0; i < 5; ++i)
    for (std::uint32_t j = i + 1; j < 5; ++j) {
      EXPECT_EQ(t.index(i, j), t.index(j, i));
      seen.insert(t.index(i, j));
    }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(*seen.rbegin(), 9u);
  t.set(1, 3, 0.5);
  EXPECT_EQ(t.raw(3, 1), 128);
  EXPECT_NEAR(t.get(1, 3), 0.5, 1.0 / 510);
  t.set(0, 4, 1.7);
  EXPECT_EQ(t.get(4, 0), 1.0);
  t.set(0, 2, -1.0);
  EXPECT_EQ(t.get(0, 2), 0.0);
  EXPECT_EQ(t.get(2, 2), 1.0);
  for (int k = 0; k <= 32; ++k)
    EXPECT_LE(std::abs(VisibilityTable::dequantise(VisibilityTable::quantise(k / 32.0)) - k / 32.0),
              1.0 / 510 + 1e-15);

  EXPECT_EQ(VisibilityTable::bytesFor(0), 0u);
  EXPECT_EQ(VisibilityTable::bytesFor(1), 0u);
  EXPECT_EQ(VisibilityTable::bytesFor(10000), 49'995'000u);
  EXPECT_LT(VisibilityTable::bytesFor(VisibilityTable::kMaxSpheres), 4ull << 30);
  // Beyond the limit: a clear refusal before any allocation.
  try {
    VisibilityTable big(VisibilityTable::kMaxSpheres + 1);
    FAIL() << "no CapacityError";
  } catch (const CapacityError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 92000 spheres"), std::string::npos) << e.what();
  }
  const std::vector<Ball> many(VisibilityTable::kMaxSpheres + 1, Ball{{0, 0, 0}, 1});
  TriangleMesh mesh;
  addSquare(mesh, 5, 1);
  const RayScene scene(mesh);
  EXPECT_THROW(computeVisibility(scene, many, {}, 1), CapacityError);
}

TEST(VisibilityBuilder, ExactCasesWallAndOpenSpace) {
  TriangleMesh mesh;
  addSquare(mesh, 0.0, 100.0);  // a wall z = 0
  const RayScene scene(mesh);
  const std::vector<Ball> s = {{{0, 0, 1}, 0.5}, {{3, 0, 2}, 0.5}, {{0, 0, -1}, 0.5}};
  VisibilityStats stats;
  const VisibilityTable t = computeVisibility(scene, s, {}, 2, nullptr, &stats);
  EXPECT_EQ(t.get(0, 1), 1.0);  // same side
  EXPECT_EQ(t.get(0, 2), 0.0);  // through the wall
  EXPECT_EQ(t.get(1, 2), 0.0);
  EXPECT_EQ(t.get(1, 1), 1.0);
  // All three pairs settle after k0 = 16 rays.
  EXPECT_EQ(stats.pairs, 3u);
  EXPECT_EQ(stats.stoppedEarly, 3u);
  EXPECT_EQ(stats.rays, 48u);
  EXPECT_GT(stats.raysPerS, 0.0);
}

TEST(VisibilityBuilder, SegmentPointsAreInTheirBalls) {
  SegmentSampler rng(42);
  const Ball a{{1, 2, 3}, 0.5}, b{{-4, 0, 1}, 2.0};
  Vec3 mean{};
  for (int k = 0; k < 20000; ++k) {
    Vec3 pa, pb;
    rng.segment(a, b, pa, pb);
    ASSERT_LE(distance(pa, a.center), a.radius * (1 + 1e-6));
    ASSERT_LE(distance(pb, b.center), b.radius * (1 + 1e-6));
    mean += (pb - b.center) / b.radius;
  }
  EXPECT_LT(length(mean / 20000.0), 0.02);
  // The unit-ball point set reproduces volume fractions: the fraction within radius 1/2
  // is 1/8, and of the half-space x > 0.5 is 5/32.
  int inner = 0, cap = 0;
  for (const auto& u : SegmentSampler::ballPoints()) {
    inner += (u.x * u.x + u.y * u.y + u.z * u.z <= 0.25f) ? 1 : 0;
    cap += u.x > 0.5f ? 1 : 0;
  }
  // (Within 5e-3, about a twentieth of the K = 32 noise at p = 1/2; 4,096 i.i.d. points
  // would miss the cap by 5.7e-3 on average.)
  EXPECT_NEAR(inner / 4096.0, 0.125, 5e-3);
  EXPECT_NEAR(cap / 4096.0, 5.0 / 32, 5e-3);
}

// The table against brute force (1,024 exactly uniform rays per pair).
//  - pairs not stopped early: V = Binomial(K, p) / K. With sigma^2 = max(p (1 - p), 1/K) / K
//    + p (1 - p) / 1024 (the floor keeps small-p tails, where the binomial is skewed, from
//    looking like 10-sigma events), |V - p| <= 5 sigma + 1/510 for every pair and
//    <= 3 sigma for all but 2 % (0.3 % expected);
//  - pairs stopped early: the rule's bound P(stop at 0 | p >= eps) <= (1 - eps)^k0; with
//    eps = 0.25 and k0 = 16 at most 1 %. Their count beyond eps (plus 4 brute sigma) must
//    stay below 1 % of the pairs + 4 binomial sigma.
TEST(VisibilityBuilder, AgreesWithBruteForceWithinTheStatedBound) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  SamplerParams params;
  params.rMin = 0.2;
  params.coverage = 0.6;
  params.seed = 3;
  const Roadmap map = buildRoadmap(scene, mesh, params, 0.1, 32, 2);
  ASSERT_EQ(map.visibility.size(), map.spheres.size());
  const int n = static_cast<int>(map.spheres.size());
  ASSERT_GT(n, 100);

  constexpr int kBrute = 1024;
  constexpr double kEps = 0.25;
  const int k0 = map.earlyStopRays, kRays = map.visibilityRays;
  ASSERT_EQ(k0, 16);
  Rng pick(99);
  int tested = 0, early = 0, beyond3 = 0, earlyBeyond = 0;
  double worstZ = 0.0;
  // Most pairs of a closed-room scene settle early; draw until 100 pairs cast all K rays.
  for (int t = 0; t < 6000 && tested - early < 100; ++t) {
    auto i = static_cast<std::uint32_t>(pick.below(n));
    auto j = static_cast<std::uint32_t>(pick.below(n));
    if (i == j) continue;
    if (i > j) std::swap(i, j);
    ++tested;
    const double v = map.visibility.get(i, j);
    VisibilityParams vp;
    vp.rays = kRays;
    vp.earlyStopRays = k0;
    vp.seed = params.seed;
    int cast = 0;
    const double exact =
        pairVisibility(scene, map.spheres[i], map.spheres[j], pairSeed(vp.seed, i, j), vp, &cast);
    EXPECT_LE(std::abs(v - exact), 1.0 / 510 + 1e-12) << "pair " << i << " " << j;
    const double p =
        bruteVisibility(scene, map.spheres[i], map.spheres[j], kBrute, 1000003ULL * i + j);
    const double bruteSigma = std::sqrt(p * (1 - p) / kBrute);
    if (cast == k0) {
      ++early;
      if (std::abs(v - p) > kEps + 4 * bruteSigma) ++earlyBeyond;
      continue;
    }
    const double sigma =
        std::sqrt(std::max(p * (1 - p), 1.0 / kRays) / kRays + bruteSigma * bruteSigma);
    const double z = (std::abs(v - p) - 1.0 / 510) / sigma;
    worstZ = std::max(worstZ, z);
    if (z > 3) ++beyond3;
    EXPECT_LT(z, 5.0) << "pair " << i << " " << j << ": table " << v << ", brute " << p;
  }
  const int full = tested - early;
  std::printf(
      "brute force: %d pairs, %d stopped early (%d beyond eps), %d with K rays: worst z "
      "%.2f, %d beyond 3 sigma\n",
      tested, early, earlyBeyond, full, worstZ, beyond3);
  ASSERT_GE(full, 100) << "too few pairs with all K rays to test the binomial bound";
  EXPECT_LE(beyond3, std::max(1, full / 50)) << "worst z " << worstZ;
  const double bound = std::pow(1 - kEps, k0);
  EXPECT_LE(earlyBeyond, tested * bound + 4 * std::sqrt(tested * bound) + 1)
      << early << " early stops";
}

TEST(VisibilityBuilder, SameTableForOneAndTwoThreads) {
  const TriangleMesh mesh = makeProceduralScene("maze", 2);
  const RayScene scene(mesh);
  SamplerParams params;
  params.rMin = 0.3;
  params.coverage = 0.5;
  const Roadmap map = buildRoadmap(scene, mesh, params, 0.1, 0, 2);
  VisibilityParams vp;
  VisibilityStats s1, s2;
  const VisibilityTable one = computeVisibility(scene, map.spheres, vp, 1, nullptr, &s1);
  const VisibilityTable two = computeVisibility(scene, map.spheres, vp, 2, nullptr, &s2);
  EXPECT_TRUE(one.data() == two.data());
  EXPECT_EQ(s1.rays, s2.rays);
  vp.seed = 2;
  const VisibilityTable other = computeVisibility(scene, map.spheres, vp, 2);
  EXPECT_FALSE(one.data() == other.data());
}

TEST(VisibilityBuilder, WithoutEarlyStoppingEveryPairCastsK) {
  TriangleMesh mesh;
  addSquare(mesh, 0.0, 0.6);  // a small wall: partial visibility around it
  const RayScene scene(mesh);
  const std::vector<Ball> s = {{{0, 0, 2}, 1.0}, {{1.2, 0, -2}, 1.0}, {{3, 0, 0}, 0.5}};
  VisibilityParams vp;
  vp.earlyStopRays = 0;
  VisibilityStats stats;
  const VisibilityTable t = computeVisibility(scene, s, vp, 2, nullptr, &stats);
  EXPECT_EQ(stats.rays, 3u * 32u);
  EXPECT_EQ(stats.stoppedEarly, 0u);
  const double p = bruteVisibility(scene, s[0], s[1], 20000, 5);
  EXPECT_GT(p, 0.05);
  EXPECT_LT(p, 0.95);
  EXPECT_NEAR(t.get(0, 1), p, 5 * std::sqrt(p * (1 - p) / 32) + 1.0 / 510);
}

}  // namespace
}  // namespace vtp
