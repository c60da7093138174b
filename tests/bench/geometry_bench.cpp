// ns per test of every obstacle query on a fixed pool of random cases (vtp::randomCase,
// the property tests' mix, near-degenerate constellations included), and libccd's GJK and
// MPR on the same circle-circle cases for the hull test.
//
//   vtp_bench_geometry --benchmark_filter=Hull
//
// Each iteration is one test on the next case of the pool, so the reported time is ns per
// test. The pools are built before timing; nothing allocates inside the loops except
// coveredFraction's interval list.

#include <benchmark/benchmark.h>
#include <ccd/ccd.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "vtp/geometry/ccc.h"
#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/oblique_cone.h"
#include "vtp/geometry/random_cases.h"
#include "vtp/geometry/segment.h"
#include "vtp/geometry/shadow_frustum.h"

namespace {

constexpr std::size_t kPool = 4096;  // a power of two: the index wraps with a mask
constexpr std::uint64_t kSeed = 20090901;

// --- Case pools -------------------------------------------------------------------------
std::vector<vtp::PredicateCase> makePool(vtp::CaseKind kind) {
  std::vector<vtp::PredicateCase> pool;
  pool.reserve(kPool);
  for (std::size_t i = 0; i < kPool; ++i)
    pool.push_back(vtp::randomCase(kSeed * 1'000'003 + i, kind));
  return pool;
}

struct CccCase {
  vtp::Ccc ccc;
  vtp::PreparedCcc prepared;  // per-edge data, as the planner keeps it
  vtp::Ball ball;
  vtp::Ball parent;
};
struct ConeCase {
  vtp::ObliqueCone cone;
  vtp::Ball ball;
};
struct SegmentCase {
  vtp::Segment segment;
  vtp::Ball ball;
};
struct FrustumCase {
  vtp::Segment segment;
  std::vector<vtp::ShadowFrustum> frusta;
};

const std::vector<CccCase>& cccPool() {
  static const std::vector<CccCase> pool = [] {
    std::vector<CccCase> out;
    for (const auto& c : makePool(vtp::CaseKind::CircleCircle)) {
      out.push_back({{c.diskA, c.diskB},
                     vtp::prepare(vtp::Ccc{c.diskA, c.diskB}),
                     c.ball,
                     c.parent.value_or(boundingBall(vtp::Ccc{c.diskA, c.diskB}))});
    }
    return out;
  }();
  return pool;
}

const std::vector<ConeCase>& conePool() {
  static const std::vector<ConeCase> pool = [] {
    std::vector<ConeCase> out;
    for (const auto& c : makePool(vtp::CaseKind::PointCircle))
      out.push_back({{c.pointA, c.diskB}, c.ball});
    return out;
  }();
  return pool;
}

const std::vector<SegmentCase>& segmentPool() {
  static const std::vector<SegmentCase> pool = [] {
    std::vector<SegmentCase> out;
    for (const auto& c : makePool(vtp::CaseKind::PointPoint))
      out.push_back({{c.pointA, c.pointB}, c.ball});
    return out;
  }();
  return pool;
}

const std::vector<FrustumCase>& frustumPool() {
  static const std::vector<FrustumCase> pool = [] {
    std::vector<FrustumCase> out;
    for (const auto& c : makePool(vtp::CaseKind::SegmentFrustum)) {
      FrustumCase f{{c.pointA, c.pointB}, {}};
      for (const vtp::Ball& b : c.balls) {
        if (auto s = vtp::makeShadowFrustum(*c.focus, b)) f.frusta.push_back(*s);
      }
      out.push_back(std::move(f));
    }
    return out;
  }();
  return pool;
}

// Runs query on the pool's cases in turn, one per iteration; counts positive answers.
template <typename Pool, typename Query>
void runOnPool(benchmark::State& state, const Pool& pool, Query query) {
  std::size_t i = 0;
  std::int64_t positives = 0;
  for (auto _ : state) {
    const auto answer = query(pool[i]);
    benchmark::DoNotOptimize(answer);
    positives += static_cast<bool>(answer) ? 1 : 0;
    i = (i + 1) & (kPool - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["positive"] =
      benchmark::Counter(static_cast<double>(positives) / static_cast<double>(state.iterations()));
}

// --- vtp queries ------------------------------------------------------------------------
void ThesisCcc(benchmark::State& s) {
  runOnPool(s, cccPool(),
            [](const CccCase& c) { return vtp::thesisTest(c.ccc, c.ball).intersects; });
}
void ThesisPointCircle(benchmark::State& s) {
  runOnPool(s, conePool(),
            [](const ConeCase& c) { return vtp::thesisTest(c.cone, c.ball).intersects; });
}
// On prepared edges: the per-edge data is computed once when the roadmap is built.
void ThesisCccPrepared(benchmark::State& s) {
  runOnPool(s, cccPool(),
            [](const CccCase& c) { return vtp::thesisTest(c.prepared, c.ball).intersects; });
}
void Regions13Prepared(benchmark::State& s) {
  runOnPool(s, cccPool(),
            [](const CccCase& c) { return vtp::intersectsRegions13(c.prepared, c.ball); });
}
void HullIntersectsPrepared(benchmark::State& s) {
  runOnPool(s, cccPool(), [](const CccCase& c) { return vtp::intersectsHull(c.prepared, c.ball); });
}
void PrepareCcc(benchmark::State& s) {
  runOnPool(s, cccPool(), [](const CccCase& c) { return vtp::prepare(c.ccc).regions; });
}

void Regions13(benchmark::State& s) {
  runOnPool(s, cccPool(), [](const CccCase& c) { return vtp::intersectsRegions13(c.ccc, c.ball); });
}
void HullIntersects(benchmark::State& s) {
  runOnPool(s, cccPool(), [](const CccCase& c) { return vtp::intersectsHull(c.ccc, c.ball); });
}
void HullGap(benchmark::State& s) {
  runOnPool(s, cccPool(), [](const CccCase& c) { return vtp::gap(c.ccc, c.ball) > 0.0; });
}
void HullPointCircle(benchmark::State& s) {
  runOnPool(s, conePool(), [](const ConeCase& c) { return vtp::intersects(c.cone, c.ball); });
}
void SegmentPointPoint(benchmark::State& s) {
  runOnPool(s, segmentPool(),
            [](const SegmentCase& c) { return vtp::intersects(c.segment, c.ball); });
}
// The strategies as the planner calls them (bounding-ball rejection first) on CCC edges.
void StrategyOnCcc(benchmark::State& s, vtp::Strategy strategy) {
  runOnPool(s, cccPool(), [strategy](const CccCase& c) {
    return vtp::test(strategy, vtp::CircleCircle{c.ccc.a, c.ccc.b}, c.ball, c.parent).intersects;
  });
}
void FrustumCoveredFraction(benchmark::State& s) {
  runOnPool(s, frustumPool(), [](const FrustumCase& c) {
    return vtp::coveredFraction(c.frusta, c.segment).fraction > 0.0;
  });
}

// --- libccd on the same CCC cases -------------------------------------------------------
// Support maps written here (not vtp's): the disk's extreme point is c + r * the direction
// projected into its plane, normalised; the hull's is the better of the two disks'.
struct CcdHull {
  const vtp::Disk* a;
  const vtp::Disk* b;
};

vtp::Vec3 diskSupport(const vtp::Disk& d, const vtp::Vec3& dir) {
  const vtp::Vec3 inPlane = dir - d.normal * vtp::dot(dir, d.normal);
  const double l = vtp::length(inPlane);
  return l > 1e-300 ? d.center + inPlane * (d.radius / l) : d.center;
}

void hullSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* h = static_cast<const CcdHull*>(obj);
  const vtp::Vec3 u{dir->v[0], dir->v[1], dir->v[2]};
  const vtp::Vec3 sa = diskSupport(*h->a, u), sb = diskSupport(*h->b, u);
  const vtp::Vec3 s = vtp::dot(sa, u) >= vtp::dot(sb, u) ? sa : sb;
  ccdVec3Set(out, s.x, s.y, s.z);
}
void hullCenter(const void* obj, ccd_vec3_t* out) {
  const auto* h = static_cast<const CcdHull*>(obj);
  const vtp::Vec3 m = (h->a->center + h->b->center) * 0.5;
  ccdVec3Set(out, m.x, m.y, m.z);
}
void ballSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* b = static_cast<const vtp::Ball*>(obj);
  const vtp::Vec3 u = vtp::normalized({dir->v[0], dir->v[1], dir->v[2]});
  const vtp::Vec3 s = b->center + u * b->radius;
  ccdVec3Set(out, s.x, s.y, s.z);
}
void ballCenter(const void* obj, ccd_vec3_t* out) {
  const auto* b = static_cast<const vtp::Ball*>(obj);
  ccdVec3Set(out, b->center.x, b->center.y, b->center.z);
}

ccd_t makeCcd() {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = hullSupport;
  ccd.support2 = ballSupport;
  ccd.center1 = hullCenter;
  ccd.center2 = ballCenter;
  ccd.max_iterations = 100;
  return ccd;
}

template <typename Query>
void runCcd(benchmark::State& s, Query query) {
  const ccd_t ccd = makeCcd();
  runOnPool(s, cccPool(), [&](const CccCase& c) {
    const CcdHull hull{&c.ccc.a, &c.ccc.b};
    return query(hull, c.ball, ccd);
  });
}

void CcdGjkIntersect(benchmark::State& s) {
  runCcd(s, [](const CcdHull& h, const vtp::Ball& b, const ccd_t& ccd) {
    return ccdGJKIntersect(&h, &b, &ccd) != 0;
  });
}
void CcdMprIntersect(benchmark::State& s) {
  runCcd(s, [](const CcdHull& h, const vtp::Ball& b, const ccd_t& ccd) {
    return ccdMPRIntersect(&h, &b, &ccd) != 0;
  });
}
void CcdGjkPenetration(benchmark::State& s) {
  runCcd(s, [](const CcdHull& h, const vtp::Ball& b, const ccd_t& ccd) {
    ccd_real_t depth = 0;
    ccd_vec3_t dir, pos;
    return ccdGJKPenetration(&h, &b, &ccd, &depth, &dir, &pos) == 0;
  });
}

// How often libccd's boolean answer differs from vtp's exact hull test on the pool (both
// are tolerance-based; the pool has many balls within 1e-9 to 1e-3 of touching). "clear"
// counts only cases whose distance is at least 1e-3 from the ball's radius.
void CcdAgreement(benchmark::State& s) {
  const ccd_t ccd = makeCcd();
  std::int64_t gjkDiffer = 0, mprDiffer = 0, gjkClear = 0, mprClear = 0, clear = 0;
  for (auto _ : s) {
    gjkDiffer = mprDiffer = gjkClear = mprClear = clear = 0;
    for (const CccCase& c : cccPool()) {
      const CcdHull hull{&c.ccc.a, &c.ccc.b};
      const bool exact = vtp::intersectsHull(c.ccc, c.ball);
      const auto pieces = vtp::regionPieces(c.ccc, 0);
      const double d = vtp::distanceToHull(pieces[0], pieces[1], c.ball.center).distance;
      const bool isClear = std::fabs(d - c.ball.radius) >= 1e-3;
      const bool gjk = (ccdGJKIntersect(&hull, &c.ball, &ccd) != 0) != exact;
      const bool mpr = (ccdMPRIntersect(&hull, &c.ball, &ccd) != 0) != exact;
      gjkDiffer += gjk ? 1 : 0;
      mprDiffer += mpr ? 1 : 0;
      clear += isClear ? 1 : 0;
      gjkClear += gjk && isClear ? 1 : 0;
      mprClear += mpr && isClear ? 1 : 0;
    }
  }
  s.counters["cases"] = static_cast<double>(kPool);
  s.counters["clear"] = static_cast<double>(clear);
  s.counters["gjk_differ"] = static_cast<double>(gjkDiffer);
  s.counters["gjk_differ_clear"] = static_cast<double>(gjkClear);
  s.counters["mpr_differ"] = static_cast<double>(mprDiffer);
  s.counters["mpr_differ_clear"] = static_cast<double>(mprClear);
}

}  // namespace

