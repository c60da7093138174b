#pragma once
// PredicateCase: one connection and its obstacle ball(s), the unit of the Predicate Lab
// and of `vtp predicate`. evaluate() runs every strategy on it. Thread-safe (pure).

#include <optional>
#include <string>
#include <vector>

#include "vtp/geometry/case_claims.h"
#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/shadow_frustum.h"

namespace vtp {

enum class CaseKind { PointPoint, PointCircle, CircleCircle, SegmentFrustum };
std::string_view kindName(CaseKind k);  // "point-point", ..., "segment-frustum"
std::optional<CaseKind> caseKindFromName(std::string_view name);

struct PredicateCase {
  std::string id;
  std::string description;  // what the case shows, in a sentence or two (examples)
  CaseClaims expect;        // what it exists to show, checked by the examples test
  CaseKind kind = CaseKind::CircleCircle;
  // End points; for the circle kinds a or b is a disk (radius > 0) instead.
  Vec3 pointA, pointB;
  Disk diskA, diskB;
  Ball ball;                   // connection kinds: the (already inflated) obstacle
  std::optional<Ball> parent;  // connection kinds: the edge's parent sphere
  std::optional<Vec3> focus;   // segment-frustum (required), others: optional frustum
  std::vector<Ball> balls;     // segment-frustum: the occluders
};

// The connection of a connection-kind case (not for SegmentFrustum).
Connection connectionOf(const PredicateCase& c);

struct StrategyVerdict {
  bool intersects = false;
};

struct PredicateResult {
  std::string id;
  CaseKind kind = CaseKind::CircleCircle;
  // Connection kinds.
  bool overlapping = false;  // circle-circle: D1 ∩ D2 non-empty
  int pointRegion = 0;       // region (0 to 4) of the ball's center; 0 outside the volume
  ThesisVerdict thesis;
  bool regions13 = false;
  bool hull = false;
  double gap = 0.0;
  bool segment = false;
  std::optional<bool> sphere;  // present when the case has a parent
  // SegmentFrustum.
  CoveredFraction covered;
};

PredicateResult evaluate(const PredicateCase& c, ThesisTrace* trace = nullptr);

// A strategy's verdict on a connection case; Sphere without a parent gives nullopt.
std::optional<bool> verdictOf(const PredicateResult& r, Strategy s);
// Whether both strategies give a verdict and the verdicts differ.
bool strategiesDisagree(const PredicateResult& r, Strategy a, Strategy b);

}  // namespace vtp
