// RayScene: occlusion, batch vs single, distance vs brute force, inside and two-sidedness.
#include "vtp/scene/ray_scene.h"

#include <gtest/gtest.h>
#include <xmmintrin.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "vtp/geometry/triangle_distance.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/scene_loader.h"

namespace vtp {
namespace {

TriangleMesh box(const Vec3& lo, const Vec3& hi) {
  return meshBoxUnion({{lo, hi}});
}

// Independent oracle: point-triangle distance by projection onto the plane when inside,
// else the nearest of the three edges (clamped segment projections).
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return distance(p, a + ab * t);
}
double bruteTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  const Vec3 q = p - n * (dot(p - a, n) / nn);
  // Barycentric inside test for the projection q.
  const bool inside = dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
                      dot(cross(a - c, q - c), n) >= 0;
  if (inside) return distance(p, q);
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}
double bruteDistance(const TriangleMesh& m, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    best = std::min(best,
                    bruteTriangleDistance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  }
  return best;
}

TEST(RayScene, SegmentsThroughAndBesideACube) {
  const RayScene scene(box({-1, -1, -1}, {1, 1, 1}));
  EXPECT_EQ(scene.triangleCount(), 12u);
  EXPECT_TRUE(scene.occluded({-3, 0, 0}, {3, 0, 0}));
  EXPECT_TRUE(scene.occluded({0.2, 0.3, -5}, {0.1, -0.4, 5}));
  EXPECT_FALSE(scene.occluded({-3, 1.5, 0}, {3, 1.5, 0})) << "beside the cube";
  EXPECT_FALSE(scene.occluded({-3, 0, 0}, {-1.5, 0, 0})) << "stops short";
  EXPECT_FALSE(scene.occluded({0, 0, 0}, {0.5, 0, 0})) << "inside, no surface crossed";
  EXPECT_TRUE(scene.occluded({0, 0, 0}, {3, 0, 0})) << "from inside out";
  EXPECT_FALSE(scene.occluded({1, 0, 0}, {3, 0, 0})) << "endpoint on the surface";
  EXPECT_FALSE(scene.occluded({2, 2, 2}, {2, 2, 2})) << "zero length";
  // Far from the origin, where float resolution is coarser: endpoints on faces still do not
  // block themselves; crossings still block.
  const RayScene far(box({50.1, 40.3, 30.7}, {52.3, 42.9, 33.1}));
  EXPECT_FALSE(far.occluded({52.3, 41.0, 31.0}, {58.0, 41.0, 31.0}));
  EXPECT_FALSE(far.occluded({45.0, 41.0, 31.0}, {50.1, 41.0, 31.0}));
  EXPECT_FALSE(far.occluded({51.0, 42.9, 31.5}, {51.0, 48.0, 31.9}));
  EXPECT_TRUE(far.occluded({45.0, 41.0, 31.0}, {50.2, 41.0, 31.0}));
  EXPECT_TRUE(far.occluded({51.0, 38.0, 31.5}, {51.0, 48.0, 31.9}));
}

TEST(RayScene, BatchEqualsSingleOnRandomSegments) {
  const TriangleMesh mesh = makeProceduralScene("maze", 1);
  const RayScene scene(mesh);
  const Aabb b = mesh.bounds();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(b.lo.x, b.hi.x), uy(b.lo.y, b.hi.y + 1),
      uz(b.lo.z, b.hi.z);
  constexpr int n = 10000;
  std::vector<Vec3> a(n), c(n);
  for (int i = 0; i < n; ++i) {
    a[i] = {ux(rng), uy(rng), uz(rng)};
    c[i] = {ux(rng), uy(rng), uz(rng)};
  }
  c[17] = a[17];  // a zero-length segment in the batch
  std::vector<std::uint8_t> blocked(n, 7);
  // Odd sizes exercise a partial last packet.
  scene.occluded(std::span(a).first(n - 3), std::span(c).first(n - 3),
                 std::span(blocked).first(n - 3));
  int hits = 0;
  for (int i = 0; i < n - 3; ++i) {
    ASSERT_EQ(blocked[i] != 0, scene.occluded(a[i], c[i])) << "segment " << i;
    hits += blocked[i];
  }
  EXPECT_EQ(blocked[n - 1], 7) << "nothing written past the span";
  EXPECT_EQ(blocked[17], 0);
  EXPECT_GT(hits, n / 10);
  EXPECT_LT(hits, n - n / 10);
  std::vector<std::uint8_t> wrong(3);
  EXPECT_THROW(scene.occluded(std::span(a).first(4), std::span(c).first(4), wrong),
               std::invalid_argument);
}

