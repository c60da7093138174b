#include "vtp/geometry/frustum_cut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vtp {

std::vector<std::vector<Vec3>> frustumCut(const ShadowFrustum& s, const Disk& d, int samples) {
  std::vector<std::vector<Vec3>> out;
  const Vec3 f = s.cone.vertex, a = s.cone.axis, n = d.normal;
  const double cosA = s.cone.cosHalfAngle, sinA = std::sqrt(std::max(0.0, 1.0 - cosA * cosA));
  const double h = dot(n, d.center - f);  // the plane: n·(x - f) = h
  const double tNear = s.nearOffset / cosA;
  if (std::abs(h) < 1e-12 || cosA <= 0.0) return out;
  const Vec3 b1 = normalized(anyPerpendicular(a)), b2 = cross(a, b1);
  // The generator at angle psi meets the plane at x = f + t g (t > 0); the conic's points in
  // the frustum and the disk are those with t >= tNear and |x - c| <= r.
  auto hit = [&](double psi, Vec3& x) {
    const Vec3 g = a * cosA + (b1 * std::cos(psi) + b2 * std::sin(psi)) * sinA;
    const double ng = dot(n, g);
    if (std::abs(ng) < 1e-15) return false;
    const double t = h / ng;
    if (!(t >= tNear) || !std::isfinite(t)) return false;
    x = f + g * t;
    return distanceSquared(x, d.center) <= d.radius * d.radius;
  };
  // The boundary between psi values in and out, by bisection (in at `in`).
  auto edge = [&](double in, double outPsi) {
    Vec3 p;
    for (int k = 0; k < 48; ++k) {
      const double mid = 0.5 * (in + outPsi);
      if (hit(mid, p))
        in = mid;
      else
        outPsi = mid;
    }
    hit(in, p);
    return p;
  };
  const int m = std::max(8, samples);
  const double step = 2.0 * std::numbers::pi / m;
  std::vector<Vec3> run;
  bool prevIn = false, firstAtZero = false;
  for (int k = 0; k <= m; ++k) {
    const double psi = k * step;
    Vec3 x;
    const bool in = hit(psi, x);
    if (k == 0) firstAtZero = in;
    if (in && !prevIn && k > 0) run.push_back(edge(psi, psi - step));
    if (in) run.push_back(x);
    if (!in && prevIn) {
      run.push_back(edge(psi - step, psi));
      out.push_back(std::move(run));
      run.clear();
    }
    prevIn = in;
  }
  if (!run.empty()) {
    // In at psi = 2 pi, which is psi = 0: the run continues the first one (when that one
    // was closed at some psi, it started at 0).
    if (!out.empty() && firstAtZero) {
      run.pop_back();
      run.insert(run.end(), out.front().begin(), out.front().end());
      out.front() = std::move(run);
    } else {
      out.push_back(std::move(run));
    }
  }
  // The chord of the touching circle's disk on the plane (the frustum's near cap), clipped
  // to the disk: the line where the cap plane a·(x - f) = nearOffset meets the disk's plane.
  const Vec3 u = cross(a, n);
  const double uu = lengthSquared(u);
  if (uu > 1e-18) {
    const double an = dot(a, n);
    const double h1 = dot(a, f) + s.nearOffset, h2 = dot(n, d.center);
    const Vec3 x0 = (a * (h1 - h2 * an) + n * (h2 - h1 * an)) * (1.0 / (1.0 - an * an));
    const Vec3 dir = u * (1.0 / std::sqrt(uu));
    const Vec3 capCenter = f + a * s.nearOffset;
    const double capRadius = tNear * sinA;
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    auto clip = [&](const Vec3& c, double r) {
      const Vec3 w = x0 - c;
      const double b = dot(w, dir), disc = b * b - (lengthSquared(w) - r * r);
      if (disc <= 0.0) return false;
      lo = std::max(lo, -b - std::sqrt(disc));
      hi = std::min(hi, -b + std::sqrt(disc));
      return true;
    };
    if (clip(capCenter, capRadius) && clip(d.center, d.radius) && lo < hi)
      out.push_back({x0 + dir * lo, x0 + dir * hi});
  }
  return out;
}

}  // namespace vtp
