// Smoothing (SPEC 4, thesis ch. 5): the disk minimiser against brute force, regular
// smoothing on constructed paths, obstacle and frustum checks, subDivide's frozen points and
// depth cap, the thesis's cases 1 to 3, and clearance on a procedural scene's roadmap.

#include "vtp/smoothing/smoother.h"
#include "disk_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/smoothing/smoothing_replay.h"

namespace vtp {
namespace {

double pathLength(const std::vector<Vec3>& p) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k)
    l += distance(p[k - 1], p[k]);
  return l;
}

std::vector<Vec3> points(const CoarsePath& c) {
  std::vector<Vec3> out;
  for (const PathNode& n : c.nodes)
    out.push_back(n.point);
  return out;
}

bool chainMeets(const std::vector<Vec3>& p, const Ball& b) {
  for (std::size_t k = 1; k < p.size(); ++k)
    if (intersects(Segment{p[k - 1], p[k]}, b)) return true;
  return false;
}

double coveredLength(const std::vector<Vec3>& p, const std::vector<ShadowFrustum>& frusta) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const Segment s{p[k - 1], p[k]};
    l += coveredFraction(frusta, s).fraction * distance(s.a, s.b);
  }
  return l;
}

using testing_support::diskPath;

// Every point owned by an inner node lies in that node's disk (points inserted by subDivide
// below depth 1 lie between the disks).
void expectInDisks(const CoarsePath& c, const SmoothedPath& s) {
  ASSERT_EQ(s.points.size(), s.owner.size());
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const PathNode& n = c.nodes[static_cast<std::size_t>(s.owner[k])];
    if (s.frozen[k]) {
      EXPECT_TRUE(isFinite(s.points[k]));
    } else if (n.disk) {
      EXPECT_LE(distance(*n.disk, s.points[k]), 1e-9) << "point " << k;
    } else {
      EXPECT_EQ(s.points[k], n.point);
    }
  }
  EXPECT_EQ(s.points.front(), c.nodes.front().point);
  EXPECT_EQ(s.points.back(), c.nodes.back().point);
}

TEST(MinimiseOnDisk, CrossingSegmentGivesTheCrossing) {
  const Disk d{{0, 0, 0}, {1, 0, 0}, 1.0};
  const Vec3 x = minimiseOnDisk(d, {-1, 0.2, 0.1}, {1, 0.4, -0.3});
  EXPECT_NEAR(distance(x, Vec3{0, 0.3, -0.1}), 0.0, 1e-12);
}

TEST(MinimiseOnDisk, SameSideUsesTheMirror) {
  const Disk d{{0, 0, 0}, {1, 0, 0}, 1.0};
  // a and b at heights 1 and 3: the mirror path crosses at 1/4 of the way.
  const Vec3 x = minimiseOnDisk(d, {1, 0, 0}, {3, 0.8, 0});
  EXPECT_NEAR(distance(x, Vec3{0, 0.2, 0}), 0.0, 1e-12);
}

TEST(MinimiseOnDisk, AgainstDenseSampling) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 300; ++k) {
    SCOPED_TRACE(k);
    const Disk d{
        {u(rng) * 0.1, 0, 0}, normalized(Vec3{u(rng), u(rng), u(rng)}), 0.5 + 0.1 * (k % 7)};
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    const Vec3 x = minimiseOnDisk(d, a, b);
    EXPECT_LE(distance(d, x), 1e-9);
    const double got = distance(a, x) + distance(x, b);
    // Oracle: a polar grid over the disk.
    const Vec3 e1 = anyPerpendicular(d.normal), e2 = cross(d.normal, e1);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 60; ++i) {
      for (int j = 0; j < 360; ++j) {
        const double r = d.radius * i / 60.0, t = j * 3.14159265358979 / 180.0;
        const Vec3 p = d.center + (e1 * std::cos(t) + e2 * std::sin(t)) * r;
        best = std::min(best, distance(a, p) + distance(p, b));
      }
    }
    EXPECT_LE(got, best + 1e-9);
  }
}

