// Invariants of the roadmap (SPEC 2.1 to 2.3) on every procedural scene and on three real
// scenes, each checked by a method independent of the code under test: brute force over
// all pairs, CGAL's AABB tree for the clearance, a separate random sample for coverage.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>

#include "cgal_distance.h"
#include "vtp/geometry/random_cases.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/portal_graph.h"
#include "vtp/roadmap/sphere_sampler.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"

#ifndef VTP_SCENES_DIR
#define VTP_SCENES_DIR ""
#endif

namespace vtp {
namespace {

// Coarse parameters: a few thousand spheres, well under a second per scene in Release.
SamplerParams coarseParams() {
  SamplerParams p;
  p.rMin = 0.15;
  p.rMax = 2.0;
  p.coverage = 0.7;
  p.seed = 7;
  p.rejectionBudget = 5000;
  return p;
}

struct SceneCase {
  std::string name;  // procedural name or file in VTP_SCENES_DIR
  bool file = false;
};

std::string caseName(const testing::TestParamInfo<SceneCase>& info) {
  std::string n = info.param.name;
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
}

class RoadmapInvariants : public testing::TestWithParam<SceneCase> {
 protected:
  void SetUp() override {
    const SceneCase& c = GetParam();
    if (c.file) {
      const std::string path = std::string(VTP_SCENES_DIR) + "/" + c.name;
      if (!std::filesystem::exists(path)) GTEST_SKIP() << "missing " << path;
      mesh_ = loadScene(path);
    } else {
      mesh_ = makeProceduralScene(c.name, 1);
    }
    scene_ = std::make_unique<RayScene>(mesh_);
    map_ = buildRoadmap(*scene_, mesh_, coarseParams(), 0.1, 0, 2);
    ASSERT_GT(map_.spheres.size(), 10u);
  }
  TriangleMesh mesh_;
  std::unique_ptr<RayScene> scene_;
  Roadmap map_;
};

TEST_P(RoadmapInvariants, RadiiWithinBoundsAndNoSphereContainsAnotherCenter) {
  const SamplerParams p = coarseParams();
  const auto& s = map_.spheres;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s[i].radius, p.rMin);
    EXPECT_LE(s[i].radius, p.rMax);
    EXPECT_TRUE(map_.domain.contains(s[i].center));
  }
  // Brute force over all ordered pairs.
  std::size_t violations = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j)
      if (i != j && distance(s[i].center, s[j].center) <= s[i].radius) ++violations;
  EXPECT_EQ(violations, 0u);
}

TEST_P(RoadmapInvariants, EverySphereIsClearOfGeometryByCgal) {
  const std::vector<double> d = oracle::cgalDistances(mesh_, map_.spheres);
  std::size_t worst = 0;
  double worstGap = std::numeric_limits<double>::infinity();
  // Usable balls (SPEC 2.0): every point of one is at least rc_b from the geometry.
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double gap = d[i] - map_.cameraRadius - map_.spheres[i].radius;
    if (gap < worstGap) {
      worstGap = gap;
      worst = i;
    }
  }
  // The radius plus rc_b never exceeds the exact distance (the clearance margin of 1e-7 of
  // the domain's diagonal keeps the gap positive).
  EXPECT_GT(worstGap, 0.0) << "sphere " << worst << " radius " << map_.spheres[worst].radius
                           << " distance " << d[worst] << " rc_b " << map_.cameraRadius;
  // Tight too: the nearest sphere limited by the geometry touches it within 1e-3.
  EXPECT_LT(worstGap, 1e-3);
  // No center inside solid geometry.
  for (const Ball& b : map_.spheres)
    EXPECT_FALSE(scene_->inside(b.center));
}

