// Segment-to-triangle and segment-to-segment distances (triangle_distance.h): the named
// degenerate cases, and seeded random pairs against a dense-sampling oracle (the sampled
// minimum is an upper bound within the sampling's resolution of the true distance).

#include "vtp/geometry/triangle_distance.h"

#include <gtest/gtest.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <random>

namespace vtp {
namespace {

const Vec3 kA{0, 0, 0}, kB{2, 0, 0}, kC{0, 2, 0};  // a right triangle in z = 0

TEST(TriangleDistance, SegmentCrossingTheTriangleIsZero) {
  EXPECT_EQ(segmentTriangleDistance({0.5, 0.5, -1}, {0.5, 0.5, 1}, kA, kB, kC), 0.0);
}

TEST(TriangleDistance, SegmentEndingOnTheTriangleIsZero) {
  EXPECT_EQ(segmentTriangleDistance({0.5, 0.5, 0}, {0.5, 0.5, 1}, kA, kB, kC), 0.0);
}

TEST(TriangleDistance, ParallelSegmentAboveTheFace) {
  EXPECT_DOUBLE_EQ(segmentTriangleDistance({0.2, 0.2, 0.3}, {0.8, 0.2, 0.3}, kA, kB, kC), 0.3);
}

TEST(TriangleDistance, SegmentPassingBesideAnEdge) {
  // Crosses the plane z = 0 at (1.5, 1.5, 0), outside the hypotenuse x + y = 2.
  const double d = segmentTriangleDistance({1.5, 1.5, -1}, {1.5, 1.5, 1}, kA, kB, kC);
  EXPECT_NEAR(d, std::sqrt(2.0) / 2.0, 1e-15);
}

TEST(TriangleDistance, SegmentInThePlaneCrossingTheTriangle) {
  EXPECT_EQ(segmentTriangleDistance({-1, 0.5, 0}, {3, 0.5, 0}, kA, kB, kC), 0.0);
}

TEST(TriangleDistance, ZeroLengthSegmentIsAPoint) {
  EXPECT_DOUBLE_EQ(segmentTriangleDistance({0.5, 0.5, 2}, {0.5, 0.5, 2}, kA, kB, kC), 2.0);
}

TEST(TriangleDistance, DegenerateTriangleIsItsEdges) {
  // All corners on the x axis: the segment from (1, 1, 0) to (1, 2, 0) is 1 from it.
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{2, 0, 0};
  EXPECT_DOUBLE_EQ(segmentTriangleDistance({1, 1, 0}, {1, 2, 0}, a, b, c), 1.0);
  EXPECT_DOUBLE_EQ(distance(Vec3{1, 1, 0}, closestPointOnTriangle({1, 1, 0}, a, b, c)), 1.0);
  const Vec3 p{3, 0, 0};
  EXPECT_DOUBLE_EQ(distance(Vec3{3, 1, 0}, closestPointOnTriangle({3, 1, 0}, p, p, p)),
                   std::sqrt(1.0));
}

TEST(TriangleDistance, ParallelAndCollinearSegments) {
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}, {3, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}), 1.0);
}

// Dense sampling: the minimum over a grid of segment points and triangle points is at least
// the true distance and within the grid's spacing of it.
double sampled(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c, int n,
               double* spacing) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Vec3 s = lerp(p0, p1, static_cast<double>(i) / n);
    for (int u = 0; u <= n; ++u)
      for (int v = 0; u + v <= n; ++v) {
        const Vec3 t =
            a + (b - a) * (static_cast<double>(u) / n) + (c - a) * (static_cast<double>(v) / n);
        best = std::min(best, distance(s, t));
      }
  }
  *spacing = (distance(p0, p1) + distance(a, b) + distance(a, c) + distance(b, c)) / n;
  return best;
}

TEST(TriangleDistanceProperty, AgainstDenseSampling) {
  for (int i = 0; i < 400; ++i) {
    const unsigned seed = 7000u + static_cast<unsigned>(i);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto point = [&] { return Vec3{u(rng), u(rng), u(rng)}; };
    const Vec3 a = point(), b = point(), c = point();
    Vec3 p0 = point(), p1 = point();
    if (i % 4 == 0) p1 = p0 + (b - a) * 0.7;  // parallel to an edge
    if (i % 7 == 0) p1 = p0;                  // a point
    double spacing = 0.0;
    const double oracle = sampled(p0, p1, a, b, c, 60, &spacing);
    const double d = segmentTriangleDistance(p0, p1, a, b, c);
    ASSERT_LE(d, oracle + 1e-12) << "seed " << seed;
    ASSERT_GE(d, oracle - spacing) << "seed " << seed;
  }
}

}  // namespace
}  // namespace vtp
