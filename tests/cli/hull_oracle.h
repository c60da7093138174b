#pragma once
// An independent oracle for the `hull` strategy: brackets the distance from a point q to
// V = conv(D1 ∪ D2) (a disk of radius 0 is a point) without any code of vtp_core.
// - upper: distance to points of V, i.e. to segments [x1, x2] with x1, x2 on the rims
//   (dense, then refined) and to the closest points of D1 and D2 themselves;
// - lower: max over unit u of u·q - h(u), the support function h = max(h_D1, h_D2),
//   h_D(u) = u·c + r |u - (u·n) n| (a separating plane; valid for every u);
// - depthLower: a certified lower bound of the depth of q inside V, min over u of
//   h(u) - u·q, from a cube-sphere grid of directions of known covering angle and the
//   Lipschitz constant max |x - q| of that function (positive: q is inside V).
// Both bounds are valid whatever the sampling; density only decides how tight they are.

namespace vtp::oracle {

struct P3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct OracleDisk {
  P3 center;
  P3 normal{0.0, 0.0, 1.0};  // unit; ignored when radius is 0
  double radius = 0.0;
};

struct DistanceBracket {
  double lower = 0.0;  // 0 when q may be inside
  double upper = 0.0;
  double depthLower = 0.0;  // > 0 certifies that q lies inside V at least that deep
};

DistanceBracket hullDistanceBracket(const OracleDisk& a, const OracleDisk& b, const P3& q);

}  // namespace vtp::oracle
