// The view's model side (no rendering, no X server needed): what it evaluates and how the
// step is kept in range.
#include "vtp/widgets/predicate_view.h"

#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include <cmath>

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