TEST(Smoothing, StraightCorridorStaysStraightAndConverges) {
  const CoarsePath c = diskPath({0, 0, 0}, {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {4, 0, 0}, 0.5);
  SmoothingContext ctx;
  SmoothingParams params;
  params.allowSkips = false;
  const SmoothedPath s = smoothPath(c, ctx, params);
  EXPECT_LE(pathLength(s.points), pathLength(points(c)) + 1e-12);
  EXPECT_NEAR(pathLength(s.points), 4.0, 1e-12);
  EXPECT_LT(s.iterations, params.maxIterations);
  expectInDisks(c, s);
}

TEST(Smoothing, ZigZagGetsShorterWithinTheDisks) {
  const CoarsePath c = diskPath(
      {0, 0, 0}, {{1, 0.6, 0}, {2, -0.6, 0.2}, {3, 0.6, -0.3}, {4, -0.6, 0}}, {5, 0.3, 0}, 0.8);
  SmoothingContext ctx;
  SmoothingParams params;
  params.allowSkips = false;
  params.threshold = 1e-9;
  params.maxIterations = 200;
  SmoothingRecord record;
  const SmoothedPath s = smoothPath(c, ctx, params, &record);
  const double before = pathLength(points(c)), after = pathLength(s.points);
  EXPECT_LT(after, before - 0.5);
  // The disks all allow the straight line from start to goal.
  EXPECT_NEAR(after, distance(Vec3{0, 0, 0}, Vec3{5, 0.3, 0}), 1e-6);
  EXPECT_LT(s.iterations, params.maxIterations);
  expectInDisks(c, s);
  // The record has one snapshot per iteration, each no longer than the one before.
  ASSERT_EQ(record.iterations.size(), static_cast<std::size_t>(s.iterations));
  double last = before;
  for (const auto& snap : record.iterations) {
    EXPECT_LE(pathLength(snap), last + 1e-12);
    last = pathLength(snap);
  }
}

TEST(Smoothing, SkipsJoinNeighboursWhenFree) {
  const CoarsePath c =
      diskPath({0, 0, 0}, {{1, 0.6, 0}, {2, -0.6, 0.2}, {3, 0.6, -0.3}}, {4, 2.0, 0}, 0.3);
  SmoothingContext ctx;
  const SmoothedPath s = smoothPath(c, ctx);
  EXPECT_EQ(s.points.size(), 2u);  // nothing constrains: start to goal
  EXPECT_NEAR(pathLength(s.points), distance(Vec3{0, 0, 0}, Vec3{4, 2, 0}), 1e-12);
}

TEST(Smoothing, NoSegmentMeetsTheInflatedObstacle) {
  // The coarse path passes above an obstacle on the straight line.
  const CoarsePath c = diskPath(
      {0, 0, 0}, {{1, 0.5, 0}, {2, 0.8, 0}, {3, 0.8, 0}, {4, 0.8, 0}, {5, 0.5, 0}}, {6, 0, 0}, 1.0);
  SmoothingContext ctx;
  const Ball obstacle = inflated(Ball{{3, 0, 0}, 0.3}, ctx.cameraRadius);
  ctx.obstacles = {obstacle};
  ASSERT_FALSE(chainMeets(points(c), obstacle));
  for (const bool skips : {false, true}) {
    SmoothingParams params;
    params.allowSkips = skips;
    params.maxIterations = 200;
    const SmoothedPath s = smoothPath(c, ctx, params);
    EXPECT_FALSE(chainMeets(s.points, obstacle)) << skips;
    EXPECT_LT(pathLength(s.points), pathLength(points(c)));
    expectInDisks(c, s);
  }
}

// Focus below, an obstacle between, its frustum crossing the straight line at x = 3.
struct FrustumFixture : testing::Test {
  FrustumFixture() {
    ctx.focus = {3, -3, 0};
    const Ball o{{3, -1.5, 0}, 0.3};
    ctx.obstacles = {inflated(o, ctx.cameraRadius)};
    ctx.frusta = {*makeShadowFrustum(ctx.focus, o)};
    coarse = diskPath({0, 0, 0}, {{1, 0, 0}, {2, 0, 0.5}, {3, 0, 0.9}, {4, 0, 0.5}, {5, 0, 0}},
                      {6, 0, 0}, 1.0);
  }
  SmoothingContext ctx;
  CoarsePath coarse;
};

TEST_F(FrustumFixture, CoarsePathAvoidsTheFrustum) {
  EXPECT_NEAR(coveredLength(points(coarse), ctx.frusta), 0.0, 1e-12);
  EXPECT_GT(coveredLength({{0, 0, 0}, {6, 0, 0}}, ctx.frusta), 1.0);
}

TEST_F(FrustumFixture, SubDivideInsertsFrozenPointsAndNeverRaisesCoverage) {
  SmoothingParams params;
  params.threshold = 1e-12;
  params.maxIterations = 30;
  SmoothingRecord record;
  const SmoothedPath s = smoothPath(coarse, ctx, params, &record);
  EXPECT_GT(s.subdivisions, 0);
  // Each accepted subDivide may add at most adaptedFrustumSlack of covered length.
  const double covered = coveredLength(s.points, ctx.frusta);
  EXPECT_LE(covered, coveredLength(points(coarse), ctx.frusta) +
                         s.subdivisions * params.adaptedFrustumSlack + 1e-9);
  EXPECT_FALSE(chainMeets(s.points, ctx.obstacles[0]));
  EXPECT_LT(pathLength(s.points), pathLength(points(coarse)));
  expectInDisks(coarse, s);

  // Frozen points: once in a snapshot, in every later snapshot at the same position.
  int frozen = 0, longLived = 0;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    if (!s.frozen[k]) continue;
    ++frozen;
    const Vec3 p = s.points[k];
    std::size_t first = record.iterations.size();
    for (std::size_t it = 0; it < record.iterations.size(); ++it) {
      const auto& snap = record.iterations[it];
      const bool has = std::find(snap.begin(), snap.end(), p) != snap.end();
      if (has && first == record.iterations.size()) first = it;
      if (first < it) {
        EXPECT_TRUE(has) << "frozen point lost in iteration " << it;
      }
    }
    if (first + 1 < record.iterations.size()) ++longLived;
  }
  EXPECT_GT(frozen, 0);
  EXPECT_GT(longLived, 0);  // further iterations ran after the insertion
  // Frozen points are never the subject of a later move or skip.
  for (const auto& step : record.steps) {
    if (step.kind == SmoothingRecord::Step::Kind::SubDivide) continue;
    for (std::size_t k = 0; k < s.points.size(); ++k)
      if (s.frozen[k]) {
        EXPECT_NE(step.before, s.points[k]);
      }
  }
  std::printf(
      "subDivide: %d accepted, %d frozen points, %zu steps, %d iterations, "
      "length %.4f -> %.4f\n",
      s.subdivisions, frozen, record.steps.size(), s.iterations, pathLength(points(coarse)),
      pathLength(s.points));
}

