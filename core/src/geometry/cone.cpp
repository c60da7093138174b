#include "vtp/geometry/cone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtp {

std::optional<ConeInterval> lineConeInterval(const Cone& c, const Vec3& origin, const Vec3& dir) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dd = lengthSquared(dir);
  if (dd <= 0.0) {
    if (contains(c, origin)) return ConeInterval{-kInf, kInf};
    return std::nullopt;
  }
  // Thesis A.4: (A·Q)² - |Q|² cos² >= 0 with Q = e + t d, e = origin - vertex.
  const Vec3 e = origin - c.vertex;
  const double cos2 = c.cosHalfAngle * c.cosHalfAngle;
  const double ad = dot(c.axis, dir), ae = dot(c.axis, e);
  const double qa = ad * ad - cos2 * dd;
  const double qb = 2.0 * (ad * ae - cos2 * dot(dir, e));
  const double qc = ae * ae - cos2 * lengthSquared(e);

  // Pieces of the double cone {q(t) >= 0}.
  ConeInterval pieces[2];
  int count = 0;
  if (std::abs(qa) <= 1e-14 * dd) {
    // Line parallel to a generator: q is linear.
    if (std::abs(qb) <= 1e-14 * std::sqrt(dd * (lengthSquared(e) + 1e-300))) {
      if (qc >= 0.0) pieces[count++] = {-kInf, kInf};
    } else if (qb > 0.0) {
      pieces[count++] = {-qc / qb, kInf};
    } else {
      pieces[count++] = {-kInf, -qc / qb};
    }
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) {
      if (qa > 0.0) pieces[count++] = {-kInf, kInf};
    } else {
      const double root = std::sqrt(disc);
      const double q = qb >= 0.0 ? -0.5 * (qb + root) : -0.5 * (qb - root);
      double t0 = q / qa, t1 = q != 0.0 ? qc / q : -t0;
      if (t0 > t1) std::swap(t0, t1);
      if (qa < 0.0) {
        pieces[count++] = {t0, t1};
      } else {
        pieces[count++] = {-kInf, t0};
        pieces[count++] = {t1, kInf};
      }
    }
  }

  // Keep the nappe the axis points into: A·Q(t) = ae + t ad >= 0.
  double lo = -kInf, hi = kInf;
  if (ad > 0.0) {
    lo = -ae / ad;
  } else if (ad < 0.0) {
    hi = -ae / ad;
  } else if (ae < 0.0) {
    return std::nullopt;
  }
  bool any = false;
  ConeInterval out{kInf, -kInf};
  for (int i = 0; i < count; ++i) {
    const double a = std::max(pieces[i].t0, lo), b = std::min(pieces[i].t1, hi);
    if (a > b) continue;
    any = true;
    out.t0 = std::min(out.t0, a);
    out.t1 = std::max(out.t1, b);
  }
  if (!any) return std::nullopt;
  return out;
}

}  // namespace vtp
