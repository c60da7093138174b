// The plan view's model side (no rendering): the search state replayed from the record's
// parents, the smoothing path replayed step by step, a frustum's conic cut of a disk against
// dense sampling, and compare mode's rows.
#include "vtp/widgets/plan_view.h"

#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "vtp/widgets/compare_view.h"

namespace vtp {
namespace {

// Search nodes 0..3 are portals, 4 the start, 5 the goal.
TEST(SearchState, BestPathFollowsTheRecordedParents) {
  Roadmap map;
  for (int k = 0; k < 4; ++k)
    map.portals.push_back(Portal{Disk{{double(k), 0, 0}, {1, 0, 0}, 0.5}, 0, 1});
  PlanRecords plan;
  plan.query.start = {-1, 0, 0};
  plan.query.goal = {5, 0, 0};
  SearchRecord& r = plan.search;
  r.startNode = 4;
  r.goalNode = 5;
  // The start reaches 0 and 1; 1 reaches 2 and 3, 3 reaches the goal; 0 is a dead end.
  const std::pair<std::uint32_t, std::uint32_t> free[] = {{4, 0}, {4, 1}, {1, 2}, {1, 3}, {3, 5}};
  for (const auto& [a, b] : free)
    r.edgeTests.push_back({a, b, 0, false, -1, 0, 1.0});
  r.edgeTests.push_back({1, 0, 0, true, 0, 0, 1.0});  // blocked: opens nothing
  r.expansions = {{4, 0, 5, kNoIndex}, {1, 2, 5, 4}, {0, 1, 6, 4}, {3, 4, 6, 1}, {5, 6, 6, 3}};
  const SearchState s0 = searchStateAt(map, plan, 0);
  EXPECT_TRUE(s0.closed.empty() && s0.open.empty() && s0.bestPath.empty());
  const SearchState s2 = searchStateAt(map, plan, 2);
  EXPECT_EQ(s2.closed, (std::vector<std::uint32_t>{1, 4}));
  EXPECT_EQ(s2.open, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(s2.bestPath, (std::vector<std::uint32_t>{4, 1}));
  const SearchState s3 = searchStateAt(map, plan, 3);
  EXPECT_EQ(s3.bestPath, (std::vector<std::uint32_t>{4, 0}));  // the node just expanded
  const SearchState s5 = searchStateAt(map, plan, 99);
  EXPECT_EQ(s5.bestPath, (std::vector<std::uint32_t>{4, 1, 3, 5}));
  EXPECT_EQ(s5.open, (std::vector<std::uint32_t>{2}));
}

// A path past an obstacle whose frustum crosses it (as the core smoothing tests).
struct SmoothingCase {
  SmoothingContext ctx;
  CoarsePath coarse;
  SmoothingCase(double shift) {
    ctx.focus = {3, -3, shift};
    const Ball o{{3, -1.5, shift}, 0.3};
    ctx.obstacles = {inflated(o, ctx.cameraRadius)};
    ctx.frusta = {*makeShadowFrustum(ctx.focus, o)};
    coarse.nodes.push_back({{0, 0, 0}, kNoIndex, std::nullopt, kNoIndex});
    const Vec3 inner[] = {{1, 0, 0}, {2, 0, 0.5}, {3, 0, 0.9}, {4, 0, 0.5}, {5, 0, 0}};
    for (std::size_t k = 0; k < std::size(inner); ++k)
      coarse.nodes.push_back({inner[k], static_cast<std::uint32_t>(k),
                              Disk{{inner[k].x, 0, 0}, {1, 0, 0}, 1.0}, kNoIndex});
    coarse.nodes.push_back({{6, 0, 0}, kNoIndex, std::nullopt, kNoIndex});
  }
};

TEST(SmoothingPathAt, ReplaysEveryIterationExactly) {
  int subdivided = 0;
  for (const double shift : {0.0, 0.2, 0.45}) {
    SmoothingCase c(shift);
    SmoothingParams params;
    params.threshold = 1e-12;
    params.maxIterations = 30;
    SmoothingRecord rec;
    const SmoothedPath s = smoothPath(c.coarse, c.ctx, params, &rec);
    subdivided += s.subdivisions;
    EXPECT_EQ(smoothingPathAt(rec, 0), rec.initial);
    for (std::size_t k = 0; k < rec.steps.size(); ++k) {
      const bool last =
          k + 1 == rec.steps.size() || rec.steps[k + 1].iteration != rec.steps[k].iteration;
      if (!last) continue;
      const auto it = static_cast<std::size_t>(rec.steps[k].iteration);
      EXPECT_EQ(smoothingPathAt(rec, static_cast<int>(k) + 1), rec.iterations[it])
          << "shift " << shift << " step " << k + 1;
    }
    EXPECT_EQ(smoothingPathAt(rec, 1 << 20), s.points);
    // Every subDivide step belongs to its adapted smoothing's record, no other step does.
    for (std::size_t k = 0; k < rec.steps.size(); ++k) {
      const auto* d = subdivisionOfStep(rec, static_cast<int>(k));
      EXPECT_EQ(d != nullptr, rec.steps[k].kind == SmoothingRecord::Step::Kind::SubDivide);
      if (d != nullptr) {
        EXPECT_EQ(d->node, rec.steps[k].node);
      }
    }
  }
  EXPECT_GT(subdivided, 0);
}

// Distance from p to the polylines.
double toPolylines(const std::vector<std::vector<Vec3>>& lines, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& l : lines) {
    if (l.size() == 1) best = std::min(best, distance(l[0], p));
    for (std::size_t i = 0; i + 1 < l.size(); ++i)
      best = std::min(best, distance(Segment{l[i], l[i + 1]}, p));
  }
  return best;
}

TEST(FrustumCut, LiesOnTheFrustumsBoundaryInTheDiskAndMissesNoCrossing) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int cut = 0, crossings = 0, chords = 0;
  for (int k = 0; k < 400; ++k) {
    SCOPED_TRACE(k);
    const Vec3 focus{0, 0, 0};
    const Ball ball{{u(rng) * 0.5, u(rng) * 0.5, 1.5 + u(rng) * 0.5}, 0.2 + 0.3 * (u(rng) + 1.0)};
    const auto f = makeShadowFrustum(focus, ball);
    ASSERT_TRUE(f);
    // Disks behind the ball, some straddling the near cap, various tilts (half of them
    // steep: hyperbolas and parabolas).
    const double tilt = k % 2 == 0 ? 0.8 : 4.0;
    const Disk d{{u(rng), u(rng), 1.7 + 1.5 * (u(rng) + 1.0)},
                 normalized(Vec3{u(rng) * tilt, u(rng) * tilt, 1.0}),
                 0.5 + (u(rng) + 1.0)};
    const auto lines = frustumCut(*f, d, 720);
    const Disk cap = touchingCircle(*f);
    for (const auto& l : lines)
      for (const Vec3& p : l) {
        EXPECT_NEAR(dot(d.normal, p - d.center), 0.0, 1e-9);
        EXPECT_LE(distance(p, d.center), d.radius + 1e-9);
        const Vec3 q = p - f->cone.vertex;
        const double along = dot(f->cone.axis, q);
        const bool onCone = std::abs(along - length(q) * f->cone.cosHalfAngle) < 1e-9 &&
                            along >= f->nearOffset - 1e-9;
        const bool onCap =
            std::abs(along - f->nearOffset) < 1e-9 && distance(p, cap.center) <= cap.radius + 1e-9;
        EXPECT_TRUE(onCone || onCap) << "a point off the frustum's boundary";
      }
    cut += lines.empty() ? 0 : 1;
    // Chords of the disk: where containment flips, the cut passes close by.
    const Vec3 e1 = anyPerpendicular(d.normal), e2 = cross(d.normal, e1);
    for (int c = 0; c < 12; ++c) {
      const double a = 2.0 * 3.141592653589793 * (c + 0.5 * (u(rng) + 1.0)) / 12.0;
      const Vec3 dir = e1 * std::cos(a) + e2 * std::sin(a);
      const Vec3 p0 = d.center - dir * (0.999 * d.radius), p1 = d.center + dir * (0.999 * d.radius);
      ++chords;
      constexpr int kSamples = 400;
      bool prev = contains(*f, p0);
      for (int s = 1; s <= kSamples; ++s) {
        const Vec3 p = lerp(p0, p1, s / double(kSamples));
        const bool in = contains(*f, p);
        if (in != prev) {
          ++crossings;
          const Vec3 x = lerp(p0, p1, (s - 0.5) / kSamples);
          EXPECT_LT(toPolylines(lines, x), 2.0 * d.radius / kSamples + 0.01 * d.radius)
              << "a crossing without a cut nearby";
        }
        prev = in;
      }
    }
  }
  EXPECT_GT(cut, 100);
  EXPECT_GT(crossings, 500);
  std::printf("[ frustum cut ] %d of 400 disks cut, %d crossings on %d chords\n", cut, crossings,
              chords);
}

TEST(FrustumCut, MissAndApexInThePlaneGiveNothing) {
  const auto f = makeShadowFrustum({0, 0, 0}, Ball{{0, 0, 2}, 0.5});
  ASSERT_TRUE(f);
  EXPECT_TRUE(frustumCut(*f, Disk{{5, 0, 4}, {0, 0, 1}, 1.0}).empty());  // beside the cone
  EXPECT_TRUE(frustumCut(*f, Disk{{0, 0, 0}, {1, 0, 0}, 3.0}).empty());  // holds the apex
  // A disk across the axis beyond the ball: one closed circle of radius 4 tan(half-angle).
  const auto c = frustumCut(*f, Disk{{0, 0, 4}, {0, 0, 1}, 3.0});
  ASSERT_EQ(c.size(), 1u);
  const double r = 4.0 * std::tan(std::asin(0.25));
  for (const Vec3& p : c[0])
    EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-9);
  EXPECT_NEAR(distance(c[0].front(), c[0].back()), 0.0, 2.0 * r * 3.1416 / 720 * 1.01);
}

