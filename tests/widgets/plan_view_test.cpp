// The plan view's model side (no rendering): compare mode's rows and views. (The replays
// it draws are tested in core: planning/search_replay_test.cpp, smoothing_record_test.cpp;
// the conic cut in geometry/frustum_cut_test.cpp.)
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
  // A plan without a path still shows how far its search went (the sphere strategy's "no
  // path" rows hid its 1 expansion and 45 edge tests).
  b.result.expanded = 1;
  b.result.edgesTested = 45;
  const auto again = comparisonRows(a, b);
  const auto find = [&](const std::string& name) {
    for (const ComparisonRow& r : again)
      if (r.name == name) return r.b;
    return std::string("absent");
  };
  EXPECT_EQ(find("expanded"), "1");
  EXPECT_EQ(find("edges tested"), "45");
  EXPECT_EQ(find("edges blocked"), "0");
  EXPECT_EQ(find("length (m)"), "no path");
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
