// A frustum's conic cut of a disk (geometry/frustum_cut.h) against dense sampling of the
// frustum's containment along chords of the disk, and its degenerate cases.

#include "vtp/geometry/frustum_cut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "vtp/geometry/segment.h"

namespace vtp {
namespace {

// Distance from p to the polylines.
double toPolylines(const std::vector<std::vector<Vec3>>& lines, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& l : lines) {
    if (l.size() == 1) best = std::min(best, distance(l[0], p));
    for (std::size_t i = 0; i + 1 < l.size(); ++i)
      best = std::min(best, distance(Segment{l[i], l[i + 1]}, p));
  }
  return best;
}

TEST(FrustumCut, LiesOnTheFrustumsBoundaryInTheDiskAndMissesNoCrossing) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int cut = 0, crossings = 0, chords = 0;
  for (int k = 0; k < 400; ++k) {
    SCOPED_TRACE(k);
    const Vec3 focus{0, 0, 0};
    const Ball ball{{u(rng) * 0.5, u(rng) * 0.5, 1.5 + u(rng) * 0.5}, 0.2 + 0.3 * (u(rng) + 1.0)};
    const auto f = makeShadowFrustum(focus, ball);
    ASSERT_TRUE(f);
    // Disks behind the ball, some straddling the near cap, various tilts (half of them
    // steep: hyperbolas and parabolas).
    const double tilt = k % 2 == 0 ? 0.8 : 4.0;
    const Disk d{{u(rng), u(rng), 1.7 + 1.5 * (u(rng) + 1.0)},
                 normalized(Vec3{u(rng) * tilt, u(rng) * tilt, 1.0}),
                 0.5 + (u(rng) + 1.0)};
    const auto lines = frustumCut(*f, d, 720);
    const Disk cap = touchingCircle(*f);
    for (const auto& l : lines)
      for (const Vec3& p : l) {
        EXPECT_NEAR(dot(d.normal, p - d.center), 0.0, 1e-9);
        EXPECT_LE(distance(p, d.center), d.radius + 1e-9);
        const Vec3 q = p - f->cone.vertex;
        const double along = dot(f->cone.axis, q);
        const bool onCone = std::abs(along - length(q) * f->cone.cosHalfAngle) < 1e-9 &&
                            along >= f->nearOffset - 1e-9;
        const bool onCap =
            std::abs(along - f->nearOffset) < 1e-9 && distance(p, cap.center) <= cap.radius + 1e-9;
        EXPECT_TRUE(onCone || onCap) << "a point off the frustum's boundary";
      }
    cut += lines.empty() ? 0 : 1;
    // Chords of the disk: where containment flips, the cut passes close by.
    const Vec3 e1 = anyPerpendicular(d.normal), e2 = cross(d.normal, e1);
    for (int c = 0; c < 12; ++c) {
      const double a = 2.0 * 3.141592653589793 * (c + 0.5 * (u(rng) + 1.0)) / 12.0;
      const Vec3 dir = e1 * std::cos(a) + e2 * std::sin(a);
      const Vec3 p0 = d.center - dir * (0.999 * d.radius), p1 = d.center + dir * (0.999 * d.radius);
      ++chords;
      constexpr int kSamples = 400;
      bool prev = contains(*f, p0);
      for (int s = 1; s <= kSamples; ++s) {
        const Vec3 p = lerp(p0, p1, s / double(kSamples));
        const bool in = contains(*f, p);
        if (in != prev) {
          ++crossings;
          const Vec3 x = lerp(p0, p1, (s - 0.5) / kSamples);
          EXPECT_LT(toPolylines(lines, x), 2.0 * d.radius / kSamples + 0.01 * d.radius)
              << "a crossing without a cut nearby";
        }
        prev = in;
      }
    }
  }
  EXPECT_GT(cut, 100);
  EXPECT_GT(crossings, 500);
  std::printf("[ frustum cut ] %d of 400 disks cut, %d crossings on %d chords\n", cut, crossings,
              chords);
}

TEST(FrustumCut, MissAndApexInThePlaneGiveNothing) {
  const auto f = makeShadowFrustum({0, 0, 0}, Ball{{0, 0, 2}, 0.5});
  ASSERT_TRUE(f);
  EXPECT_TRUE(frustumCut(*f, Disk{{5, 0, 4}, {0, 0, 1}, 1.0}).empty());  // beside the cone
  EXPECT_TRUE(frustumCut(*f, Disk{{0, 0, 0}, {1, 0, 0}, 3.0}).empty());  // holds the apex
  // A disk across the axis beyond the ball: one closed circle of radius 4 tan(half-angle).
  const auto c = frustumCut(*f, Disk{{0, 0, 4}, {0, 0, 1}, 3.0});
  ASSERT_EQ(c.size(), 1u);
  const double r = 4.0 * std::tan(std::asin(0.25));
  for (const Vec3& p : c[0])
    EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-9);
  EXPECT_NEAR(distance(c[0].front(), c[0].back()), 0.0, 2.0 * r * 3.1416 / 720 * 1.01);
}

}  // namespace
}  // namespace vtp