TEST(ComparisonRows, NoPathAndValues) {
  PlanRecords a, b;
  a.result.status = PlanResult::Status::Ok;
  a.smoothedMetrics.length = 12.345;
  a.smoothedMetrics.visibility = 0.5;
  a.query.strategy = Strategy::Thesis;
  a.query.alpha = 2.0;
  const auto rows = comparisonRows(a, b);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0].name, "length (m)");
  EXPECT_EQ(rows[0].a, "12.35");
  EXPECT_EQ(rows[0].b, "no path");
  EXPECT_EQ(rows[1].a, "50.0");
  EXPECT_EQ(planLabel(a), "thesis, alpha 2.0");
}

TEST(CompareView, TwoLabelledSidesShareOneCameraAndStep) {
  CompareView view;
  auto a = std::make_shared<PlanRecords>(), b = std::make_shared<PlanRecords>();
  a->query.strategy = Strategy::Hull;
  b->query.strategy = Strategy::Segment;
  b->query.alpha = 0.0;
  view.setPlans(a, b);
  EXPECT_EQ(view.base(0).renderer()->GetActiveCamera(), view.base(1).renderer()->GetActiveCamera());
  EXPECT_EQ(view.camera(), view.base(1).renderer()->GetActiveCamera());
  EXPECT_EQ(view.view(0).compareLabel(), "A");
  EXPECT_EQ(view.view(1).compareLabel(), "B");
  EXPECT_NE(view.view(0).titleText(), view.view(1).titleText());
  EXPECT_NE(view.tableText().find("B: segment, alpha 0.0"), std::string::npos);
  view.setStage(PlanStage::Camera);
  EXPECT_EQ(view.view(1).stage(), PlanStage::Camera);
}

}  // namespace
}  // namespace vtp
