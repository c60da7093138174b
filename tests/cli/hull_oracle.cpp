#include "hull_oracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace vtp::oracle {
namespace {

// Own vector arithmetic: the oracle shares nothing with the code it checks.
P3 add(P3 a, P3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
P3 sub(P3 a, P3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
P3 mul(P3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
double dotP(P3 a, P3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
P3 crossP(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(P3 a) {
  return std::sqrt(dotP(a, a));
}
P3 unit(P3 a) {
  return mul(a, 1.0 / norm(a));
}

// Two unit vectors spanning the plane perpendicular to n.
std::array<P3, 2> planeBasis(P3 n) {
  const P3 helper = std::fabs(n.x) < 0.6 ? P3{1, 0, 0} : P3{0, 1, 0};
  const P3 e1 = unit(crossP(n, helper));
  return {e1, crossP(n, e1)};
}

struct Rim {
  P3 center, e1, e2;
  double radius;
  P3 at(double phi) const {
    return add(center, add(mul(e1, radius * std::cos(phi)), mul(e2, radius * std::sin(phi))));
  }
};

Rim rimOf(const OracleDisk& d) {
  const auto [e1, e2] = planeBasis(unit(d.normal));
  return {d.center, e1, e2, d.radius};
}

double segmentDistance(P3 q, P3 a, P3 b) {
  const P3 ab = sub(b, a);
  const double len2 = dotP(ab, ab);
  double t = len2 > 0.0 ? dotP(sub(q, a), ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(sub(q, add(a, mul(ab, t))));
}

double diskDistance(const OracleDisk& d, P3 q) {
  if (d.radius == 0.0) return norm(sub(q, d.center));
  const P3 n = unit(d.normal);
  const P3 rel = sub(q, d.center);
  const double h = dotP(rel, n);
  const P3 inPlane = sub(rel, mul(n, h));
  const double rho = norm(inPlane);
  const double outside = std::max(0.0, rho - d.radius);
  return std::sqrt(h * h + outside * outside);
}

double supportValue(const OracleDisk& d, P3 u) {
  if (d.radius == 0.0) return dotP(u, d.center);
  const P3 n = unit(d.normal);
  return dotP(u, d.center) + d.radius * norm(sub(u, mul(n, dotP(u, n))));
}

// Upper bound: rim-to-rim segments, a dense grid of angle pairs, then pattern search
// from the best few grid cells down to angle steps of 1e-10.
double upperBound(const OracleDisk& a, const OracleDisk& b, P3 q) {
  double best = std::min(diskDistance(a, q), diskDistance(b, q));
  const Rim ra = rimOf(a), rb = rimOf(b);
  const int na = a.radius == 0.0 ? 1 : 160;
  const int nb = b.radius == 0.0 ? 1 : 160;
  const double stepA = 2.0 * std::numbers::pi / na, stepB = 2.0 * std::numbers::pi / nb;

  struct Cell {
    double d, phiA, phiB;
  };
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(na * nb));
  std::vector<P3> rimB(static_cast<std::size_t>(nb));
  for (int j = 0; j < nb; ++j)
    rimB[static_cast<std::size_t>(j)] = rb.at(j * stepB);
  for (int i = 0; i < na; ++i) {
    const P3 pa = ra.at(i * stepA);
    for (int j = 0; j < nb; ++j) {
      cells.push_back(
          {segmentDistance(q, pa, rimB[static_cast<std::size_t>(j)]), i * stepA, j * stepB});
    }
  }
  // Segments through q: from a rim point x1, along x1 -> q to the other disk's plane,
  // clamped into that disk (distance 0 when q lies on a segment ending inside it).
  auto throughQ = [&](const Rim& from, int n, const OracleDisk& to) {
    if (to.radius == 0.0) return;
    const P3 nt = unit(to.normal);
    for (int i = 0; i < n; ++i) {
      const P3 x1 = from.at(i * 2.0 * std::numbers::pi / n);
      const P3 dir = sub(q, x1);
      const double denom = dotP(dir, nt);
      if (std::fabs(denom) < 1e-300) continue;
      const double s = dotP(sub(to.center, x1), nt) / denom;
      if (s < 1.0) continue;
      const P3 y = add(x1, mul(dir, s));
      const P3 rel = sub(y, to.center);
      const double rho = norm(rel);
      const P3 x2 = rho <= to.radius ? y : add(to.center, mul(rel, to.radius / rho));
      best = std::min(best, segmentDistance(q, x1, x2));
    }
  };
  throughQ(ra, na == 1 ? 1 : 720, b);
  throughQ(rb, nb == 1 ? 1 : 720, a);

  const std::size_t starts = std::min<std::size_t>(6, cells.size());
  std::partial_sort(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(starts), cells.end(),
                    [](const Cell& x, const Cell& y) { return x.d < y.d; });

  for (std::size_t s = 0; s < starts; ++s) {
    Cell c = cells[s];
    double h = std::max(stepA, stepB);
    for (int iteration = 0; h > 1e-10 && iteration < 20000; ++iteration) {
      bool improved = false;
      for (int da = -1; da <= 1; ++da) {
        for (int db = -1; db <= 1; ++db) {
          if (da == 0 && db == 0) continue;
          const double pa = c.phiA + da * h, pb = c.phiB + db * h;
          const double d = segmentDistance(q, ra.at(pa), rb.at(pb));
          if (d < c.d) {
            c = {d, pa, pb};
            improved = true;
          }
        }
      }
      if (!improved) h *= 0.5;
    }
    best = std::min(best, c.d);
  }
  return best;
}

// Lower bound: the separating-plane value over a Fibonacci sphere of directions, then
// pattern search on the sphere from the best few.
double lowerBound(const OracleDisk& a, const OracleDisk& b, P3 q) {
  auto value = [&](P3 u) { return dotP(u, q) - std::max(supportValue(a, u), supportValue(b, u)); };
  constexpr int kDirections = 6000;
  struct Dir {
    double v;
    P3 u;
  };
  std::vector<Dir> dirs;
  dirs.reserve(kDirections);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
    const double rho = std::sqrt(1.0 - z * z);
    const P3 u{rho * std::cos(golden * i), rho * std::sin(golden * i), z};
    dirs.push_back({value(u), u});
  }
  std::partial_sort(dirs.begin(), dirs.begin() + 6, dirs.end(),
                    [](const Dir& x, const Dir& y) { return x.v > y.v; });

  double best = dirs[0].v;
  for (int s = 0; s < 6; ++s) {
    Dir d = dirs[static_cast<std::size_t>(s)];
    double h = 0.05;
    for (int iteration = 0; h > 1e-11 && iteration < 20000; ++iteration) {
      const auto [t1, t2] = planeBasis(d.u);
      bool improved = false;
      for (int i = -1; i <= 1; ++i) {
        for (int j = -1; j <= 1; ++j) {
          if (i == 0 && j == 0) continue;
          const P3 u = unit(add(d.u, add(mul(t1, i * h), mul(t2, j * h))));
          const double v = value(u);
          if (v > d.v) {
            d = {v, u};
            improved = true;
          }
        }
      }
      if (!improved) h *= 0.5;
    }
    best = std::max(best, d.v);
  }
  return std::max(0.0, best);
}

// Certified lower bound of min over unit u of h(u) - u·q. Directions: an m x m grid on
// each cube face, normalised; every unit vector is within angle sqrt(2)/m of one, and the
// function is Lipschitz in u with constant max over V of |x - q|.
double depthLowerBound(const OracleDisk& a, const OracleDisk& b, P3 q) {
  constexpr int m = 48;
  double least = std::numeric_limits<double>::infinity();
  for (int face = 0; face < 6; ++face) {
    for (int i = 0; i <= m; ++i) {
      for (int j = 0; j <= m; ++j) {
        const double s = -1.0 + 2.0 * i / m, t = -1.0 + 2.0 * j / m;
        const double sign = face % 2 == 0 ? 1.0 : -1.0;
        P3 p = face < 2 ? P3{sign, s, t} : face < 4 ? P3{s, sign, t} : P3{s, t, sign};
        const P3 u = unit(p);
        least = std::min(least, std::max(supportValue(a, u), supportValue(b, u)) - dotP(u, q));
      }
    }
  }
  const double lipschitz =
      std::max(norm(sub(a.center, q)) + a.radius, norm(sub(b.center, q)) + b.radius);
  return least - lipschitz * std::sqrt(2.0) / m;
}

}  // namespace

DistanceBracket hullDistanceBracket(const OracleDisk& a, const OracleDisk& b, const P3& q) {
  return {lowerBound(a, b, q), upperBound(a, b, q), depthLowerBound(a, b, q)};
}

}  // namespace vtp::oracle