TEST(RayScene, ConcurrentQueriesAgreeWithSerialOnes) {
  const TriangleMesh mesh = makeProceduralScene("pillars", 2);
  const RayScene scene(mesh);
  const Aabb b = mesh.bounds();
  constexpr int n = 4000;
  std::vector<Vec3> a(n), c(n);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> ux(b.lo.x, b.hi.x), uy(b.lo.y, b.hi.y), uz(b.lo.z, b.hi.z);
  for (int i = 0; i < n; ++i) {
    a[i] = {ux(rng), uy(rng), uz(rng)};
    c[i] = {ux(rng), uy(rng), uz(rng)};
  }
  std::vector<std::uint8_t> serial(n);
  scene.occluded(a, c, serial);
  std::vector<double> serialDist(n);
  std::vector<char> serialInside(n);
  for (int i = 0; i < n; ++i) {
    serialDist[i] = scene.distanceToGeometry(a[i], 50.0);
    serialInside[i] = scene.inside(a[i]);
  }
  std::vector<std::uint8_t> blocked[4];
  std::vector<double> dist[4];
  std::vector<char> in[4];
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      blocked[t].resize(n);
      scene.occluded(a, c, blocked[t]);
      for (int i = 0; i < n; ++i) {
        dist[t].push_back(scene.distanceToGeometry(a[i], 50.0));
        in[t].push_back(scene.inside(a[i]));
      }
    });
  }
  for (auto& th : threads)
    th.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(blocked[t], serial);
    EXPECT_EQ(dist[t], serialDist);
    EXPECT_EQ(in[t], serialInside);
  }
}

TEST(RayScene, DistanceMatchesBruteForce) {
  for (const char* name : {"rooms", "pillars"}) {
    const TriangleMesh mesh = makeProceduralScene(name, 3);
    const RayScene scene(mesh);
    const Aabb b = mesh.bounds();
    for (int i = 0; i < 300; ++i) {
      std::mt19937_64 rng(1000 + i);  // one seed per iteration, printed on failure
      std::uniform_real_distribution<double> u(-0.1, 1.1);
      const Vec3 p{b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y),
                   b.lo.z + u(rng) * (b.hi.z - b.lo.z)};
      const double expected = bruteDistance(mesh, p);
      ASSERT_NEAR(scene.distanceToGeometry(p, 1e9), expected, 1e-9) << name << " seed " << 1000 + i;
      // With a cap below the true distance the cap comes back.
      ASSERT_DOUBLE_EQ(scene.distanceToGeometry(p, expected * 0.5), expected * 0.5);
      const double capped = scene.distanceToGeometry(p, expected + 0.25);
      ASSERT_NEAR(capped, expected, 1e-9);
    }
  }
}