TEST_F(FrustumFixture, SubDivideDepthIsCapped) {
  for (const int cap : {1, 2, 3}) {
    SmoothingParams params;
    params.subdivideDepth = cap;
    params.subdivideMinLength = 1e-9;
    SmoothingRecord record;
    const SmoothedPath s = smoothPath(coarse, ctx, params, &record);
    int calls = 0;
    for (const auto& step : record.steps) {
      if (step.kind != SmoothingRecord::Step::Kind::SubDivide) continue;
      ++calls;
      EXPECT_GE(step.depth, 1);
      EXPECT_LE(step.depth, cap);
    }
    EXPECT_GT(calls, 0);
    // A subDivide of depth cap yields at most 2^cap - 1 points per adapted node.
    int run = 0, longest = 0;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      run = s.frozen[k] && k > 0 && s.frozen[k - 1] && s.owner[k] == s.owner[k - 1] ? run + 1
            : s.frozen[k]                                                           ? 1
                                                                                    : 0;
      longest = std::max(longest, run);
    }
    EXPECT_LE(longest, (1 << cap) - 1);
  }
}

// Cases 1 to 3: a neighbour of the smoothed node inside the frustum.
TEST_F(FrustumFixture, SpecialCasesKeepTheObstacleCheck) {
  const Ball& obstacle = ctx.obstacles[0];
  // Around the obstacle on disks with normal +y; start inside the frustum behind it (case 2),
  // goal between obstacle and focus.
  const auto around = [](const Vec3& s, const Vec3& g, bool reverse) {
    CoarsePath c;
    std::vector<PathNode> inner;
    for (const double y : {-1.0, -1.5, -2.0})
      inner.push_back({{3.6, y, 0}, 0, Disk{{3.6, y, 0}, {0, 1, 0}, 0.5}, kNoIndex});
    if (reverse) std::reverse(inner.begin(), inner.end());
    c.nodes.push_back({s, kNoIndex, std::nullopt, kNoIndex});
    c.nodes.insert(c.nodes.end(), inner.begin(), inner.end());
    c.nodes.push_back({g, kNoIndex, std::nullopt, kNoIndex});
    return c;
  };
  const Vec3 behind{3, -0.5, 0}, front{3, -2.5, 0};
  ASSERT_TRUE(contains(ctx.frusta[0], behind));
  ASSERT_FALSE(contains(ctx.frusta[0], front));
  for (const bool reverse : {false, true}) {
    const CoarsePath c = reverse ? around(front, behind, true) : around(behind, front, false);
    ASSERT_FALSE(chainMeets(points(c), obstacle));
    SmoothingRecord record;
    const SmoothedPath s = smoothPath(c, ctx, {}, &record);
    EXPECT_FALSE(chainMeets(s.points, obstacle)) << reverse;
    EXPECT_LE(pathLength(s.points), pathLength(points(c)) + 1e-12);
    expectInDisks(c, s);
  }
  // Case 1: both neighbours inside the frustum, a second obstacle in the shadow between them.
  SmoothingContext ctx2 = ctx;
  const Ball inner = inflated(Ball{{3, 1.0, 0}, 0.1}, ctx.cameraRadius);
  ctx2.obstacles.push_back(inner);
  CoarsePath c;
  c.nodes.push_back({{3, 0.5, 0}, kNoIndex, std::nullopt, kNoIndex});
  c.nodes.push_back({{3.5, 1.0, 0}, 0, Disk{{3.5, 1.0, 0}, {0, 1, 0}, 0.3}, kNoIndex});
  c.nodes.push_back({{3, 1.5, 0}, kNoIndex, std::nullopt, kNoIndex});
  ASSERT_TRUE(contains(ctx.frusta[0], c.nodes.front().point));
  ASSERT_TRUE(contains(ctx.frusta[0], c.nodes.back().point));
  ASSERT_FALSE(chainMeets(points(c), inner));
  const SmoothedPath s = smoothPath(c, ctx2);
  EXPECT_EQ(s.points.size(), 3u);  // the skip would meet the inner obstacle
  EXPECT_FALSE(chainMeets(s.points, inner));
  EXPECT_LT(pathLength(s.points), pathLength(points(c)));
  expectInDisks(c, s);
}

