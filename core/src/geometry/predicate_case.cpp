#include "vtp/geometry/predicate_case.h"

namespace vtp {

std::string_view kindName(CaseKind k) {
  switch (k) {
    case CaseKind::PointPoint:
      return "point-point";
    case CaseKind::PointCircle:
      return "point-circle";
    case CaseKind::CircleCircle:
      return "circle-circle";
    case CaseKind::SegmentFrustum:
      return "segment-frustum";
  }
  return "?";
}

std::optional<CaseKind> caseKindFromName(std::string_view n) {
  for (CaseKind k : {CaseKind::PointPoint, CaseKind::PointCircle, CaseKind::CircleCircle,
                     CaseKind::SegmentFrustum}) {
    if (kindName(k) == n) return k;
  }
  return std::nullopt;
}

Connection connectionOf(const PredicateCase& c) {
  switch (c.kind) {
    case CaseKind::PointPoint:
    case CaseKind::SegmentFrustum:
      return PointPoint{c.pointA, c.pointB};
    case CaseKind::PointCircle:
      return PointCircle{c.pointA, c.diskB};
    case CaseKind::CircleCircle:
      break;
  }
  return CircleCircle{c.diskA, c.diskB};
}

PredicateResult evaluate(const PredicateCase& c, ThesisTrace* trace) {
  PredicateResult r;
  r.id = c.id;
  r.kind = c.kind;
  if (c.kind == CaseKind::SegmentFrustum) {
    std::vector<ShadowFrustum> frusta;
    for (const Ball& b : c.balls) {
      if (auto f = makeShadowFrustum(*c.focus, b)) frusta.push_back(*f);
    }
    r.covered = coveredFraction(frusta, Segment{c.pointA, c.pointB});
    return r;
  }

  const Connection conn = connectionOf(c);
  const TestResult thesis = test(Strategy::Thesis, conn, c.ball, c.parent, false, trace);
  r.thesis = {thesis.intersects, thesis.step, thesis.region};
  r.regions13 = test(Strategy::Regions13, conn, c.ball).intersects;
  const TestResult hull = test(Strategy::Hull, conn, c.ball, std::nullopt, true);
  r.hull = hull.intersects;
  r.gap = hull.gap;
  r.segment = test(Strategy::Segment, conn, c.ball).intersects;
  if (c.parent) r.sphere = test(Strategy::Sphere, conn, c.ball, c.parent).intersects;

  // Region of the ball's center: 1 to 4 for a CCC, 1 inside the other volumes, 0 outside.
  switch (c.kind) {
    case CaseKind::CircleCircle:
      r.overlapping = overlapping(c.diskA, c.diskB);
      r.pointRegion = region(Ccc{c.diskA, c.diskB}, c.ball.center);
      break;
    case CaseKind::PointCircle:
      r.pointRegion = intersects(ObliqueCone{c.pointA, c.diskB}, Ball{c.ball.center, 0.0}) ? 1 : 0;
      break;
    default:
      r.pointRegion = distance(Segment{c.pointA, c.pointB}, c.ball.center) <= 1e-12 ? 1 : 0;
      break;
  }
  return r;
}

std::optional<bool> verdictOf(const PredicateResult& r, Strategy s) {
  switch (s) {
    case Strategy::Thesis:
      return r.thesis.intersects;
    case Strategy::Regions13:
      return r.regions13;
    case Strategy::Hull:
      return r.hull;
    case Strategy::Segment:
      return r.segment;
    case Strategy::Sphere:
      return r.sphere;
  }
  return std::nullopt;
}

bool strategiesDisagree(const PredicateResult& r, Strategy a, Strategy b) {
  const auto va = verdictOf(r, a);
  const auto vb = verdictOf(r, b);
  return va && vb && *va != *vb;
}

}  // namespace vtp
