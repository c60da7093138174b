#pragma once
// ObliqueCone: conv({apex} ∪ base), the point-to-circle connection volume (thesis 3.3).
// The axis (base center to apex) need not be perpendicular to the base.

#include <string>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/disk.h"
#include "vtp/geometry/hull_distance.h"

namespace vtp {

struct ObliqueCone {
  Vec3 apex;
  Disk base;
};

// A ball containing the whole cone (center midway between apex and the base's far side).
Ball boundingBall(const ObliqueCone& c);

// Exact test (robustness: epsilon, see hull_distance.h): dist(ball center, cone) <= radius.
bool intersects(const ObliqueCone& c, const Ball& b);
// Distance from the ball's surface to the cone; 0 when they touch or overlap.
double gap(const ObliqueCone& c, const Ball& b);

// One recorded step of a thesis procedure, for the step player and the Predicate Lab.
struct ThesisStep {
  int number = 0;
  const char* title = "";
  bool decided = false;                 // this step produced the answer
  bool result = false;                  // the answer, when decided
  std::vector<Vec3> points;             // points the step computed (rim points, P, Q, ...)
  std::vector<std::string> pointNames;  // their names as the Explain text uses them ("P")
  std::vector<Ball> balls;              // bounding spheres, plane cuts as balls of their radius
  std::vector<Disk> disks;              // circles the step computed (plane cuts)
  std::vector<Vec3> segmentEnds;        // pairs of end points of segments the step tested
  std::string why;                      // the numbers that decided the step, in words (Explain)
};
using ThesisTrace = std::vector<ThesisStep>;

struct ThesisVerdict {
  bool intersects = false;
  int step = 0;    // the step (1 to 7 or 8) that decided
  int region = 0;  // CCC only: region (1 to 4) of the ball's center found at step 8; 0 otherwise
};

// The thesis's 7 steps (3.3.1), naive floating point. Guarantees (tested): a negative
// answer at step 1 and a positive answer at steps 2 to 4 are always correct; steps 6 and 7
// decide on the ball's center alone and may be wrong near the lateral surface.
// Records every step into *trace when given.
ThesisVerdict thesisTest(const ObliqueCone& c, const Ball& b, ThesisTrace* trace = nullptr);

}  // namespace vtp