TEST(Smoothing, DegeneratePaths) {
  SmoothingContext ctx;
  CoarsePath empty;
  EXPECT_TRUE(smoothPath(empty, ctx).points.empty());
  CoarsePath two;
  two.nodes.push_back({{0, 0, 0}, kNoIndex, std::nullopt, kNoIndex});
  two.nodes.push_back({{1, 0, 0}, kNoIndex, std::nullopt, kNoIndex});
  EXPECT_EQ(smoothPath(two, ctx).points.size(), 2u);
  // Zero-radius disks and coincident points.
  const CoarsePath c = diskPath({0, 0, 0}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, {1, 0, 0}, 0.0);
  const SmoothedPath s = smoothPath(c, ctx);
  for (const Vec3& p : s.points)
    EXPECT_TRUE(isFinite(p));
}

// A roadmap on the procedural maze: coarse paths by BFS over the portal graph.
class MazeSmoothing : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new TriangleMesh(makeProceduralScene("maze", 1));
    scene_ = new RayScene(*mesh_);
    SamplerParams p;
    p.rMin = 0.15;
    p.rMax = 2.0;
    p.coverage = 0.7;
    p.seed = 7;
    p.rejectionBudget = 5000;
    map_ = new Roadmap(buildRoadmap(*scene_, *mesh_, p, kRc, 16, 2));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete scene_;
    delete mesh_;
  }

  // BFS over portals from `from` to `to`; start and goal are points inside the first and
  // last edges' spheres (the portal centers moved half-way to the sphere center).
  static std::optional<CoarsePath> bfs(std::uint32_t from, std::uint32_t to) {
    const Roadmap& m = *map_;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> adj(m.portals.size());
    for (const GraphEdge& e : m.edges) {
      adj[e.portalA].push_back({e.portalB, e.sphere});
      adj[e.portalB].push_back({e.portalA, e.sphere});
    }
    std::vector<std::uint32_t> parent(m.portals.size(), kNoIndex), via(m.portals.size());
    std::deque<std::uint32_t> open{from};
    parent[from] = from;
    while (!open.empty()) {
      const std::uint32_t p = open.front();
      open.pop_front();
      if (p == to) break;
      for (const auto& [q, s] : adj[p]) {
        if (parent[q] != kNoIndex) continue;
        parent[q] = p;
        via[q] = s;
        open.push_back(q);
      }
    }
    if (parent[to] == kNoIndex) return std::nullopt;
    std::vector<std::uint32_t> portals{to}, spheres;
    for (std::uint32_t p = to; p != from; p = parent[p]) {
      spheres.push_back(via[p]);
      portals.push_back(parent[p]);
    }
    std::reverse(portals.begin(), portals.end());
    std::reverse(spheres.begin(), spheres.end());
    if (portals.size() < 3) return std::nullopt;
    CoarsePath c;
    const Portal& first = m.portals[portals.front()];
    const Portal& last = m.portals[portals.back()];
    // Start in the first portal's sphere that is not the first edge's, goal likewise.
    const std::uint32_t s0 = first.sphereA == spheres.front() ? first.sphereB : first.sphereA;
    const std::uint32_t s1 = last.sphereA == spheres.back() ? last.sphereB : last.sphereA;
    c.nodes.push_back({m.spheres[s0].center, kNoIndex, std::nullopt, s0});
    for (std::size_t k = 0; k < portals.size(); ++k) {
      const Portal& p = m.portals[portals[k]];
      c.nodes.push_back({p.disk.center, portals[k], p.disk, k < spheres.size() ? spheres[k] : s1});
    }
    c.nodes.push_back({m.spheres[s1].center, kNoIndex, std::nullopt, kNoIndex});
    return c;
  }

  // The maze query around a coarse path: the focus in its middle sphere, up to six obstacles
  // (inflated by rc) near the path but clear of it and of the focus, with their frusta.
  static SmoothingContext contextNear(const CoarsePath& coarse, std::mt19937_64& rng) {
    const Roadmap& m = *map_;
    const std::vector<Vec3> before = points(coarse);
    SmoothingContext ctx;
    ctx.roadmap = &m;
    ctx.scene = scene_;
    ctx.cameraRadius = kRc;
    ctx.focus = m.spheres[coarse.nodes[coarse.nodes.size() / 2].sphereToNext].center;
    std::uniform_real_distribution<double> off(-1.0, 1.0);
    for (int k = 0; k < 6; ++k) {
      const Vec3 at = before[1 + (k * 7) % (before.size() - 2)];
      const Ball o{at + Vec3{off(rng), off(rng) * 0.3, off(rng)}, 0.2};
      const Ball big = inflated(o, kRc);
      if (chainMeets(before, big) || contains(big, ctx.focus)) continue;
      ctx.obstacles.push_back(big);
      if (auto f = makeShadowFrustum(ctx.focus, o)) ctx.frusta.push_back(*f);
    }
    return ctx;
  }

  // Smallest distance to the geometry, sampled every 5 mm.
  static double clearance(const std::vector<Vec3>& p) {
    double c = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < p.size(); ++k) {
      const int n = std::max(1, static_cast<int>(distance(p[k - 1], p[k]) / 0.005));
      for (int q = 0; q <= n; ++q)
        c = std::min(c, scene_->distanceToGeometry(lerp(p[k - 1], p[k], q / double(n)), 10.0));
    }
    return c;
  }

  static constexpr double kRc = 0.1;
  static TriangleMesh* mesh_;
  static RayScene* scene_;
  static Roadmap* map_;
};
TriangleMesh* MazeSmoothing::mesh_ = nullptr;
RayScene* MazeSmoothing::scene_ = nullptr;
Roadmap* MazeSmoothing::map_ = nullptr;

