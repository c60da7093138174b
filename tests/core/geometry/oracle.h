#pragma once
// Independent oracles for the geometry property tests. Nothing here calls the GJK code or
// the support maps of core: the distance to conv(A ∪ B) is bracketed by
//  - a lower bound, the dual max over unit directions u of u·q - h(u) (dense Fibonacci
//    directions, then local zoom), with h written here from the pieces' closed form;
//  - an upper bound, the distance to feasible points: the pieces themselves, segments
//    between their boundary points (dense grid, then local zoom), and lines from one
//    piece through q to the other's plane, which also certify that q is inside.

#include "vtp/geometry/hull_distance.h"

namespace vtp::oracle {

struct Bracket {
  double lower = 0.0;   // <= true distance (may be negative: q is then inside)
  double upper = 0.0;   // >= true distance
  bool inside = false;  // certified: q = (1 - t) a + t b with a, b strictly inside the pieces
};

// Bracket of the distance from q to conv(a ∪ b). Empty pieces are left out. With
// decideRadius, returns early (with a loose but valid bracket) as soon as cheap bounds
// put the distance farther than `band` from that radius.
Bracket hullDistance(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q,
                     const double* decideRadius = nullptr, double band = 0.0);

// Verdict of "dist(q, conv) <= r" from a bracket: +1 yes, 0 no, -1 undecided within band.
int verdict(const Bracket& br, double r, double band);

}  // namespace vtp::oracle