// RayScene::segmentDistance against brute force over every triangle (the project's exact
// segment-triangle distance on each), on procedural scenes and a real scene at three scales.
TEST(RayScene, SegmentDistanceMatchesBruteForce) {
  std::vector<std::pair<std::string, TriangleMesh>> meshes;
  for (const char* name : {"rooms", "pillars"})
    meshes.emplace_back(name, makeProceduralScene(name, 3));
  const std::string office = std::string(VTP_SHARED_SCENES_DIR) + "/small_house_walls.dae";
  if (std::filesystem::exists(office)) {
    for (double scale : {0.001, 1.0, 1000.0}) {
      TriangleMesh m = loadScene(office);
      for (Vec3& v : m.vertices)
        v *= scale;
      meshes.emplace_back("small_house x" + std::to_string(scale), std::move(m));
    }
  }
  for (const auto& [name, mesh] : meshes) {
    const RayScene scene(mesh);
    const Aabb b = mesh.bounds();
    const double size = length(b.size());
    for (int i = 0; i < 200; ++i) {
      std::mt19937_64 rng(5000 + i);  // one seed per iteration, printed on failure
      std::uniform_real_distribution<double> u(-0.1, 1.1);
      auto point = [&] {
        return Vec3{b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y),
                    b.lo.z + u(rng) * (b.hi.z - b.lo.z)};
      };
      const Vec3 p = point();
      // Short segments near walls and long ones across the scene.
      const Vec3 q = i % 2 == 0 ? point() : p + (point() - p) * 0.02;
      double expected = std::numeric_limits<double>::infinity();
      for (const auto& t : mesh.triangles)
        expected =
            std::min(expected, segmentTriangleDistance(p, q, mesh.vertices[t[0]],
                                                       mesh.vertices[t[1]], mesh.vertices[t[2]]));
      ASSERT_NEAR(scene.segmentDistance(p, q, 10.0 * size), expected, 1e-12 * size)
          << name << " seed " << 5000 + i;
      const double cap = 0.5 * expected;
      if (cap > 0.0) {
        ASSERT_DOUBLE_EQ(scene.segmentDistance(p, q, cap), cap) << name;
      }
    }
  }
}

TEST(RayScene, InsideAClosedCube) {
  const RayScene scene(box({0, 0, 0}, {2, 2, 2}));
  EXPECT_FALSE(scene.twoSided());
  EXPECT_EQ(scene.inconsistentEdgeFraction(), 0.0);
  EXPECT_TRUE(scene.inside({1, 1, 1}));
  EXPECT_TRUE(scene.inside({0.01, 1.99, 0.5}));
  EXPECT_FALSE(scene.inside({3, 1, 1}));
  EXPECT_FALSE(scene.inside({-0.01, 1, 1}));
  EXPECT_FALSE(scene.inside({1, 5, 1}));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const bool in = p.x > 0 && p.x < 2 && p.y > 0 && p.y < 2 && p.z > 0 && p.z < 2;
    ASSERT_EQ(scene.inside(p), in) << p.x << " " << p.y << " " << p.z;
  }
}

TEST(RayScene, InsideUnionOfBoxesMatchesTheBoxes) {
  // The procedural mesher's union must agree with a direct point-in-boxes test.
  const auto boxes = proceduralSceneBoxes("city", 2);
  const TriangleMesh mesh = meshBoxUnion(boxes);
  const RayScene scene(mesh);
  EXPECT_FALSE(scene.twoSided());
  const Aabb b = mesh.bounds();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(b.lo.x, b.hi.x), uy(b.lo.y, b.hi.y), uz(b.lo.z, b.hi.z);
  int insideCount = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    bool in = false;
    for (const SolidBox& s : boxes) {
      in = in || (p.x > s.lo.x && p.x < s.hi.x && p.y > s.lo.y && p.y < s.hi.y && p.z > s.lo.z &&
                  p.z < s.hi.z);
    }
    if (scene.distanceToGeometry(p, 1e-4) < 1e-4) continue;  // on the surface: either
    ASSERT_EQ(scene.inside(p), in) << p.x << " " << p.y << " " << p.z;
    insideCount += in;
  }
  EXPECT_GT(insideCount, 100);
}