TEST_F(MazeSmoothing, KeepsClearanceAndObstaclesAndShortens) {
  const Roadmap& m = *map_;
  ASSERT_GT(m.portals.size(), 50u);
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(m.portals.size() - 1));
  int paths = 0, withObstacles = 0, partialMaps = 0;
  double worstMargin = std::numeric_limits<double>::infinity(), sumRatio = 0.0, sumMs = 0.0;
  for (int attempt = 0; attempt < 200 && paths < 20; ++attempt) {
    const std::uint32_t a = pick(rng), b = pick(rng);
    if (m.component[a] != m.component[b] || a == b) continue;
    const auto coarse = bfs(a, b);
    if (!coarse || coarse->nodes.size() < 6) continue;
    SCOPED_TRACE(testing::Message() << "portals " << a << " -> " << b);
    const std::vector<Vec3> before = points(*coarse);
    const SmoothingContext ctx = contextNear(*coarse, rng);
    withObstacles += ctx.obstacles.empty() ? 0 : 1;
    SmoothingRecord record;
    const SmoothedPath s = smoothPath(*coarse, ctx, {}, &record);
    for (const auto& map : record.maps)
      partialMaps += map.map.visibleFraction() > 0.0 && map.map.visibleFraction() < 1.0 ? 1 : 0;
    ++paths;
    sumMs += s.ms;
    const double cBefore = clearance(before), cAfter = clearance(s.points);
    const double required = std::min(kRc, cBefore);
    worstMargin = std::min(worstMargin, cAfter - required);
    // Every accepted segment is certified at rc (or, below it, at the clearance of what it
    // replaced), so a coarse path clear by rc stays clear by rc; the samples here can only
    // overestimate a clearance.
    if (cBefore >= kRc)
      EXPECT_GE(cAfter, kRc) << "coarse " << cBefore << " smoothed " << cAfter;
    else
      EXPECT_GE(cAfter, cBefore - 2.5e-3) << "coarse " << cBefore << " smoothed " << cAfter;
    for (const Ball& o : ctx.obstacles)
      EXPECT_FALSE(chainMeets(s.points, o));
    EXPECT_LE(pathLength(s.points), pathLength(before) + 1e-9);
    sumRatio += pathLength(s.points) / pathLength(before);
    expectInDisks(*coarse, s);
  }
  ASSERT_GE(paths, 10);
  std::printf(
      "maze: %d paths (%d with obstacles), mean length ratio %.3f, worst clearance "
      "margin %.4f m, %d partial occlusion maps, %.2f ms per smoothing\n",
      paths, withObstacles, sumRatio / paths, worstMargin, partialMaps, sumMs / paths);
}