BENCHMARK(ThesisCcc);
BENCHMARK(ThesisPointCircle);
BENCHMARK(Regions13);
BENCHMARK(ThesisCccPrepared);
BENCHMARK(Regions13Prepared);
BENCHMARK(HullIntersectsPrepared);
BENCHMARK(PrepareCcc);
BENCHMARK(HullIntersects);
BENCHMARK(HullGap);
BENCHMARK(HullPointCircle);
BENCHMARK(SegmentPointPoint);
BENCHMARK_CAPTURE(StrategyOnCcc, thesis, vtp::Strategy::Thesis);
BENCHMARK_CAPTURE(StrategyOnCcc, regions13, vtp::Strategy::Regions13);
BENCHMARK_CAPTURE(StrategyOnCcc, hull, vtp::Strategy::Hull);
BENCHMARK_CAPTURE(StrategyOnCcc, sphere, vtp::Strategy::Sphere);
BENCHMARK_CAPTURE(StrategyOnCcc, segment, vtp::Strategy::Segment);
BENCHMARK(FrustumCoveredFraction);
BENCHMARK(CcdGjkIntersect);
BENCHMARK(CcdMprIntersect);
BENCHMARK(CcdGjkPenetration);
BENCHMARK(CcdAgreement)->Iterations(1);

BENCHMARK_MAIN();
