// The visibility table (SPEC 2.4) against brute force with many more rays, the stated
// early-stopping bound, exact cases, determinism across thread counts and the capacity
// limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <tuple>
#include <vector>

#include "vtp/geometry/random_cases.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/visibility/cluster_order.h"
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

TEST(VisibilityTable, QuantiseAndCapacity) {
  VisibilityTable t(5);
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

  // The block index: 4 bytes per block of 16 x 16 pairs plus 8 bytes per sphere.
  EXPECT_EQ(VisibilityTable::bytesAtLeast(0), 0u);
  EXPECT_EQ(VisibilityTable::bytesAtLeast(16), 8u * 16 + 4u);
  EXPECT_EQ(VisibilityTable::bytesAtLeast(17), 8u * 17 + 4u * 3);
  EXPECT_EQ(VisibilityTable::bytesAtLeast(200'000), 8u * 200'000 + 4ull * 12'500 * 12'501 / 2);
  for (const std::uint64_t bytes :
       {std::uint64_t{0}, std::uint64_t{200}, std::uint64_t{1} << 20, kDefaultTableBytes}) {
    const std::uint64_t n = VisibilityTable::maxSpheresWithin(bytes);
    EXPECT_LE(VisibilityTable::bytesAtLeast(n), bytes);
    EXPECT_GT(VisibilityTable::bytesAtLeast(n + 1), bytes);
  }
  // The old refusal at 92,000 spheres is gone: the limit is bytes. 100,000 spheres in the
  // default limit; a table above a given limit is refused before tracing, naming the bytes.
  EXPECT_GT(VisibilityTable::maxSpheresWithin(kDefaultTableBytes), 700'000u);
  const VisibilityTable big(100'000);
  EXPECT_EQ(big.get(99'999, 0), 0.0);
  EXPECT_EQ(big.bytes(), VisibilityTable::bytesAtLeast(100'000));
  TriangleMesh mesh;
  addSquare(mesh, 5, 1);
  const RayScene scene(mesh);
  const std::vector<Ball> many(2000, Ball{{0, 0, 0}, 1});
  VisibilityParams small;
  small.maxBytes = 10'000;
  try {
    computeVisibility(scene, many, small, 1);
    FAIL() << "no CapacityError";
  } catch (const CapacityError& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 47500 bytes"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("limit of 10000 bytes"), std::string::npos) << e.what();
  }
}

// Blocks against a dense reference: random values in a shuffled cluster order, through
// setRaw (which turns uniform blocks into mixed ones), raw, get and rawRow, then the file
// form (fromParts) and its refusals.
TEST(VisibilityTable, BlocksAgreeWithADenseReference) {
  for (const std::uint32_t n : {1u, 2u, 15u, 16u, 17u, 40u, 100u}) {
    Rng rng(n);
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t k = 0; k < n; ++k)
      order[k] = k;
    for (std::uint32_t k = n; k > 1; --k)
      std::swap(order[k - 1], order[static_cast<std::uint32_t>(rng.below(static_cast<int>(k)))]);
    VisibilityTable t(order);
    std::vector<std::uint8_t> dense(static_cast<std::size_t>(n) * n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
      dense[i * n + i] = 255;
    for (int k = 0; k < static_cast<int>(n * n / 3); ++k) {
      const auto i = static_cast<std::uint32_t>(rng.below(static_cast<int>(n)));
      const auto j = static_cast<std::uint32_t>(rng.below(static_cast<int>(n)));
      if (i == j) continue;
      // Mostly 0 or 255 (uniform blocks stay), some values in between.
      const int pick = rng.below(10);
      const auto q = static_cast<std::uint8_t>(pick < 6 ? 0 : pick < 8 ? 255 : rng.below(256));
      t.setRaw(i, j, q);
      dense[i * n + j] = dense[j * n + i] = q;
    }
    std::vector<std::uint8_t> row(n, 7);
    for (std::uint32_t i = 0; i < n; ++i) {
      t.rawRow(i, row.data());
      for (std::uint32_t j = 0; j < n; ++j) {
        ASSERT_EQ(t.raw(i, j), dense[i * n + j]) << "n " << n << " pair " << i << " " << j;
        ASSERT_EQ(row[j], dense[i * n + j]) << "n " << n << " row " << i << " column " << j;
      }
    }
    const VisibilityTable back = VisibilityTable::fromParts(t.order(), t.entries(), t.rowStores());
    EXPECT_TRUE(back == t);
    EXPECT_EQ(back.bytes(), t.bytes());
  }
  // setBlock keeps a uniform block as one value, a block of 0 and 1 as 64 bytes, each other
  // value as one more byte, and a block of many such values as 256; rewriting a block frees
  // its old storage (the blocks after it move down).
  VisibilityTable t(40);
  std::uint8_t cells[VisibilityTable::kBlockCells] = {};
  t.setBlock(0, 2, cells);
  EXPECT_TRUE(t.blockUniform(0, 2));
  cells[3] = 255;
  t.setBlock(0, 2, cells);
  EXPECT_FALSE(t.blockUniform(2, 0));
  EXPECT_EQ(t.storedBytes(), 64u);
  EXPECT_EQ(t.raw(32 + 3, 0), 255);
  EXPECT_EQ(t.raw(32 + 4, 0), 0);
  cells[200] = 9;  // row 12 is beyond the 8 spheres of cluster 2: not stored
  cells[7] = 9;
  cells[70] = 200;
  t.setBlock(0, 2, cells);
  EXPECT_EQ(t.storedBytes(), 66u);
  EXPECT_EQ(t.raw(32 + 7, 0), 9);
  EXPECT_EQ(t.raw(32 + 6, 4), 200);
  std::uint8_t other[VisibilityTable::kBlockCells];
  for (std::uint32_t k = 0; k < VisibilityTable::kBlockCells; ++k)
    other[k] = static_cast<std::uint8_t>(1 + k % 250);
  t.setBlock(0, 1, other);  // dense: 256 bytes, stored after block (0, 2)
  EXPECT_EQ(t.storedBytes(), 66u + 256u);
  EXPECT_EQ(t.storedBlocks(), 2u);
  EXPECT_EQ(t.raw(16 + 5, 3), other[3 * 16 + 5]);
  cells[3] = cells[7] = cells[70] = 0;
  t.setBlock(0, 2, cells);  // uniform again: block (0, 1) moves to offset 0
  EXPECT_EQ(t.bytes(), VisibilityTable::bytesAtLeast(40) + 256u);
  EXPECT_EQ(t.raw(16 + 5, 3), other[3 * 16 + 5]);
  EXPECT_EQ(t.raw(32 + 7, 0), 0);
  EXPECT_TRUE(VisibilityTable::fromParts(t.order(), t.entries(), t.rowStores()) == t);

  // Refusals of a malformed file form.
  using Store = VisibilityTable::RowStore;
  const auto refuses = [](std::vector<std::uint32_t> o, std::vector<std::uint32_t> e,
                          std::vector<Store> r, const char* what) {
    try {
      VisibilityTable::fromParts(std::move(o), std::move(e), std::move(r));
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find(what), std::string::npos) << x.what();
    }
  };
  const std::vector<std::uint32_t> o2 = {0, 1}, uniform = {VisibilityTable::kUniform};
  const std::uint32_t coded = VisibilityTable::kCoded;
  Store codedBlock(64, 0);
  codedBlock[0] = 1;  // cell 0 stored as a byte, but no byte follows
  refuses({0, 0}, uniform, {Store{}}, "not a permutation");
  refuses(o2, {}, {Store{}}, "block index has 0 entries, 1 expected");
  refuses(o2, uniform, {}, "block stores for 0 cluster rows, 1 expected");
  refuses(o2, {VisibilityTable::kUniform | 0x100}, {Store{}}, "stray bits");
  refuses(o2, {0}, {Store{}}, "runs past its row's store");
  refuses(o2, {coded}, {Store(63, 0)}, "runs past its row's store");
  refuses(o2, {coded}, {codedBlock}, "runs past its row's store");
  refuses(o2, {coded | 8}, {Store(72, 0)}, "overlap or leave gaps");
  refuses(o2, uniform, {Store(256, 0)}, "no block names");
  refuses(o2, {0}, {Store(256, 0)}, "not symmetric");  // its diagonal is 0
  refuses(o2, {coded}, {Store(64, 0)}, "not symmetric");
  Store symmetric(64, 0);
  symmetric[32] = 0x01;  // cell 0 (the diagonal) is 1
  symmetric[34] = 0x02;  // cell 17 is 1: the other diagonal cell
  EXPECT_EQ(VisibilityTable::fromParts(o2, {coded}, {symmetric}).raw(0, 1), 0);
}

// The block kinds the GUI draws and counts (blocks layer, Explain, Inspector): one value 0,
// 255 or another, or pair by pair; a cluster's own block is not one of its row's.
TEST(VisibilityTable, BlockCountsClassifyEveryOtherBlockOnce) {
  VisibilityTable t(5 * VisibilityTable::kCluster);  // 5 clusters, all uniform 0
  t.setUniform(0, 2, 255);
  t.setUniform(3, 0, 100);
  t.set(0, VisibilityTable::kCluster * 4 + 1, 0.5);  // one pair of block (0, 4): stored
  EXPECT_EQ(t.blockKind(0, 1), VisibilityTable::BlockKind::Hidden);
  EXPECT_EQ(t.blockKind(2, 0), VisibilityTable::BlockKind::Visible);
  EXPECT_EQ(t.blockKind(0, 3), VisibilityTable::BlockKind::OtherUniform);
  EXPECT_EQ(t.blockKind(4, 0), VisibilityTable::BlockKind::Stored);
  const VisibilityTable::BlockCounts c = t.blockCounts(0);
  EXPECT_EQ(c.hidden, 1u);
  EXPECT_EQ(c.visible, 1u);
  EXPECT_EQ(c.otherUniform, 1u);
  EXPECT_EQ(c.stored, 1u);
  EXPECT_EQ(c.total(), 4u);  // the own block (0, 0) left out
  EXPECT_EQ(t.blockCounts(1).hidden, 4u);
}

TEST(VisibilityTable, ClusterOrderGroupsNearbySpheres) {
  Rng rng(5);
  std::vector<Ball> spheres(1000);
  for (Ball& b : spheres)
    b = {{rng.uniform(0, 20), rng.uniform(0, 10), rng.uniform(0, 3)}, 0.2};
  const std::vector<std::uint32_t> order = clusterOrder(spheres, 16);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k)
    ASSERT_EQ(sorted[k], k);
  // The mean diagonal of a cluster's box, against the same grouping of the input order.
  const auto meanDiagonal = [&](const std::vector<std::uint32_t>& o) {
    double sum = 0;
    int groups = 0;
    for (std::size_t g = 0; g < o.size(); g += 16, ++groups) {
      Vec3 lo = spheres[o[g]].center, hi = lo;
      for (std::size_t k = g; k < std::min(o.size(), g + 16); ++k) {
        const Vec3& c = spheres[o[k]].center;
        lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
        hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
      }
      sum += distance(lo, hi);
    }
    return sum / groups;
  };
  std::vector<std::uint32_t> identity(spheres.size());
  for (std::uint32_t k = 0; k < identity.size(); ++k)
    identity[k] = k;
  const double clustered = meanDiagonal(order), unordered = meanDiagonal(identity);
  std::printf("mean cluster diagonal %.2f m, input order %.2f m\n", clustered, unordered);
  EXPECT_LT(clustered, 0.25 * unordered);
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

// The Hilbert order of the stratified rays: the 4,096 cells of a 16^3 grid get the keys 0 to
// 4,095 once each, and cells with consecutive keys are face neighbours (the curve's defining
// property, checked on every step; a Morton order would jump).
TEST(StratifiedSegments, HilbertIndexWalksFaceNeighbours) {
  constexpr int bits = 4, side = 1 << bits;
  std::vector<std::array<int, 3>> byKey(side * side * side, {-1, -1, -1});
  for (int x = 0; x < side; ++x)
    for (int y = 0; y < side; ++y)
      for (int z = 0; z < side; ++z) {
        const std::uint64_t k = detail::hilbertIndex3(x, y, z, bits);
        ASSERT_LT(k, byKey.size()) << x << " " << y << " " << z;
        ASSERT_EQ(byKey[k][0], -1) << "key " << k << " given twice";
        byKey[k] = {x, y, z};
      }
  for (std::size_t k = 1; k < byKey.size(); ++k) {
    int steps = 0;
    for (int d = 0; d < 3; ++d)
      steps += std::abs(byKey[k][d] - byKey[k - 1][d]);
    ASSERT_EQ(steps, 1) << "keys " << k - 1 << " and " << k;
  }
}

// Every stratified ray on its own is drawn from the same 4,096 points as SegmentSampler's
// (the sorted table is a permutation of them), uniformly over seeds: ray 5 of 40,000 pairs
// lands in the cap x > 0.5 of ball a (5/32 of its volume) and in the inner half-radius ball of
// b (1/8) as often as a uniform point does.
TEST(StratifiedSegments, EachRayIsUniformOverThePointSet) {
  auto sorted = [](auto points) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    });
    return points;
  };
  const auto a = sorted(SegmentSampler::ballPoints()),
             b = sorted(StratifiedSegments::hilbertPoints());
  for (std::size_t k = 0; k < a.size(); ++k)
    ASSERT_TRUE(a[k].x == b[k].x && a[k].y == b[k].y && a[k].z == b[k].z) << k;
  const Ball ba{{1, 2, 3}, 0.5}, bb{{-4, 0, 1}, 2.0};
  int cap = 0, inner = 0;
  constexpr int kSeeds = 40000;
  for (int s = 0; s < kSeeds; ++s) {
    Vec3 pa, pb;
    StratifiedSegments(pairSeed(9, s, s + 1)).segment(5, ba, bb, pa, pb);
    ASSERT_LE(distance(pa, ba.center), ba.radius * (1 + 1e-6));
    ASSERT_LE(distance(pb, bb.center), bb.radius * (1 + 1e-6));
    cap += (pa.x - ba.center.x) / ba.radius > 0.5 ? 1 : 0;
    inner += distance(pb, bb.center) <= 0.5 * bb.radius ? 1 : 0;
  }
  // 4 binomial sigma plus the point set's own 5e-3.
  EXPECT_NEAR(cap / double(kSeeds), 5.0 / 32, 4 * std::sqrt(0.16 * 0.84 / kSeeds) + 5e-3);
  EXPECT_NEAR(inner / double(kSeeds), 0.125, 4 * std::sqrt(0.125 * 0.875 / kSeeds) + 5e-3);
}

// What the stratification is for: on partly visible pairs (two balls seen through the edge of
// a wall, p from about 0.2 to 0.8), the K = 32 estimate's error against brute force is smaller
// with stratified rays than with independent ones, for the same pairs and the same number of
// rays, and its mean is still unbiased. (Measured: an RMS error about 0.7 of the independent
// one's; the test asks for below 0.85. Independent rays give 1 by construction.)
TEST(StratifiedSegments, LowerTheErrorOfPartlyVisiblePairs) {
  TriangleMesh mesh;
  addSquare(mesh, 0.0, 4.0, -4.0);  // the wall x < 0 in the plane z = 0
  const RayScene scene(mesh);
  VisibilityParams independent, stratified;
  independent.earlyStopRays = stratified.earlyStopRays = 0;  // every pair casts K rays
  independent.stratified = false;
  Rng pick(31);
  double seIndependent = 0, seStratified = 0, biasStratified = 0;
  int pairs = 0;
  for (int t = 0; t < 400; ++t) {
    const Ball a{{pick.uniform(-0.6, 0.6), pick.uniform(-1, 1), 1.5}, pick.uniform(0.3, 0.8)};
    const Ball b{{pick.uniform(-0.6, 0.6), pick.uniform(-1, 1), -1.5}, pick.uniform(0.3, 0.8)};
    const double p = bruteVisibility(scene, a, b, 4096, 1000 + t);
    if (p < 0.2 || p > 0.8) continue;
    ++pairs;
    for (std::uint32_t s = 0; s < 8; ++s) {
      const std::uint64_t seed = pairSeed(5, t, s);
      const double vi = pairVisibility(scene, a, b, seed, independent);
      const double vs = pairVisibility(scene, a, b, seed, stratified);
      seIndependent += (vi - p) * (vi - p);
      seStratified += (vs - p) * (vs - p);
      biasStratified += vs - p;
    }
  }
  ASSERT_GE(pairs, 100) << "too few partly visible pairs";
  const double ratio = std::sqrt(seStratified / seIndependent);
  const double bias = biasStratified / (8.0 * pairs);
  std::printf("%d partly visible pairs: RMS error stratified / independent %.3f, bias %.4f\n",
              pairs, ratio, bias);
  EXPECT_LT(ratio, 0.85);
  // Unbiased: the mean error is within 4 standard errors (at most 0.088 / sqrt(8 n) each).
  EXPECT_LT(std::abs(bias), 4 * 0.088 / std::sqrt(8.0 * pairs) + 5e-3);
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
  Roadmap map = buildRoadmap(scene, mesh, params, 0.1, 0, 2);
  // The pair rule alone (the block rule is tested below).
  VisibilityParams pairRule;
  pairRule.blockRays = 0;
  pairRule.seed = params.seed;
  map.visibility = computeVisibility(scene, map.spheres, pairRule, 2);
  map.visibilityRays = pairRule.rays;
  map.earlyStopRays = pairRule.earlyStopRays;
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

// The block rule (docs/visibility.md): on a scene with rooms, every pair either has the pair
// rule's value, ray for ray, or was set by a settled block to 0 or 1; the blocks save rays;
// and each uniform block of two clusters agrees with brute force on its mean (8 pairs of
// the block, 128 exactly uniform rays each): a block at 0 has a mean visibility below 0.05
// and one at 1 above 0.95, for all but 1 % of the blocks (the stated bound gives 3e-6 per
// block at m = 256 rays, plus the brute force's own noise).
TEST(VisibilityBuilder, BlockRuleAgreesWithThePairRuleAndBruteForce) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  SamplerParams params;
  params.rMin = 0.12;
  params.coverage = 0.8;
  params.seed = 4;
  const Roadmap map = buildRoadmap(scene, mesh, params, 0.1, 0, 2);
  const auto n = static_cast<std::uint32_t>(map.spheres.size());
  ASSERT_GT(n, 600u);
  VisibilityParams blockRule, pairRule;
  blockRule.seed = pairRule.seed = 4;
  pairRule.blockRays = 0;
  VisibilityStats bs, ps;
  const VisibilityTable blocks = computeVisibility(scene, map.spheres, blockRule, 2, nullptr, &bs);
  const VisibilityTable pairs = computeVisibility(scene, map.spheres, pairRule, 2, nullptr, &ps);
  std::uint64_t differ = 0;
  double sumError = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const std::uint8_t b = blocks.raw(i, j), p = pairs.raw(i, j);
      if (b == p) continue;
      ++differ;
      sumError += std::abs(b - p) / 255.0;
      ASSERT_TRUE(b == 0 || b == 255)
          << "pair " << i << " " << j << ": " << int(b) << " " << int(p);
    }
  std::printf(
      "%u spheres: block rule %llu rays (%llu of %llu blocks settled, %llu quadrants), pair rule "
      "%llu rays; %llu of %llu pairs differ, mean difference %.2e\n",
      n, static_cast<unsigned long long>(bs.rays),
      static_cast<unsigned long long>(bs.blocksSettled), static_cast<unsigned long long>(bs.blocks),
      static_cast<unsigned long long>(bs.quadrantsSettled),
      static_cast<unsigned long long>(ps.rays), static_cast<unsigned long long>(differ),
      static_cast<unsigned long long>(bs.pairs), sumError / static_cast<double>(bs.pairs));
  EXPECT_GT(bs.blocksSettled, bs.blocks / 4);
  EXPECT_LT(static_cast<double>(bs.rays), 0.6 * static_cast<double>(ps.rays));
  EXPECT_LT(sumError / static_cast<double>(bs.pairs), 2e-3);
  EXPECT_LT(blocks.bytes(), pairs.bytes());

  // Uniform blocks against brute force.
  Rng pick(17);
  int uniform = 0, wrong = 0;
  const auto& order = blocks.order();
  const std::uint32_t c = blocks.clusterCount();
  for (std::uint32_t a = 0; a < c; ++a)
    for (std::uint32_t b = a + 1; b < c; ++b) {
      if (!blocks.blockUniform(a, b)) continue;
      const std::uint32_t rowsUsed = std::min(16u, n - a * 16),
                          colsUsed = std::min(16u, n - b * 16);
      double mean = 0;
      const std::uint32_t i0 = order[a * 16], j0 = order[b * 16];
      for (int k = 0; k < 8; ++k) {
        const std::uint32_t i = order[a * 16 + pick.below(static_cast<int>(rowsUsed))];
        const std::uint32_t j = order[b * 16 + pick.below(static_cast<int>(colsUsed))];
        mean += bruteVisibility(scene, map.spheres[i], map.spheres[j], 128, 7919ULL * i + j) / 8;
      }
      ++uniform;
      const double v = blocks.get(i0, j0);
      if (v == 0.0 ? mean > 0.05 : mean < 0.95) {
        ++wrong;
        std::printf("block %u %u at %.0f: brute-force mean %.3f\n", a, b, v, mean);
      }
    }
  std::printf("%d uniform blocks, %d beyond 0.05 of their value\n", uniform, wrong);
  EXPECT_GT(uniform, 100);
  EXPECT_LE(wrong, std::max(1, uniform / 100));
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
  EXPECT_TRUE(one == two);
  EXPECT_EQ(s1.rays, s2.rays);
  vp.seed = 2;
  const VisibilityTable other = computeVisibility(scene, map.spheres, vp, 2);
  EXPECT_FALSE(one == other);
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