TEST_P(RoadmapInvariants, PortalsAreTheIntersectionCirclesOfTheirSpheres) {
  const auto& s = map_.spheres;
  std::set<std::pair<std::uint32_t, std::uint32_t>> have;
  for (const Portal& p : map_.portals) {
    ASSERT_LT(p.sphereA, p.sphereB);
    const Ball& a = s[p.sphereA];
    const Ball& b = s[p.sphereB];
    // Independent formulas: the circle's points lie on both spheres; center on the axis.
    const Vec3 n = normalized(b.center - a.center);
    EXPECT_NEAR(length(p.disk.normal - n), 0.0, 1e-12);
    EXPECT_NEAR(length(cross(p.disk.center - a.center, n)), 0.0, 1e-9);
    const Vec3 rim = p.disk.center + anyPerpendicular(p.disk.normal) * p.disk.radius;
    EXPECT_NEAR(distance(rim, a.center), a.radius, 1e-9);
    EXPECT_NEAR(distance(rim, b.center), b.radius, 1e-9);
    EXPECT_GT(p.disk.radius, 0.0);
    have.insert({p.sphereA, p.sphereB});
  }
  EXPECT_EQ(have.size(), map_.portals.size()) << "duplicate portals";
  // Complete: every overlapping pair of usable balls has its portal (no width filter: the
  // usable balls already keep rc_b).
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      const double d = distance(s[i].center, s[j].center);
      if (d >= s[i].radius + s[j].radius) continue;
      const double x = (d * d + s[i].radius * s[i].radius - s[j].radius * s[j].radius) / (2 * d);
      const double r = std::sqrt(std::max(0.0, s[i].radius * s[i].radius - x * x));
      if (r > 1e-12) {
        EXPECT_TRUE(have.count({i, j})) << i << " " << j;
      }
    }
}

TEST_P(RoadmapInvariants, EdgesJoinPortalsOfASharedSphereAndComponentsAreConnected) {
  std::map<std::uint32_t, std::size_t> degree;
  for (const Portal& p : map_.portals) {
    ++degree[p.sphereA];
    ++degree[p.sphereB];
  }
  std::size_t expected = 0;
  for (const auto& [sphere, d] : degree)
    expected += d * (d - 1) / 2;
  EXPECT_EQ(map_.edges.size(), expected);
  for (const GraphEdge& e : map_.edges) {
    const Portal& a = map_.portals[e.portalA];
    const Portal& b = map_.portals[e.portalB];
    EXPECT_TRUE(a.sphereA == e.sphere || a.sphereB == e.sphere);
    EXPECT_TRUE(b.sphereA == e.sphere || b.sphereB == e.sphere);
    EXPECT_NEAR(e.length, distance(a.disk.center, b.disk.center), 1e-12);
    EXPECT_EQ(map_.component[e.portalA], map_.component[e.portalB]);
  }
  // Components by breadth-first search.
  std::vector<std::vector<std::uint32_t>> adj(map_.portals.size());
  for (const GraphEdge& e : map_.edges) {
    adj[e.portalA].push_back(e.portalB);
    adj[e.portalB].push_back(e.portalA);
  }
  std::vector<int> seen(map_.portals.size(), -1);
  int count = 0;
  for (std::uint32_t p = 0; p < seen.size(); ++p) {
    if (seen[p] >= 0) continue;
    std::vector<std::uint32_t> stack{p};
    seen[p] = count;
    while (!stack.empty()) {
      const std::uint32_t q = stack.back();
      stack.pop_back();
      for (const std::uint32_t r : adj[q])
        if (seen[r] < 0) {
          seen[r] = count;
          stack.push_back(r);
        }
    }
    ++count;
  }
  EXPECT_EQ(map_.componentCount, static_cast<std::uint32_t>(count));
}

TEST_P(RoadmapInvariants, CoverageMeetsTheTargetByAnIndependentSample) {
  ASSERT_EQ(map_.counts.stop, SamplerCounts::StopReason::Coverage);
  // The test's own generator (not the sampler's streams): 40,000 uniform domain points.
  Rng rng(0x7e57c0de);
  const Vec3 lo = map_.domain.lo, size = map_.domain.size();
  int freePoints = 0, covered = 0;
  for (int k = 0; k < 40000; ++k) {
    const Vec3 p{lo.x + rng.uniform() * size.x, lo.y + rng.uniform() * size.y,
                 lo.z + rng.uniform() * size.z};
    // The free configuration space: outside geometry and at least rc_b from it (CGAL-free
    // here: the scene's own exact point distance).
    if (scene_->inside(p) || scene_->distanceToGeometry(p, map_.cameraRadius) < map_.cameraRadius)
      continue;
    ++freePoints;
    for (const Ball& b : map_.spheres)
      if (contains(b, p)) {
        ++covered;
        break;
      }
  }
  const double c = static_cast<double>(covered) / freePoints;
  const double target = coarseParams().coverage;
  // The sampler stops once its 20,000-point estimate reaches the target, so the true
  // coverage is at least target - 4 sigma of that estimate; this sample adds its own.
  const double sigma = std::sqrt(target * (1 - target) / coarseParams().coverageSamples +
                                 target * (1 - target) / freePoints);
  EXPECT_GE(c, target - 4 * sigma) << "independent coverage " << c;
  // The roadmap's reported (stream 2) estimate agrees with this one.
  EXPECT_NEAR(map_.coverage, c, 4 * sigma * std::sqrt(2.0));
}

