#include "vtp/geometry/shadow_frustum.h"

#include <algorithm>
#include <cmath>

namespace vtp {

std::optional<ShadowFrustum> makeShadowFrustum(const Vec3& focus, const Ball& b) {
  const double d = distance(focus, b.center);
  if (!(b.radius > 0.0) || d <= b.radius) return std::nullopt;
  ShadowFrustum s;
  s.cone.vertex = focus;
  s.cone.axis = (b.center - focus) / d;
  s.cone.cosHalfAngle = std::sqrt(d * d - b.radius * b.radius) / d;
  s.nearOffset = (d * d - b.radius * b.radius) / d;
  s.occluder = b;
  return s;
}

bool contains(const ShadowFrustum& s, const Vec3& p) {
  return dot(s.cone.axis, p - s.cone.vertex) >= s.nearOffset && contains(s.cone, p);
}

Disk touchingCircle(const ShadowFrustum& s) {
  const double d = distance(s.cone.vertex, s.occluder.center);
  const double r = s.occluder.radius;
  return {s.cone.vertex + s.cone.axis * s.nearOffset, s.cone.axis,
          r * std::sqrt(std::max(0.0, d * d - r * r)) / d};
}

std::optional<ConeInterval> segmentInterval(const ShadowFrustum& s, const Segment& seg) {
  const Vec3 dir = seg.b - seg.a;
  if (lengthSquared(dir) <= 0.0) {
    if (contains(s, seg.a)) return ConeInterval{0.0, 1.0};
    return std::nullopt;
  }
  const auto inCone = lineConeInterval(s.cone, seg.a, dir);
  if (!inCone) return std::nullopt;
  // Beyond the touching circle's plane: ae + t ad >= nearOffset.
  double lo = std::max(0.0, inCone->t0), hi = std::min(1.0, inCone->t1);
  const double ae = dot(s.cone.axis, seg.a - s.cone.vertex), ad = dot(s.cone.axis, dir);
  if (ad > 0.0) {
    lo = std::max(lo, (s.nearOffset - ae) / ad);
  } else if (ad < 0.0) {
    hi = std::min(hi, (s.nearOffset - ae) / ad);
  } else if (ae < s.nearOffset) {
    return std::nullopt;
  }
  if (lo > hi) return std::nullopt;
  return ConeInterval{lo, hi};
}

CoveredFraction coveredFraction(std::span<const ShadowFrustum> frusta, const Segment& seg) {
  std::vector<ConeInterval> all;
  all.reserve(frusta.size());
  for (const ShadowFrustum& f : frusta) {
    if (const auto i = segmentInterval(f, seg)) all.push_back(*i);
  }
  std::sort(all.begin(), all.end(),
            [](const ConeInterval& a, const ConeInterval& b) { return a.t0 < b.t0; });
  // Merge overlapping intervals and add up their lengths.
  CoveredFraction out;
  for (const ConeInterval& i : all) {
    if (!out.intervals.empty() && i.t0 <= out.intervals.back().t1) {
      out.intervals.back().t1 = std::max(out.intervals.back().t1, i.t1);
    } else {
      out.intervals.push_back(i);
    }
  }
  for (const ConeInterval& i : out.intervals)
    out.fraction += i.t1 - i.t0;
  if (lengthSquared(seg.b - seg.a) <= 0.0) out.fraction = out.intervals.empty() ? 0.0 : 1.0;
  out.fraction = std::clamp(out.fraction, 0.0, 1.0);
  return out;
}

}  // namespace vtp
