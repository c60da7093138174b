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

// "Step 3 of 8: <title>: decided HIT" or "...: undecided".
std::string stepText(const ThesisTrace& trace, int step);

// (verdictOf and strategiesDisagree are the core's: vtp/geometry/predicate_case.h.)

}  // namespace vtp