// The GUI smooths with alwaysMap (every inner node's occlusion map, to show them): the path
// it draws must be the one `vtp plan` reports, smoothed without. Before, alwaysMap also made
// every map restrict its node's moves: the default maze scenario's path was 51.99 m in the
// GUI and 51.464 m in `vtp plan`.
TEST_F(MazeSmoothing, EveryMapShownChangesNoPath) {
  const Roadmap& m = *map_;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(m.portals.size() - 1));
  int paths = 0, moreMaps = 0;
  for (int attempt = 0; attempt < 400 && paths < 30; ++attempt) {
    const std::uint32_t a = pick(rng), b = pick(rng);
    if (m.component[a] != m.component[b] || a == b) continue;
    const auto coarse = bfs(a, b);
    if (!coarse || coarse->nodes.size() < 6) continue;
    SCOPED_TRACE(testing::Message()
                 << "seed 5, attempt " << attempt << ": portals " << a << " -> " << b);
    const SmoothingContext ctx = contextNear(*coarse, rng);
    SmoothingRecord planned, shown;
    const SmoothedPath s = smoothPath(*coarse, ctx, {}, &planned);
    SmoothingParams every;
    every.alwaysMap = true;
    const SmoothedPath g = smoothPath(*coarse, ctx, every, &shown);
    ++paths;
    ASSERT_EQ(g.points.size(), s.points.size());
    for (std::size_t k = 0; k < s.points.size(); ++k)
      EXPECT_EQ(distance(g.points[k], s.points[k]), 0.0) << "point " << k;
    // The record shows a map for every inner node with a disk.
    std::size_t inner = 0;
    for (std::size_t k = 1; k + 1 < coarse->nodes.size(); ++k)
      inner += coarse->nodes[k].disk ? 1 : 0;
    EXPECT_EQ(shown.maps.size(), inner);
    moreMaps += shown.maps.size() > planned.maps.size() ? 1 : 0;
  }
  ASSERT_GE(paths, 20);
  EXPECT_GT(moreMaps, 0);  // else alwaysMap showed nothing more, and this tested nothing
}

