// Procedural scenes: deterministic in the seed, closed, consistently outward oriented.
#include "vtp/scene/procedural.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"

namespace vtp {
namespace {

double signedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
  return v;
}

TEST(Procedural, NamesAndUnknownName) {
  EXPECT_EQ(proceduralSceneNames(), (std::vector<std::string>{"city", "maze", "pillars", "rooms"}));
  try {
    makeProceduralScene("castle", 1);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("castle"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("maze"), std::string::npos) << "lists the known names";
  }
}

TEST(Procedural, DeterministicInTheSeed) {
  for (const std::string& name : proceduralSceneNames()) {
    SCOPED_TRACE(name);
    const TriangleMesh a = makeProceduralScene(name, 1);
    const TriangleMesh b = makeProceduralScene(name, 1);
    EXPECT_EQ(a.hash(), b.hash());
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.triangles, b.triangles);
    std::map<std::uint64_t, int> hashes;
    for (std::uint64_t seed = 1; seed <= 8; ++seed)
      hashes[makeProceduralScene(name, seed).hash()] += 1;
    EXPECT_EQ(hashes.size(), 8u) << "every seed gives a different scene";
  }
}

TEST(Procedural, ClosedOutwardAndSmall) {
  for (const std::string& name : proceduralSceneNames()) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      const TriangleMesh m = makeProceduralScene(name, seed);
      ASSERT_GT(m.triangles.size(), 12u);
      EXPECT_LT(m.triangles.size(), 5000u);
      const Aabb b = m.bounds();
      EXPECT_GT(b.size().x, 10.0);
      EXPECT_LT(b.size().x, 100.0);
      EXPECT_LT(b.lo.y, 0.0) << "the floor slab lies below y = 0";
      // Closed and outward: the divergence-theorem volume equals the union's volume > 0.
      EXPECT_GT(signedVolume(m), 0.0);
      const RayScene scene(m);
      EXPECT_FALSE(scene.twoSided());
      EXPECT_EQ(scene.inconsistentEdgeFraction(), 0.0);
      if (seed == 1) {
        std::printf(
            "[ proc     ] %-8s seed 1: %4zu triangles, %4zu vertices, extent %.1f x %.1f x "
            "%.1f (x %.1f..%.1f, y %.1f..%.1f, z %.1f..%.1f), solid volume %.1f m^3\n",
            name.c_str(), m.triangles.size(), m.vertices.size(), b.size().x, b.size().y, b.size().z,
            b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z, signedVolume(m));
      }
    }
  }
}

// Pinned seed-1 hashes: a generator change changes them (and roadmap files built on the old
// scene are refused by their scene hash). Update on purpose only, with datasets/README.md.
TEST(Procedural, GoldenHashes) {
  EXPECT_EQ(makeProceduralScene("city", 1).hash(), 0xb3b912d40c5c7bd2ull);
  EXPECT_EQ(makeProceduralScene("maze", 1).hash(), 0x517633695b6dacfeull);
  EXPECT_EQ(makeProceduralScene("pillars", 1).hash(), 0xf80f2f6460530897ull);
  EXPECT_EQ(makeProceduralScene("rooms", 1).hash(), 0xf5a0b56e9b292bcdull);
}

TEST(Procedural, UnionMeshOfTouchingAndOverlappingBoxes) {
  // Two boxes sharing a face and a third overlapping both: one closed surface, no
  // internal faces, the union's volume.
  const TriangleMesh m = meshBoxUnion(
      {{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}, {{0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}}});
  const double expected = 2.0 + 1.0 - 0.25;  // the third box is half inside
  EXPECT_NEAR(signedVolume(m), expected, 1e-12);
  const RayScene scene(m);
  EXPECT_FALSE(scene.twoSided());
  EXPECT_TRUE(scene.inside({1.0, 0.25, 0.5})) << "at the former shared face";
  EXPECT_TRUE(scene.inside({1.0, 1.25, 1.0}));
  EXPECT_FALSE(scene.inside({0.25, 1.25, 0.25}));
  EXPECT_TRUE(meshBoxUnion({}).triangles.empty());
}

}  // namespace
}  // namespace vtp
