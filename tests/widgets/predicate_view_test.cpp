// The view's model side (no rendering, no X server needed): what it evaluates and how the
// step is kept in range.
#include "vtp/widgets/predicate_view.h"

#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include <cmath>

#include "vtp/geometry/random_cases.h"
#include "vtp/widgets/verdict_text.h"

namespace vtp {
namespace {

PredicateCase overlapping(const std::string& id = "overlapping") {
  PredicateCase c;
  c.id = id;
  c.kind = CaseKind::CircleCircle;
  const double s = std::sqrt(0.5);
  c.diskA = {{-0.4, 0, 0}, {s, 0, s}, 1.0};
  c.diskB = {{0.4, 0, 0}, {s, 0, -s}, 1.0};
  c.ball = {{0, 0, 0.3}, 0.15};
  return c;
}

TEST(PredicateView, EvaluatesAndClampsTheStep) {
  PredicateView view;
  view.setCase(overlapping());
  EXPECT_TRUE(view.result().overlapping);
  EXPECT_EQ(view.result().pointRegion, 1);
  ASSERT_GT(view.stepCount(), 0);
  EXPECT_EQ(view.stepCount(), static_cast<int>(view.trace().size()));
  view.setStep(100);
  EXPECT_EQ(view.step(), view.stepCount());
  view.setStep(-3);
  EXPECT_EQ(view.step(), 0);
  EXPECT_GT(view.renderer()->GetViewProps()->GetNumberOfItems(), 10);
}

TEST(PredicateView, EveryKindBuilds) {
  PredicateView view;
  PredicateCase c = overlapping();
  for (CaseKind k : {CaseKind::PointPoint, CaseKind::PointCircle, CaseKind::CircleCircle}) {
    c.kind = k;
    c.pointA = c.diskA.center;
    c.pointB = c.diskB.center;
    c.focus = Vec3{0, -3, 0};
    view.setCase(c);
    view.setStep(1);
    view.resetCamera(1.5);
    EXPECT_EQ(view.result().kind, k);
  }
  c.kind = CaseKind::SegmentFrustum;
  c.balls = {Ball{{0, -1.5, 0}, 0.3}};
  view.setCase(c);
  EXPECT_GT(view.result().covered.fraction, 0.0);
  EXPECT_EQ(view.stepCount(), 0);
}

TEST(VerdictText, LinesNameEveryStrategy) {
  PredicateView view;
  PredicateCase c = overlapping();
  c.parent = Ball{{0, 0, 0}, 1.5};
  view.setCase(c);
  const std::string lines = verdictLines(view.result());
  for (const char* s : {"thesis", "regions13", "hull", "segment", "sphere", "gap"})
    EXPECT_NE(lines.find(s), std::string::npos) << s;
  EXPECT_NE(caseTitle(c, view.result()).find("region 1"), std::string::npos);
  EXPECT_FALSE(strategiesDisagree(view.result(), Strategy::Hull, Strategy::Hull));
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A step that does not decide says what it found, and that finding is the geometry's: the
// closest rim points of circle-circle steps 2 and 3 (and the cone's apex at step 2) are
// outside the obstacle exactly when the line says "outside" (the name of the test alone,
// "closest rim point of D2 inside the obstacle -> on to step 4", read as its finding).
TEST(VerdictText, AStepThatGoesOnSaysWhatItFound) {
  const std::uint64_t seed = 424242;
  int checked = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const PredicateCase c = randomCase(seed * 1'000'003 + i,
                                       i % 2 == 0 ? CaseKind::CircleCircle : CaseKind::PointCircle);
    ThesisTrace trace;
    evaluate(c, &trace);
    const int n = thesisStepCount(c.kind);
    for (int k = 1; k < static_cast<int>(trace.size()); ++k) {
      const ThesisStep& s = trace[static_cast<std::size_t>(k - 1)];
      const std::string line = stepText(trace, k, n);
      ASSERT_FALSE(s.decided) << "seed " << seed << " case " << i << ": " << line;
      // Every step that goes on names a finding before "-> on to step".
      const std::size_t arrow = line.find(" -> on to step ");
      ASSERT_NE(arrow, std::string::npos) << line;
      const std::string head = std::string(s.title) + ": ";
      ASSERT_EQ(line.find(head), line.find(": ") + 2)
          << "seed " << seed << " case " << i << ": " << line;
      EXPECT_GT(arrow, line.find(head) + head.size())
          << "seed " << seed << " case " << i << ": " << line;
      const bool rimStep = c.kind == CaseKind::CircleCircle && (s.number == 2 || s.number == 3);
      const bool apexStep = c.kind == CaseKind::PointCircle && s.number == 2;
      if ((rimStep || apexStep) && !s.points.empty()) {
        EXPECT_FALSE(contains(c.ball, s.points[0])) << "seed " << seed << " case " << i;
        EXPECT_NE(line.find(": outside -> on to step"), std::string::npos)
            << "seed " << seed << " case " << i << ": " << line;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace vtp
