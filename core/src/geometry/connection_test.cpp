#include "vtp/geometry/connection_test.h"

#include <algorithm>

namespace vtp {

std::string_view name(Strategy s) {
  switch (s) {
    case Strategy::Thesis:
      return "thesis";
    case Strategy::Regions13:
      return "regions13";
    case Strategy::Hull:
      return "hull";
    case Strategy::Sphere:
      return "sphere";
    case Strategy::Segment:
      return "segment";
  }
  return "?";
}

std::optional<Strategy> strategyFromName(std::string_view n) {
  for (Strategy s : kAllStrategies) {
    if (name(s) == n) return s;
  }
  return std::nullopt;
}

std::string_view kindName(const Connection& c) {
  constexpr std::string_view kNames[] = {"point-point", "point-circle", "circle-circle"};
  return kNames[c.index()];
}

Segment nodeSegment(const Connection& c) {
  if (const auto* pp = std::get_if<PointPoint>(&c)) return {pp->a, pp->b};
  if (const auto* pc = std::get_if<PointCircle>(&c)) return {pc->a, pc->b.center};
  const auto& cc = std::get<CircleCircle>(c);
  return {cc.a.center, cc.b.center};
}

Ball boundingBall(const Connection& c) {
  if (const auto* pp = std::get_if<PointPoint>(&c)) {
    return {(pp->a + pp->b) * 0.5, distance(pp->a, pp->b) * 0.5};
  }
  if (const auto* pc = std::get_if<PointCircle>(&c)) return boundingBall(ObliqueCone{pc->a, pc->b});
  const auto& cc = std::get<CircleCircle>(c);
  return boundingBall(Ccc{cc.a, cc.b});
}

namespace {

// The exact volume tests shared by hull and regions13 for the kinds without regions.
bool exactWithoutRegions(const Connection& c, const Ball& ball) {
  if (const auto* pp = std::get_if<PointPoint>(&c)) return intersects(Segment{pp->a, pp->b}, ball);
  const auto& pc = std::get<PointCircle>(c);
  return intersects(ObliqueCone{pc.a, pc.b}, ball);
}

double exactGap(const Connection& c, const Ball& ball) {
  if (const auto* pp = std::get_if<PointPoint>(&c)) {
    return std::max(0.0, distance(Segment{pp->a, pp->b}, ball.center) - ball.radius);
  }
  if (const auto* pc = std::get_if<PointCircle>(&c)) return gap(ObliqueCone{pc->a, pc->b}, ball);
  const auto& cc = std::get<CircleCircle>(c);
  return gap(Ccc{cc.a, cc.b}, ball);
}

}  // namespace

TestResult test(Strategy s, const Connection& c, const Ball& ball,
                const std::optional<Ball>& parent, bool wantGap, ThesisTrace* trace) {
  TestResult r;
  const auto* cc = std::get_if<CircleCircle>(&c);
  switch (s) {
    case Strategy::Sphere:
      r.intersects = parent && intersects(*parent, ball);
      break;
    case Strategy::Segment: {
      const Segment seg = nodeSegment(c);
      r.intersects = intersects(seg, ball);
      break;
    }
    case Strategy::Hull:
      r.intersects = cc ? intersectsHull(Ccc{cc->a, cc->b}, ball) : exactWithoutRegions(c, ball);
      if (wantGap) r.gap = r.intersects ? 0.0 : exactGap(c, ball);
      break;
    case Strategy::Regions13:
      r.intersects =
          cc ? intersectsRegions13(Ccc{cc->a, cc->b}, ball) : exactWithoutRegions(c, ball);
      break;
    case Strategy::Thesis: {
      ThesisVerdict v;
      if (const auto* pp = std::get_if<PointPoint>(&c)) {
        const auto sr = thesisSegmentTest(Segment{pp->a, pp->b}, ball, trace);
        v = {sr.intersects, sr.step, 0};
      } else if (const auto* pc = std::get_if<PointCircle>(&c)) {
        v = thesisTest(ObliqueCone{pc->a, pc->b}, ball, trace);
      } else {
        const auto& circles = std::get<CircleCircle>(c);
        v = thesisTest(Ccc{circles.a, circles.b}, ball, trace);
      }
      r.intersects = v.intersects;
      r.step = v.step;
      r.region = v.region;
      break;
    }
  }
  return r;
}

}  // namespace vtp
