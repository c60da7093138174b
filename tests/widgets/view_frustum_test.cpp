// The camera stage's view frustum against VTK's own projection: its far corners are the
// corners of what a vtkCamera with the same eye, focal point, up, angle and aspect shows.
#include "plan/view_frustum.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <random>

namespace vtp {
namespace {

// Normalised device coordinates of p through the camera (x, y in [-1, 1] on screen).
std::array<double, 2> ndc(vtkCamera* c, double aspect, const Vec3& p) {
  vtkMatrix4x4* m = c->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  const double in[4] = {p.x, p.y, p.z, 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  return {out[0] / out[3], out[1] / out[3]};
}

TEST(ViewFrustum, ItsCornersAreTheCornersOfVtksView) {
  const unsigned seed = 20261224;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0), a(20.0, 100.0), r(0.5, 2.5);
  const std::array<std::array<double, 2>, 4> want = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 eye{u(rng), u(rng), u(rng)}, at{u(rng), u(rng), u(rng)};
    const double angle = a(rng), aspect = r(rng), depth = 0.1 + std::abs(u(rng));
    const auto f = viewFrustum(eye, at, depth, angle, aspect);
    ASSERT_TRUE(f.has_value()) << "seed " << seed << " trial " << trial;
    vtkNew<vtkCamera> c;
    c->SetPosition(eye.x, eye.y, eye.z);
    c->SetFocalPoint(at.x, at.y, at.z);
    c->SetViewUp(0.0, 1.0, 0.0);
    c->SetViewAngle(angle);
    c->SetClippingRange(0.01, 100.0);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto p = ndc(c, aspect, f->corners[k]);
      EXPECT_NEAR(p[0], want[k][0], 1e-9)
          << "seed " << seed << " trial " << trial << " corner " << k;
      EXPECT_NEAR(p[1], want[k][1], 1e-9)
          << "seed " << seed << " trial " << trial << " corner " << k;
    }
    // `depth` along the view.
    const Vec3 mid = (f->corners[0] + f->corners[2]) * 0.5;
    EXPECT_NEAR(dot(mid - eye, (at - eye) / length(at - eye)), depth, 1e-9);
  }
}

TEST(ViewFrustum, NoneWhereTheCameraHasNoFrame) {
  EXPECT_FALSE(viewFrustum({1, 2, 3}, {1, 2, 3}, 1.0, 60.0, 1.5));   // no direction
  EXPECT_FALSE(viewFrustum({0, 0, 0}, {0, 5, 0}, 1.0, 60.0, 1.5));   // straight up
  EXPECT_FALSE(viewFrustum({0, 0, 0}, {0, -5, 0}, 1.0, 60.0, 1.5));  // straight down
  EXPECT_FALSE(viewFrustum({0, 0, 0}, {1, 0, 0}, 0.0, 60.0, 1.5));   // no depth
  EXPECT_FALSE(viewFrustum({0, 0, 0}, {1, 0, 0}, 1.0, 60.0, 0.0));   // no aspect
  EXPECT_TRUE(viewFrustum({0, 0, 0}, {1, 0, 0}, 1.0, 60.0, 1.5));
}

}  // namespace
}  // namespace vtp
