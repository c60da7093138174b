// Direct tests of the single infinite cone (cone.h) and the line-cone interval of thesis
// A.4 with the second nappe removed: lines along the axis, through the vertex, parallel to
// a generator, tangent, and zero direction.

#include "vtp/geometry/cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vtp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

// Vertex at the origin, axis +z, cos(half-angle) = 0.6: sin = 0.8, tan = 4/3, so at
// height z the cone's radius is 4z/3 (the boundary passes through (4, 0, 3)), and a
// generator direction is (0.8, 0, 0.6).
const Cone kCone{{0, 0, 0}, {0, 0, 1}, 0.6};

TEST(Cone, Contains) {
  EXPECT_TRUE(contains(kCone, {0, 0, 1}));
  EXPECT_TRUE(contains(kCone, {0, 0, 0}));  // the vertex
  EXPECT_TRUE(contains(kCone, {4 - 1e-9, 0, 3}));
  EXPECT_FALSE(contains(kCone, {4 + 1e-6, 0, 3}));
  // Single cone: the lower nappe is not part of it.
  EXPECT_FALSE(contains(kCone, {0, 0, -1}));
  EXPECT_FALSE(contains(kCone, {1, 0, -3}));
}

TEST(LineCone, TransversalLine) {
  // y = 0, z = 3 along x from x = -10: inside for |x| <= 4, so t in [6, 14].
  const auto i = lineConeInterval(kCone, {-10, 0, 3}, {1, 0, 0});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 6.0, kEps);
  EXPECT_NEAR(i->t1, 14.0, kEps);
  // From inside: origin (0, 0, 3) -> t in [-4, 4].
  const auto j = lineConeInterval(kCone, {0, 0, 3}, {1, 0, 0});
  ASSERT_TRUE(j.has_value());
  EXPECT_NEAR(j->t0, -4.0, kEps);
  EXPECT_NEAR(j->t1, 4.0, kEps);
}

// Every line through the vertex gives a double root of the squared equation at the
// vertex; naive floating point (cone.h) finds a double root only to about
// sqrt(machine epsilon) of its scale, here 5 * 1.5e-8 = 7e-8.
constexpr double kDoubleRootTol = 1e-6;

TEST(LineCone, LineAlongTheAxis) {
  // From (0, 0, -5) upward: inside from the vertex on, t in [5, inf).
  const auto up = lineConeInterval(kCone, {0, 0, -5}, {0, 0, 1});
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->t0, 5.0, kDoubleRootTol);
  EXPECT_EQ(up->t1, kInf);
  // The direction's length scales t: dir (0, 0, 2) -> [2.5, inf).
  const auto scaled = lineConeInterval(kCone, {0, 0, -5}, {0, 0, 2});
  ASSERT_TRUE(scaled.has_value());
  EXPECT_NEAR(scaled->t0, 2.5, kDoubleRootTol);
  // Downward from (0, 0, 5): (-inf, 5].
  const auto down = lineConeInterval(kCone, {0, 0, 5}, {0, 0, -1});
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->t0, -kInf);
  EXPECT_NEAR(down->t1, 5.0, kDoubleRootTol);
}

TEST(LineCone, LineThroughTheVertexInsideTheCone) {
  // Q(t) = (t - 1)(0.5, 0, 1): through the vertex at t = 1, direction at tan 0.5 < 4/3
  // from the axis, so inside for t >= 1 (the part t < 1 is in the removed nappe).
  const auto i = lineConeInterval(kCone, {-0.5, 0, -1}, {0.5, 0, 1});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 1.0, kDoubleRootTol);
  EXPECT_EQ(i->t1, kInf);
}

TEST(LineCone, LineThroughTheVertexOutsideTheCone) {
  // Q(t) = (t - 1)(1, 0, 0.1): only the vertex (t = 1) is in the cone. Documented: a
  // tangent line may give an empty or a one-point interval.
  const auto i = lineConeInterval(kCone, {-1, 0, -0.1}, {1, 0, 0.1});
  if (i) {
    EXPECT_NEAR(i->t0, 1.0, kDoubleRootTol);
    EXPECT_NEAR(i->t1, 1.0, kDoubleRootTol);
  }
  EXPECT_TRUE(contains(kCone, Vec3{-1, 0, -0.1} + Vec3{1, 0, 0.1}));
}