INSTANTIATE_TEST_SUITE_P(Procedural, RoadmapInvariants,
                         testing::Values(SceneCase{"city"}, SceneCase{"maze"}, SceneCase{"pillars"},
                                         SceneCase{"rooms"}),
                         caseName);
INSTANTIATE_TEST_SUITE_P(Real, RoadmapInvariants,
                         testing::Values(SceneCase{"willowgarage_office.dae", true},
                                         SceneCase{"small_house_walls.dae", true},
                                         SceneCase{"hospital_floor1_walls.dae", true}),
                         caseName);

// --- determinism ------------------------------------------------------------------------

TEST(RoadmapDeterminism, SameBytesForOneAndTwoThreads) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 3);
  const RayScene scene(mesh);
  SamplerParams p = coarseParams();
  const Roadmap one = buildRoadmap(scene, mesh, p, 0.1, 8, 1);
  const Roadmap two = buildRoadmap(scene, mesh, p, 0.1, 8, 2);
  EXPECT_EQ(one.spheres.size(), two.spheres.size());
  EXPECT_TRUE(encodeRoadmap(one) == encodeRoadmap(two));
  // Another seed gives another roadmap.
  p.seed = 8;
  const Roadmap other = buildRoadmap(scene, mesh, p, 0.1, 0, 2);
  EXPECT_NE(other.spheres.front().center, one.spheres.front().center);
}

TEST(RoadmapRecords, InsertionRecordsReplayTheSampler) {
  const TriangleMesh mesh = makeProceduralScene("pillars", 1);
  const RayScene scene(mesh);
  const Roadmap map = buildRoadmap(scene, mesh, coarseParams(), 0.1, 0, 2);
  ASSERT_EQ(map.insertions.size(), map.spheres.size());
  const Vec3 shift = r3Shift(coarseParams().seed);
  std::uint64_t rejected = 0;
  for (std::size_t k = 0; k < map.spheres.size(); ++k) {
    const SphereInsertion& s = map.insertions[k];
    if (k > 0) {
      EXPECT_GT(s.candidate, map.insertions[k - 1].candidate);
    }
    // The sphere's center is its candidate point.
    const Vec3 u = r3Point(s.candidate, shift);
    const Vec3 p = map.domain.lo + Vec3{u.x * map.domain.size().x, u.y * map.domain.size().y,
                                        u.z * map.domain.size().z};
    EXPECT_NEAR(distance(p, map.spheres[k].center), 0.0, 1e-12);
    rejected += s.rejectedBefore;
    if (k > 0) {
      EXPECT_GE(s.coverageEstimate, map.insertions[k - 1].coverageEstimate);
    }
  }
  const SamplerCounts& c = map.counts;
  EXPECT_EQ(c.insideSphere + c.insideGeometry + c.tooSmall, c.candidates - map.spheres.size());
  EXPECT_EQ(rejected + map.spheres.size(), map.insertions.back().candidate + 1);
  EXPECT_GE(map.stoppingCoverage, coarseParams().coverage);
}

