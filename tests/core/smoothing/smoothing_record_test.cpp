// The smoothing record (SPEC 7 stage `smoothing`): every adapted smoothing records its
// subDivide calls and the points they inserted; accepted points are in the smoothed path, in
// order and frozen; recording changes nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "disk_path.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/smoothing/smoothing_replay.h"

namespace vtp {
namespace {

using Step = SmoothingRecord::Step;

using testing_support::diskPath;

// A focus below the path, an obstacle between, its frustum across the straight line at
// x = 3 (as smoother_test's FrustumFixture), moved along z by `shift`.
struct FrustumCase {
  SmoothingContext ctx;
  CoarsePath coarse;
};
FrustumCase frustumSetup(double shift, double obstacleRadius) {
  FrustumCase s;
  s.ctx.focus = {3, -3, shift};
  const Ball o{{3, -1.5, shift}, obstacleRadius};
  s.ctx.obstacles = {inflated(o, s.ctx.cameraRadius)};
  s.ctx.frusta = {*makeShadowFrustum(s.ctx.focus, o)};
  s.coarse = diskPath({0, 0, 0}, {{1, 0, 0}, {2, 0, 0.5}, {3, 0, 0.9}, {4, 0, 0.5}, {5, 0, 0}},
                      {6, 0, 0}, 1.0);
  return s;
}

TEST(SmoothingRecord, SubDivideRecordsTheInsertedPointsAndWhetherTheyWereKept) {
  int accepted = 0, rejected = 0, runs = 0;
  for (const double shift : {0.0, 0.2, -0.3, 0.45}) {
    for (const double radius : {0.2, 0.3, 0.45}) {
      for (const int depth : {1, 2, 4}) {
        SCOPED_TRACE(testing::Message()
                     << "shift " << shift << " radius " << radius << " depth " << depth);
        const FrustumCase setup = frustumSetup(shift, radius);
        SmoothingParams params;
        params.subdivideDepth = depth;
        params.threshold = 1e-12;
        params.maxIterations = 30;
        SmoothingRecord record;
        const SmoothedPath s = smoothPath(setup.coarse, setup.ctx, params, &record);
        // Recording changes nothing.
        const SmoothedPath plain = smoothPath(setup.coarse, setup.ctx, params);
        EXPECT_EQ(plain.points, s.points);
        EXPECT_EQ(plain.subdivisions, s.subdivisions);
        ++runs;

        // Every subDivide step belongs to exactly one record, in order.
        std::vector<int> owner(record.steps.size(), -1);
        int kept = 0;
        for (std::size_t d = 0; d < record.subdivisions.size(); ++d) {
          const auto& sd = record.subdivisions[d];
          ASSERT_GT(sd.calls, 0);
          ASSERT_LE(static_cast<std::size_t>(sd.firstStep + sd.calls), record.steps.size());
          int deepest = 0;
          for (int k = sd.firstStep; k < sd.firstStep + sd.calls; ++k) {
            const Step& st = record.steps[static_cast<std::size_t>(k)];
            EXPECT_EQ(st.kind, Step::Kind::SubDivide);
            EXPECT_EQ(st.node, sd.node);
            EXPECT_EQ(st.owner, sd.owner);
            EXPECT_EQ(st.iteration, sd.iteration);
            EXPECT_EQ(owner[static_cast<std::size_t>(k)], -1);
            owner[static_cast<std::size_t>(k)] = static_cast<int>(d);
            deepest = std::max(deepest, st.depth);
          }
          EXPECT_EQ(sd.depth, deepest);
          EXPECT_LE(sd.depth, depth);
          EXPECT_EQ(record.steps[static_cast<std::size_t>(sd.firstStep)].depth, 1);
          // The points are the calls' projections, at most 2^depth - 1 of them.
          EXPECT_LE(sd.points.size(), static_cast<std::size_t>((1 << depth) - 1));
          for (const Vec3& p : sd.points) {
            bool found = false;
            for (int k = sd.firstStep; k < sd.firstStep + sd.calls; ++k)
              found = found || record.steps[static_cast<std::size_t>(k)].after == p;
            EXPECT_TRUE(found);
          }
          if (!sd.accepted) {
            ++rejected;
            continue;
          }
          ++accepted;
          ++kept;
          // Accepted points: consecutive in the smoothed path, in order, frozen, owned by the
          // node they replaced.
          ASSERT_FALSE(sd.points.empty());
          const auto at =
              std::search(s.points.begin(), s.points.end(), sd.points.begin(), sd.points.end());
          ASSERT_NE(at, s.points.end()) << "subdivision " << d << " not in the smoothed path";
          const auto i = static_cast<std::size_t>(at - s.points.begin());
          for (std::size_t k = 0; k < sd.points.size(); ++k) {
            EXPECT_TRUE(s.frozen[i + k]);
            EXPECT_EQ(s.owner[i + k], sd.owner);
          }
        }
        for (std::size_t k = 0; k < record.steps.size(); ++k)
          if (record.steps[k].kind == Step::Kind::SubDivide) {
            EXPECT_GE(owner[k], 0) << "step " << k;
          }
        EXPECT_EQ(kept, s.subdivisions);
      }
    }
  }
  EXPECT_EQ(runs, 36);
  EXPECT_GT(accepted, 0);
  std::printf("[ subDivide records ] %d accepted, %d rejected\n", accepted, rejected);
}

// Replaying the record (smoothingPathAt: moves, skips, accepted subDivides) reproduces every
// iteration's path exactly: what the GUI's smoothing stage draws.
TEST(SmoothingRecord, ReplayGivesEveryIterationsPath) {
  int subdivided = 0;
  for (const double shift : {0.0, 0.2, 0.45}) {
    const FrustumCase setup = frustumSetup(shift, 0.3);
    SmoothingParams params;
    params.threshold = 1e-12;
    params.maxIterations = 30;
    SmoothingRecord rec;
    const SmoothedPath s = smoothPath(setup.coarse, setup.ctx, params, &rec);
    subdivided += s.subdivisions;
    EXPECT_EQ(smoothingPathAt(rec, 0), rec.initial);
    for (std::size_t k = 0; k < rec.steps.size(); ++k) {
      const bool last =
          k + 1 == rec.steps.size() || rec.steps[k + 1].iteration != rec.steps[k].iteration;
      if (!last) continue;
      const auto it = static_cast<std::size_t>(rec.steps[k].iteration);
      ASSERT_LT(it, rec.iterations.size());
      EXPECT_EQ(smoothingPathAt(rec, static_cast<int>(k) + 1), rec.iterations[it])
          << "shift " << shift << " step " << k + 1;
    }
    EXPECT_EQ(smoothingPathAt(rec, 1 << 20), s.points);
    // Every subDivide step belongs to its adapted smoothing's record, no other step does.
    for (std::size_t k = 0; k < rec.steps.size(); ++k) {
      const auto* d = subdivisionOfStep(rec, static_cast<int>(k));
      EXPECT_EQ(d != nullptr, rec.steps[k].kind == Step::Kind::SubDivide);
      if (d != nullptr) {
        EXPECT_EQ(d->node, rec.steps[k].node);
      }
    }
  }
  EXPECT_GT(subdivided, 0);
}

}  // namespace
}  // namespace vtp