TEST(LineCone, LineParallelToAGeneratorInside) {
  // From (0, 0, 1) along the generator direction (0.8, 0, 0.6): the squared equation is
  // linear, q(t) = 0.768 t + 0.64 >= 0 for t >= -5/6; at t = -5/6 the point
  // (-2/3, 0, 1/2) is on the far side's boundary. Then inside forever.
  const auto i = lineConeInterval(kCone, {0, 0, 1}, {0.8, 0, 0.6});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, -5.0 / 6.0, kEps);
  EXPECT_EQ(i->t1, kInf);
}

TEST(LineCone, LineParallelToAGeneratorOutside) {
  // From (0, 0, -1): q(t) >= 0 only for t <= 5/6, where A·Q = -1 + 0.6 t < 0, i.e. the
  // lower nappe. The single cone is never entered.
  EXPECT_FALSE(lineConeInterval(kCone, {0, 0, -1}, {0.8, 0, 0.6}).has_value());
}

TEST(LineCone, SecondNappeIsRemoved) {
  // z = -5 along x crosses only the lower nappe.
  EXPECT_FALSE(lineConeInterval(kCone, {-10, 0, -5}, {1, 0, 0}).has_value());
  // x = 0.1 vertically crosses both nappes; the upper cone's boundary at radius 0.1 is at
  // height 0.1 * 3/4 = 0.075: from (0.1, 0, -1), t in [1.075, inf).
  const auto i = lineConeInterval(kCone, {0.1, 0, -1}, {0, 0, 1});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 1.075, kEps);
  EXPECT_EQ(i->t1, kInf);
}

TEST(LineCone, TangentLine) {
  // x = 4, z = 3 along y touches the cone at (4, 0, 3), t = 10: empty or one point.
  const auto tangent = lineConeInterval(kCone, {4, -10, 3}, {0, 1, 0});
  if (tangent) {
    EXPECT_NEAR(tangent->t0, 10.0, 1e-3);
    EXPECT_NEAR(tangent->t1, 10.0, 1e-3);
  }
  // 1e-6 outside: a miss.
  EXPECT_FALSE(lineConeInterval(kCone, {4 + 1e-6, -10, 3}, {0, 1, 0}).has_value());
  // x = 3.9: |y| <= sqrt(16 - 15.21) = sqrt(0.79).
  const auto inside = lineConeInterval(kCone, {3.9, -10, 3}, {0, 1, 0});
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->t0, 10.0 - std::sqrt(0.79), kEps);
  EXPECT_NEAR(inside->t1, 10.0 + std::sqrt(0.79), kEps);
}

TEST(LineCone, LinesThatMiss) {
  // Below the vertex, perpendicular to the axis (A·d = 0, A·e < 0).
  EXPECT_FALSE(lineConeInterval(kCone, {5, 0, -1}, {0, 1, 0}).has_value());
  // Above, but beside the cone: at z = 3, x = 5 > 4.
  EXPECT_FALSE(lineConeInterval(kCone, {5, -10, 3}, {0, 1, 0}).has_value());
}

TEST(LineCone, ZeroDirection) {
  const auto in = lineConeInterval(kCone, {0, 0, 1}, {0, 0, 0});
  ASSERT_TRUE(in.has_value());
  EXPECT_EQ(in->t0, -kInf);
  EXPECT_EQ(in->t1, kInf);
  EXPECT_FALSE(lineConeInterval(kCone, {0, 0, -1}, {0, 0, 0}).has_value());
}

TEST(LineCone, TiltedCone) {
  // Vertex (1, 2, 3), axis +x, same angle: the transversal line at x = 4 along y from
  // y = -8 is inside for |y - 2| <= 4 (height 3 -> radius 4): t in [6, 14].
  const Cone tilted{{1, 2, 3}, {1, 0, 0}, 0.6};
  const auto i = lineConeInterval(tilted, {4, -8, 3}, {0, 1, 0});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 6.0, kEps);
  EXPECT_NEAR(i->t1, 14.0, kEps);
}

}  // namespace
}  // namespace vtp