// Every move the smoother halved, and every move it rejected, records what refused the whole
// move; checked here at the recorded target, against the path replayed up to that step:
// an obstacle approached deeper (exact segment distances), more length in the frusta, a
// segment closer than rc to the geometry (sampled every millimetre; 1 mm of slack, which
// sampling cannot see below) or outside the domain, or a texel that does not see the focus.
// A halved move lands at old + (target - old) / 2^halvings.
TEST_F(MazeSmoothing, RecordsWhatRefusedEachMove) {
  using Refusal = SmoothingRecord::Step::Refusal;
  const Roadmap& m = *map_;
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(m.portals.size() - 1));
  int checked = 0, halved = 0, paths = 0;
  int byKind[5] = {0, 0, 0, 0, 0};
  for (int attempt = 0; attempt < 200 && paths < 20; ++attempt) {
    const std::uint32_t a = pick(rng), b = pick(rng);
    if (m.component[a] != m.component[b] || a == b) continue;
    const auto coarse = bfs(a, b);
    if (!coarse || coarse->nodes.size() < 6) continue;
    ++paths;
    SCOPED_TRACE(testing::Message() << "portals " << a << " -> " << b << " (seed 99)");
    const SmoothingContext ctx = contextNear(*coarse, rng);
    SmoothingRecord record;
    smoothPath(*coarse, ctx, {}, &record);
    for (std::size_t k = 0; k < record.steps.size(); ++k) {
      const auto& st = record.steps[k];
      const bool isMove = st.kind == SmoothingRecord::Step::Kind::Move;
      const bool isReject = st.kind == SmoothingRecord::Step::Kind::Reject;
      if (!isMove && !isReject) continue;
      if (isMove && st.halvings == 0) {
        EXPECT_EQ(st.refused, Refusal::None);
        EXPECT_LT(distance(st.after, st.target), 1e-12);
        continue;
      }
      ++checked;
      halved += isMove ? 1 : 0;
      ASSERT_NE(st.refused, Refusal::None) << "step " << k;
      ++byKind[static_cast<int>(st.refused)];
      if (isMove) {
        const Vec3 expect = st.before + (st.target - st.before) * std::ldexp(1.0, -st.halvings);
        EXPECT_LT(distance(st.after, expect), 1e-9) << "step " << k;
      }
      const std::vector<Vec3> path = smoothingPathAt(record, static_cast<int>(k));
      ASSERT_GT(st.node, 0);
      ASSERT_LT(static_cast<std::size_t>(st.node) + 1, path.size());
      const Vec3 prev = path[static_cast<std::size_t>(st.node) - 1];
      const Vec3 next = path[static_cast<std::size_t>(st.node) + 1];
      const Vec3 old = path[static_cast<std::size_t>(st.node)];
      ASSERT_LT(distance(old, st.before), 1e-12) << "step " << k;
      const Vec3 t = st.target;
      auto segDist = [](const Vec3& p, const Vec3& q, const Vec3& c) {
        return distance(Segment{p, q}, c);
      };
      switch (st.refused) {
        case Refusal::Obstacle: {
          bool deeper = false;
          for (const Ball& o : ctx.obstacles) {
            const double dNew = std::min(segDist(prev, t, o.center), segDist(t, next, o.center));
            const double dOld =
                std::min(segDist(prev, old, o.center), segDist(old, next, o.center));
            deeper = deeper || (dNew <= o.radius && dNew < dOld);
          }
          EXPECT_TRUE(deeper) << "step " << k << ": no obstacle approached deeper";
          break;
        }
        case Refusal::Shadow: {
          auto covered = [&](const Vec3& p, const Vec3& q) {
            return coveredFraction(ctx.frusta, Segment{p, q}).fraction * distance(p, q);
          };
          EXPECT_GT(covered(prev, t) + covered(t, next), covered(prev, old) + covered(old, next))
              << "step " << k;
          break;
        }
        case Refusal::Clearance: {
          double least = std::numeric_limits<double>::infinity();
          bool outside = false;
          for (const auto& [p, q] : {std::pair{prev, t}, std::pair{t, next}}) {
            const int n = std::max(1, static_cast<int>(distance(p, q) / 0.001));
            for (int i = 0; i <= n; ++i) {
              const Vec3 x = lerp(p, q, i / double(n));
              least = std::min(least, scene_->distanceToGeometry(x, 1.0));
              outside = outside || !m.domain.contains(x);
            }
          }
          EXPECT_TRUE(outside || least < kRc + 1e-3)
              << "step " << k << ": the new segments keep " << least << " m";
          break;
        }
        case Refusal::Texel: {
          const SmoothingRecord::Map* map = nullptr;
          for (const auto& mm : record.maps)
            if (mm.owner == st.owner) map = &mm;
          ASSERT_NE(map, nullptr) << "step " << k;
          const auto texel = map->map.texelAt(t);
          EXPECT_NE(map->map.state(texel.i, texel.j), TexelState::Visible) << "step " << k;
          break;
        }
        case Refusal::None:
          break;
      }
    }
  }
  // The maze's obstacles and walls refuse moves: the check has something to check.
  EXPECT_GT(checked, 10);
  EXPECT_GT(halved, 0);
  std::printf(
      "refused moves: %d (%d halved, then taken); texel %d, obstacle %d, shadow %d, "
      "clearance %d\n",
      checked, halved, byKind[1], byKind[2], byKind[3], byKind[4]);
}

}  // namespace
}  // namespace vtp
