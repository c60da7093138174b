#pragma once
// Plain-text descriptions of a predicate result, shared by the view's caption, the
// verdict panel and the status bar.

#include <optional>
#include <string>

#include "vtp/geometry/predicate_case.h"

namespace vtp {

// "hit" / "miss".
inline const char* hitWord(bool hit) {
  return hit ? "HIT " : "miss";
}

// One line per strategy, aligned for a monospace font:
//   thesis     HIT   step 7, region 1
//   regions13  HIT
//   hull       HIT   gap 0.000
//   segment    miss
//   sphere     -     (no parent)
std::string verdictLines(const PredicateResult& r);

// "thesis HIT (step 7) · regions13 HIT · hull HIT · segment miss", one line.
std::string verdictSummary(const PredicateResult& r);

// A title for the case: "<id>: circle-circle, overlapping disks".
std::string caseTitle(const PredicateCase& c, const PredicateResult& r);

// The thesis procedure's length for a case kind: 8 steps for circle-circle, 7 for
// point-circle, 3 for the segment test, 0 for segment-frustum (no procedure).
int thesisStepCount(CaseKind kind);
// "Step 7 of 8: <title> -> no, so miss (decided here)", "Step 3 of 8: <title>: outside ->
// on to step 4" (not decided there); procedureSteps 0 leaves "of N" out.
std::string stepText(const ThesisTrace& trace, int step, int procedureSteps);
// What a step that did not decide found, from the end of its recorded numbers ("outside",
// "they meet", "the line misses the obstacle too"); empty when it recorded none. A test's
// name alone ("closest rim point of D2 inside the obstacle -> on to step 4") read as its
// finding.
std::string passOutcome(const ThesisStep& s);

// (verdictOf and strategiesDisagree are the core's: vtp/geometry/predicate_case.h.)

}  // namespace vtp
