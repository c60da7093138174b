#pragma once
// Ccc: the circle-to-circle connection volume V = conv(D1 ∪ D2) (thesis 3.4, SPEC 3.1),
// its regions 1 to 4 for overlapping disks, and the obstacle tests on it.
//
// Regions. With s_i(x) = n_i·(x - c_i) and sigma_i the sign of s_i at m = (c1 + c2)/2
// (+1 when m lies on the plane), region 1 is V ∩ {sigma1 s1 >= 0, sigma2 s2 >= 0},
// region 3 flips both signs, region 2 flips plane 1's, region 4 plane 2's. Each region is
// itself the hull of two circular segments: region 1 = conv(D1 ∩ {sigma2 s2 >= 0} ∪
// D2 ∩ {sigma1 s1 >= 0}), so every region test is an exact GJK query.
// The disks split V only when they overlap (D1 ∩ D2 non-empty) and their planes are not
// parallel; otherwise V is a single region 1.

#include <array>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/disk.h"
#include "vtp/geometry/hull_distance.h"
#include "vtp/geometry/oblique_cone.h"

namespace vtp {

struct Ccc {
  Disk a;
  Disk b;
};

// Planes whose normals are closer to parallel than this (|n1 x n2|) count as parallel.
inline constexpr double kParallelSine = 1e-9;

// Whether the two filled disks share a point (robustness: epsilon 1e-12 of the scale).
bool overlapping(const Disk& a, const Disk& b);
inline bool overlapping(const Ccc& c) {
  return overlapping(c.a, c.b);
}

// Whether V is cut into four regions (overlapping disks on non-parallel planes).
bool hasRegions(const Ccc& c);

// Region (1 to 4) of a point, 0 when it lies outside V. Points on a dividing plane are
// given the lowest-numbered region of the two (1 and 3 before 2 and 4).
int region(const Ccc& c, const Vec3& p);

// The pieces whose hull is region k (1 to 4); for k = 0 the whole volume.
std::array<ClippedDisk, 2> regionPieces(const Ccc& c, int k);

Ball boundingBall(const Ccc& c);

// What the tests need of a CCC that does not depend on the obstacle, computed once per
// roadmap edge and reused for every obstacle (the planner keeps one per edge).
struct PreparedCcc {
  Ccc ccc;
  Ball bound;                 // boundingBall(ccc)
  double maxRadius = 0.0;     // max(r1, r2)
  bool regionsKnown = false;  // regions, sigma1, sigma2 and the region pieces are filled in
  bool regions = false;       // hasRegions(ccc)
  double sigma1 = 1.0;        // region 1's sign of plane 1 (and of plane 2 below)
  double sigma2 = 1.0;
  std::array<ClippedDisk, 2> region1;  // regionPieces(ccc, 1) and (ccc, 3)
  std::array<ClippedDisk, 2> region3;
};
PreparedCcc prepare(const Ccc& c);

// `hull`: exact option-1 volume, conv(D1 ∪ D2) (robustness: epsilon, hull_distance.h).
bool intersectsHull(const Ccc& c, const Ball& b);
bool intersectsHull(const PreparedCcc& c, const Ball& b);
// Distance from the ball's surface to V; 0 when they touch or overlap.
double gap(const Ccc& c, const Ball& b);

// `regions13`: exact option-2 volume, regions 1 ∪ 3 (V itself without regions).
bool intersectsRegions13(const Ccc& c, const Ball& b);
bool intersectsRegions13(const PreparedCcc& c, const Ball& b);

// The thesis's 8 steps (3.4.1, A.1 to A.3), naive floating point.
// Guarantees (tested): negative at step 1 and positive at steps 2 to 6 are always correct
// for the hull volume; steps 7 and 8 decide on the ball's center alone.
ThesisVerdict thesisTest(const Ccc& c, const Ball& b, ThesisTrace* trace = nullptr);
ThesisVerdict thesisTest(const PreparedCcc& c, const Ball& b, ThesisTrace* trace = nullptr);

}  // namespace vtp