// A scene far from the origin (a city block in UTM coordinates, 5e6 m out, or a room
// offset by 1e8) answers as its copy at the origin does: inside, occlusion and distances
// against the boxes themselves. Embree's floats are 0.5 m apart at 5e6 and 8 m at 1e8: a
// goal 1 m inside a room offset by 1e8 was "inside geometry" (the ninth hostile campaign).
TEST(RayScene, AFarSceneIsResolvedAsFinelyAsOneAtTheOrigin) {
  const auto boxes = proceduralSceneBoxes("city", 2);
  for (const Vec3 offset : {Vec3{5e5, 0.0, 5e6}, Vec3{1e8, 0.0, 0.0}}) {
    std::vector<SolidBox> moved = boxes;
    for (SolidBox& b : moved) {
      b.lo = b.lo + offset;
      b.hi = b.hi + offset;
    }
    const TriangleMesh mesh = meshBoxUnion(moved);
    const RayScene scene(mesh);
    const Aabb bounds = mesh.bounds();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(bounds.lo.x, bounds.hi.x),
        uy(bounds.lo.y, bounds.hi.y), uz(bounds.lo.z, bounds.hi.z);
    auto inBoxes = [&](const Vec3& p) {
      for (const SolidBox& b : moved)
        if (p.x > b.lo.x && p.x < b.hi.x && p.y > b.lo.y && p.y < b.hi.y && p.z > b.lo.z &&
            p.z < b.hi.z)
          return true;
      return false;
    };
    // Outside the boxes, the distance to their union's surface is the nearest box's.
    auto boxDistance = [&](const Vec3& p) {
      double best = std::numeric_limits<double>::infinity();
      for (const SolidBox& b : moved) {
        const Vec3 d{std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x}),
                     std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y}),
                     std::max({b.lo.z - p.z, 0.0, p.z - b.hi.z})};
        best = std::min(best, length(d));
      }
      return best;
    };
    int checked = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 p{ux(rng), uy(rng), uz(rng)};
      const bool in = inBoxes(p);
      ASSERT_EQ(scene.inside(p), in) << "offset " << offset.x << ", point " << i;
      if (!in) {
        const double d = boxDistance(p);
        ASSERT_NEAR(scene.distanceToGeometry(p, 1e3), std::min(d, 1e3), 1e-6 * (1.0 + d))
            << "offset " << offset.x << ", point " << i;
      }
      ++checked;
    }
    EXPECT_GT(checked, 1000);
    // Occlusion: segments between free points, against a dense sampling of each segment.
    int segments = 0, blockedCount = 0;
    for (int i = 0; i < 4000 && segments < 300; ++i) {
      const Vec3 a{ux(rng), uy(rng), uz(rng)}, b{ux(rng), uy(rng), uz(rng)};
      if (inBoxes(a) || inBoxes(b) || boxDistance(a) < 0.05 || boxDistance(b) < 0.05) continue;
      bool through = false, grazes = false;
      for (int k = 1; k < 2000; ++k) {
        const Vec3 q = a + (b - a) * (k / 2000.0);
        const bool qin = inBoxes(q);
        through = through || qin;
        grazes = grazes || (!qin && boxDistance(q) < 0.02);
      }
      if (grazes && !through) continue;  // too close to a wall for the sampling to tell
      ASSERT_EQ(scene.occluded(a, b), through) << "offset " << offset.x << ", segment " << i;
      ++segments;
      blockedCount += through;
    }
    EXPECT_GT(segments, 100);
    EXPECT_GT(blockedCount, 10);
  }
}

TEST(RayScene, OneFlippedFaceMakesTheCubeTwoSided) {
  TriangleMesh m = box({0, 0, 0}, {2, 2, 2});
  ASSERT_EQ(m.triangles.size(), 12u);
  // Flip both triangles of one face (the first quad).
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  std::swap(m.triangles[1][1], m.triangles[1][2]);
  const RayScene scene(m);
  EXPECT_TRUE(scene.twoSided());
  EXPECT_GT(scene.inconsistentEdgeFraction(), 0.1);
  EXPECT_FALSE(scene.inside({1, 1, 1})) << "two-sided: nothing is inside";
  EXPECT_TRUE(scene.occluded({-1, 1, 1}, {3, 1, 1})) << "rays still hit";
}