TEST(RoadmapSampler, R3PointsAreInTheUnitCubeAndWellSpread) {
  const Vec3 shift = r3Shift(1);
  // 4096 points in 8 x 8 x 8 cells: 8 each on average; i.i.d. uniform points would give
  // counts from about 0 to 18, the low-discrepancy sequence stays within 3 to 14.
  std::vector<int> cells(512, 0);
  for (std::uint64_t n = 0; n < 4096; ++n) {
    const Vec3 u = r3Point(n, shift);
    ASSERT_GE(u.x, 0.0);
    ASSERT_LT(u.x, 1.0);
    ASSERT_GE(u.y, 0.0);
    ASSERT_LT(u.y, 1.0);
    ASSERT_GE(u.z, 0.0);
    ASSERT_LT(u.z, 1.0);
    ++cells[static_cast<int>(u.x * 8) * 64 + static_cast<int>(u.y * 8) * 8 +
            static_cast<int>(u.z * 8)];
  }
  const auto [mn, mx] = std::minmax_element(cells.begin(), cells.end());
  EXPECT_GE(*mn, 3);
  EXPECT_LE(*mx, 14);
}

TEST(RoadmapSampler, CancelThrows) {
  const TriangleMesh mesh = makeProceduralScene("maze", 1);
  const RayScene scene(mesh);
  std::atomic<bool> cancel{true};
  Progress progress;
  progress.cancel = &cancel;
  EXPECT_THROW(buildRoadmap(scene, mesh, coarseParams(), 0.1, 8, 2, &progress), BuildCancelled);
}

TEST(RoadmapSampler, ProgressReachesOneForEveryStage) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  std::map<std::string, double> last;
  Progress progress;
  progress.report = [&](double f, std::string_view stage) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    last[std::string(stage)] = f;
  };
  buildRoadmap(scene, mesh, coarseParams(), 0.1, 4, 2, &progress);
  for (const char* stage : {"spheres", "portals", "graph", "visibility"})
    EXPECT_EQ(last[stage], 1.0) << stage;
}

// --- portals and components on hand-made cases -----------------------------------------

TEST(PortalGraph, IntersectionCircleCases) {
  // Two unit spheres 1 apart: the plane halfway, radius sqrt(1 - 1/4).
  const auto d = intersectionCircle({{0, 0, 0}, 1}, {{1, 0, 0}, 1});
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->center.x, 0.5, 1e-15);
  EXPECT_NEAR(d->radius, std::sqrt(0.75), 1e-15);
  EXPECT_EQ(d->normal, (Vec3{1, 0, 0}));
  // Touching, disjoint, concentric, nested: no circle.
  EXPECT_FALSE(intersectionCircle({{0, 0, 0}, 1}, {{2, 0, 0}, 1}));
  EXPECT_FALSE(intersectionCircle({{0, 0, 0}, 1}, {{3, 0, 0}, 1}));
  EXPECT_FALSE(intersectionCircle({{0, 0, 0}, 1}, {{0, 0, 0}, 1}));
  EXPECT_FALSE(intersectionCircle({{0, 0, 0}, 2}, {{0.5, 0, 0}, 1}));
  // Camera radius filter.
  const std::vector<Ball> s = {{{0, 0, 0}, 1}, {{1.9, 0, 0}, 1}, {{3.0, 0, 0}, 1}};
  EXPECT_EQ(computePortals(s, 0.0).size(), 2u);
  EXPECT_EQ(computePortals(s, 0.5).size(), 1u);  // the 1.9-apart circle is narrow
}

TEST(PortalGraph, PortalsAcrossRadiusScales) {
  // A big sphere among many small ones: every overlapping pair is found once.
  std::vector<Ball> s = {{{0, 0, 0}, 2.0}};
  Rng rng(5);
  for (int k = 0; k < 400; ++k)
    s.push_back({rng.inBall(3.0), rng.uniform(0.05, 0.4)});
  std::size_t brute = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (intersectionCircle(s[i], s[j])) ++brute;
  EXPECT_EQ(computePortals(s, 0.0).size(), brute);
}

TEST(PortalGraph, ComponentsOfAHandMadeGraph) {
  const std::vector<GraphEdge> edges = {{0, 1, 0, 1}, {1, 2, 0, 1}, {3, 4, 0, 1}};
  std::vector<std::uint32_t> comp;
  EXPECT_EQ(connectedComponents(6, edges, comp), 3u);
  EXPECT_EQ(comp, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 2}));
}

}  // namespace
}  // namespace vtp
