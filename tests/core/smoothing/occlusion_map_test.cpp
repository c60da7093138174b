// OcclusionMap (SPEC 4): texel states against direct ray casts and ShadowFrustum::contains,
// the used texels against the disk, and the closest-visible query against brute force.

#include "vtp/smoothing/occlusion_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {
namespace {

// A wall x in [-0.1, 0.1], y in [0, 2], z in [0, 5]; the focus on one side, a disk on the
// other so that the wall's edge z = 0 shadows about half of the disk.
struct WallFixture : testing::Test {
  WallFixture() : scene(meshBoxUnion({SolidBox{{-0.1, 0.0, 0.0}, {0.1, 2.0, 5.0}}})) {}
  RayScene scene;
  Vec3 focus{-2.0, 1.0, 0.0};
  Disk disk{{2.0, 1.0, 0.0}, {1.0, 0.0, 0.0}, 0.8};
};

TEST_F(WallFixture, StaticTexelsMatchDirectRayCasts) {
  const OcclusionMap m(disk, focus, &scene, {}, 32);
  int used = 0, blocked = 0;
  for (int j = 0; j < m.texels(); ++j) {
    for (int i = 0; i < m.texels(); ++i) {
      if (m.state(i, j) == TexelState::Outside) continue;
      ++used;
      const Vec3 p = m.texelPoint(i, j);
      EXPECT_LE(distance(disk, p), 1e-12);
      const bool ray = scene.occluded(p, focus);
      blocked += ray ? 1 : 0;
      EXPECT_EQ(m.state(i, j) == TexelState::Static, ray) << i << " " << j;
    }
  }
  EXPECT_EQ(used, m.usedCount());
  // Both kinds occur: the wall's edge crosses the disk.
  EXPECT_GT(blocked, used / 4);
  EXPECT_LT(blocked, 3 * used / 4);
  EXPECT_NEAR(m.visibleFraction(), 1.0 - static_cast<double>(blocked) / used, 1e-12);
}

TEST_F(WallFixture, UsedTexelsCoverTheDisk) {
  const OcclusionMap m(disk, focus, nullptr, {}, 16);
  // Every texel whose square meets the disk is used: at least the disk's area in texels.
  const double h = m.texelSize();
  EXPECT_GE(m.usedCount() * h * h, 3.14159 * disk.radius * disk.radius);
  EXPECT_LE(m.usedCount(), 16 * 16);
  // A disk point maps to a used texel.
  for (int k = 0; k < 100; ++k) {
    const double a = 0.37 * k, r = disk.radius * std::sqrt((k % 10) / 9.0);
    const Vec3 p = m.fromMap({r * std::cos(a), r * std::sin(a)});
    const OcclusionMap::Texel t = m.texelAt(p);
    EXPECT_NE(m.state(t.i, t.j), TexelState::Outside);
  }
}

TEST(OcclusionMap, FrustumTexelsMatchContains) {
  const Vec3 focus{0.0, -3.0, 0.0};
  const Ball obstacle{{0.0, -1.5, 0.0}, 0.3};
  const auto frustum = makeShadowFrustum(focus, obstacle);
  ASSERT_TRUE(frustum);
  const ShadowFrustum frusta[] = {*frustum};
  // The disk lies across the frustum behind the obstacle, tilted so the cut is an ellipse.
  const Disk disk{{0.2, 0.0, 0.0}, normalized(Vec3{0.3, 1.0, 0.2}), 1.0};
  const OcclusionMap m(disk, focus, nullptr, frusta, 48);
  int cut = 0;
  for (int j = 0; j < m.texels(); ++j) {
    for (int i = 0; i < m.texels(); ++i) {
      if (m.state(i, j) == TexelState::Outside) continue;
      const bool inside = contains(*frustum, m.texelPoint(i, j));
      cut += inside ? 1 : 0;
      EXPECT_EQ(m.state(i, j) == TexelState::Frustum, inside);
    }
  }
  EXPECT_EQ(cut, m.frustumCount());
  EXPECT_GT(cut, 10);
  EXPECT_LT(cut, m.usedCount());
  EXPECT_TRUE(mayMeet(*frustum, Ball{disk.center, disk.radius}));
  // A disk far to the side is not met.
  EXPECT_FALSE(mayMeet(*frustum, Ball{{5.0, 0.0, 0.0}, 1.0}));
  // A disk between the focus and the obstacle is not met (the near plane).
  EXPECT_FALSE(mayMeet(*frustum, Ball{{0.0, -2.5, 0.0}, 0.3}));
}

TEST(OcclusionMap, ClosestVisibleMatchesBruteForce) {
  const Vec3 focus{0.0, -3.0, 0.0};
  const auto frustum = makeShadowFrustum(focus, Ball{{0.0, -1.5, 0.0}, 0.4});
  ASSERT_TRUE(frustum);
  const ShadowFrustum frusta[] = {*frustum};
  const Disk disk{{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 1.0};
  const OcclusionMap m(disk, focus, nullptr, frusta, 32);
  for (int k = 0; k < 200; ++k) {
    const Vec3 q{1.3 * std::cos(0.7 * k), 0.5 * std::sin(1.3 * k), 1.3 * std::sin(0.9 * k)};
    const auto got = m.closestVisible(q);
    ASSERT_TRUE(got);
    EXPECT_TRUE(m.visibleAt(*got));
    EXPECT_FALSE(contains(*frustum, *got));
    EXPECT_LE(distance(disk, *got), 1e-12);
    // No visible texel point is closer to the projection of q than the answer.
    const Vec3 p = projectToPlane(disk, q);
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m.texels(); ++j)
      for (int i = 0; i < m.texels(); ++i)
        if (m.visible(i, j)) best = std::min(best, distance(m.texelPoint(i, j), p));
    EXPECT_LE(distance(*got, p), best + 1e-12);
  }
}

TEST(OcclusionMap, FullyBlockedDiskHasNoVisiblePoint) {
  const Vec3 focus{0.0, -3.0, 0.0};
  const auto frustum = makeShadowFrustum(focus, Ball{{0.0, -1.5, 0.0}, 1.2});
  ASSERT_TRUE(frustum);
  const ShadowFrustum frusta[] = {*frustum};
  const OcclusionMap m({{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.5}, focus, nullptr, frusta, 8);
  EXPECT_EQ(m.visibleCount(), 0);
  EXPECT_EQ(m.visibleFraction(), 0.0);
  EXPECT_FALSE(m.closestVisible(Vec3{}));
}

}  // namespace
}  // namespace vtp
