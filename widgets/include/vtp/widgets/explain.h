#pragma once
// The Explain panel's words: for the current step of any stage, what was computed, the
// numbers that decided it, and the thesis section it comes from (issue 16). Plain text for
// a student, built from the same records the views draw, so it always matches the picture.
// No VTK.

#include <string>

#include "vtp/geometry/oblique_cone.h"
#include "vtp/geometry/predicate_case.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {

struct Explanation {
  std::string title;   // "Search, step 12: expanded portal 40"
  std::string text;    // what was computed and why, with its numbers (paragraphs: "\n\n")
  std::string source;  // "thesis 3.1 and 3.2; SPEC 3"
};

// The Predicate Lab at thesis step `step` (0: none selected, the verdicts in words).
Explanation explainPredicateStep(const PredicateCase& c, const PredicateResult& r,
                                 const ThesisTrace& trace, int step);

// A roadmap stage at `step`, as RoadmapView shows it; lengths in the scene's unit
// (Planner::lengthUnit: "m" when it is 1, "units" otherwise).
Explanation explainRoadmapStep(const Roadmap& map, RoadmapStage stage, int step,
                               double lengthUnit = 1.0);

// A plan stage at `step`, as PlanView shows it; `edgeTest` is the obstacles stage's shown
// test (PlanView::shownEdgeTest, -1 for none). Lengths in the plan's unit
// (PlanRecords::lengthUnit).
Explanation explainPlanStep(const Roadmap& map, const PlanRecords& plan, PlanStage stage, int step,
                            int edgeTest);

// The explanation as the panel's HTML (title, paragraphs, source line).
std::string explanationHtml(const Explanation& e);

}  // namespace vtp