TEST(RayScene, SeparateCopiesOfVerticesWeldForTheOrientationCheck) {
  // A cube of 12 triangles with unshared corners (as STL gives them).
  const TriangleMesh shared = box({0, 0, 0}, {1, 1, 1});
  TriangleMesh soup;
  for (const auto& t : shared.triangles) {
    const auto base = static_cast<std::uint32_t>(soup.vertices.size());
    for (int k = 0; k < 3; ++k)
      soup.vertices.push_back(shared.vertices[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const RayScene scene(soup);
  EXPECT_FALSE(scene.twoSided());
  EXPECT_EQ(scene.sharedEdgeCount(), 18u);
  EXPECT_TRUE(scene.inside({0.5, 0.5, 0.5}));
}

TEST(RayScene, EmptyMeshAnswersNothing) {
  const RayScene scene(TriangleMesh{});
  EXPECT_FALSE(scene.occluded({0, 0, 0}, {1, 1, 1}));
  EXPECT_FALSE(scene.inside({0, 0, 0}));
  EXPECT_EQ(scene.distanceToGeometry({0, 0, 0}, 5.0), 5.0);
}

TEST(RayScene, MovedSceneStillWorks) {
  RayScene a(box({0, 0, 0}, {1, 1, 1}));
  RayScene b(std::move(a));
  EXPECT_TRUE(b.occluded({-1, 0.5, 0.5}, {2, 0.5, 0.5}));
  RayScene c(box({5, 5, 5}, {6, 6, 6}));
  c = std::move(b);
  EXPECT_TRUE(c.inside({0.5, 0.5, 0.5}));
}

TEST(RayScene, FlushToZeroScopeRestoresTheMode) {
  const unsigned before = _mm_getcsr();
  {
    const FlushToZeroScope scope;
    EXPECT_EQ(_mm_getcsr() & 0x8040u, 0x8040u);
  }
  EXPECT_EQ(_mm_getcsr(), before);
}

// Orientation and throughput figures of the real scenes (printed; checked loosely).
TEST(RayScene, SharedRealScenesFigures) {
  const std::filesystem::path root = VTP_SHARED_SCENES_DIR;
  const auto office = root / "willowgarage_office.dae";
  if (!std::filesystem::exists(office)) GTEST_SKIP() << office << " is absent";
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (entry.path().extension() != ".dae") continue;
    const TriangleMesh mesh = loadScene(entry.path().string());
    const auto t0 = std::chrono::steady_clock::now();
    const RayScene scene(mesh);
    const double buildMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ rays     ] %-26s build %.0f ms, shared edges %zu, inconsistent %.2f %%, %s\n",
                entry.path().filename().c_str(), buildMs, scene.sharedEdgeCount(),
                100.0 * scene.inconsistentEdgeFraction(),
                scene.twoSided() ? "two-sided" : "oriented");
  }
  // Single-thread occlusion rate on the office, random segments up to 10 m (STACK-NOTES).
  const TriangleMesh mesh = loadScene(office.string());
  const RayScene scene(mesh);
  const Aabb b = mesh.bounds();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(b.lo.x, b.hi.x), uy(b.lo.y, b.hi.y), uz(b.lo.z, b.hi.z),
      d(-1.0, 1.0);
  constexpr int n = 200000;
  std::vector<Vec3> a(n), c(n);
  for (int i = 0; i < n; ++i) {
    a[i] = {ux(rng), uy(rng), uz(rng)};
    Vec3 dir;
    do {
      dir = {d(rng), d(rng), d(rng)};
    } while (lengthSquared(dir) > 1.0 || lengthSquared(dir) < 1e-6);
    c[i] = a[i] + normalized(dir) * (10.0 * std::uniform_real_distribution<double>(0, 1)(rng));
  }
  std::vector<std::uint8_t> blocked(n);
  auto t0 = std::chrono::steady_clock::now();
  int singleHits = 0;
  for (int i = 0; i < n; ++i)
    singleHits += scene.occluded(a[i], c[i]);
  const double single =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  scene.occluded(a, c, blocked);
  const double batch = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  {
    const FlushToZeroScope hold;  // per-call scopes become a register read
    for (int i = 0; i < n; ++i)
      singleHits -= scene.occluded(a[i], c[i]);
  }
  const double held = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ rays     ] office occlusion, 1 thread: single %.2f Mrays/s, single with held "
      "FTZ scope %.2f Mrays/s, 8-wide packets %.2f Mrays/s\n",
      n / single * 1e-6, n / held * 1e-6, n / batch * 1e-6);
  EXPECT_EQ(singleHits, 0);
}

}  // namespace
}  // namespace vtp
