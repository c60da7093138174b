// The Explain panel's words for the Predicate Lab (explain.h): the case's verdicts, and
// each thesis step with the numbers that decided it.

#include <cctype>
#include <cmath>

#include "view_text.h"
#include "vtp/widgets/explain.h"
#include "vtp/widgets/verdict_text.h"

namespace vtp {
namespace {

// "Closest rim point of D1" -> "closest rim point of D1" (a name starting with a capital
// letter and a lower-case one, so "D1's plane" keeps its capital).
std::string lowerFirst(const std::string& t) {
  std::string out = t;
  if (out.size() > 1 && std::isupper(static_cast<unsigned char>(out[0])) &&
      std::islower(static_cast<unsigned char>(out[1])))
    out[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(out[0])));
  return out;
}

std::string kindText(CaseKind k) {
  switch (k) {
    case CaseKind::PointPoint:
      return "a point-to-point connection (a segment)";
    case CaseKind::PointCircle:
      return "a point-to-circle connection (an oblique cone)";
    case CaseKind::CircleCircle:
      return "a circle-to-circle connection (CCC)";
    case CaseKind::SegmentFrustum:
      return "a camera segment against shadow frusta";
  }
  return "";
}

Explanation predicateSummary(const PredicateCase& c, const PredicateResult& r) {
  Explanation e;
  e.title = "Predicate Lab: " + (c.id.empty() ? std::string("the case") : c.id);
  e.source = c.kind == CaseKind::CircleCircle  ? "thesis 3.4 (CCC, regions: Fig. 3.5)"
             : c.kind == CaseKind::PointCircle ? "thesis 3.3 (oblique cone)"
             : c.kind == CaseKind::PointPoint  ? "thesis 3.2 (segment)"
                                               : "thesis 4.1 (shadow frusta)";
  if (c.kind == CaseKind::SegmentFrustum) {
    e.text =
        "The camera moves along the segment. Behind each obstacle ball, seen from the focus, "
        "lies its shadow frustum: a camera there cannot see the focus. The frusta cover " +
        view_text::fixed(r.covered.fraction * 100.0, 1) + " % of the segment.";
    return e;
  }
  e.text = "Does the obstacle ball (center " + view_text::vec(c.ball.center) + ", radius " +
           view_text::fixed(c.ball.radius, 3) + ") meet " + kindText(c.kind) + "?\n\n";
  // A case with a focus also shows the ball's shadow frustum (thesis 4.1): the cone from
  // the focus around the ball, beyond the circle where it touches the ball.
  if (c.focus) {
    const double d = distance(*c.focus, c.ball.center);
    e.text += d > c.ball.radius
                  ? "Seen from the focus " + view_text::vec(*c.focus) + ", " +
                        view_text::fixed(d, 3) +
                        " m away, the ball casts a shadow frustum of half-angle asin(r / d) = " +
                        view_text::fixed(std::asin(c.ball.radius / d), 3) +
                        " rad: a camera in it cannot see the focus. The volume tests below "
                        "ask only whether the ball blocks the connection; the shadow lowers "
                        "the visibility of the edges that pass through it (thesis 4.1).\n\n"
                  : "The focus " + view_text::vec(*c.focus) +
                        " is inside the ball: it casts no shadow frustum.\n\n";
  }
  e.text += "The thesis's procedure says " + std::string(r.thesis.intersects ? "hit" : "miss") +
            ", decided at step " + std::to_string(r.thesis.step);
  if (r.thesis.region > 0)
    e.text += " (the center lies in region " + std::to_string(r.thesis.region) + ")";
  e.text += ". The conservative hull test says " + std::string(r.hull ? "hit" : "miss") + " (gap " +
            view_text::fixed(r.gap, 3) +
            " m: the distance from the ball to the volume's convex hull, 0 "
            "when they touch or overlap).";
  if (r.thesis.intersects != r.hull && !r.thesis.intersects && r.regions13 == r.thesis.intersects)
    e.text +=
        "\n\nThey disagree by design: the thesis tests regions 1 and 3 only (thesis 3.4, "
        "option 2), and the ball meets the volume elsewhere. Step through the thesis's steps "
        "(Ctrl+Right) to see where it decides.";
  else if (r.thesis.intersects != r.hull)
    e.text +=
        "\n\nThey disagree: step through the thesis's steps (Ctrl+Right) to see which "
        "shortcut decides wrongly here.";
  else
    e.text +=
        "\n\nSelect a step (Ctrl+Right) to see what it computed and the numbers that "
        "decided it.";
  return e;
}

}  // namespace

Explanation explainPredicateStep(const PredicateCase& c, const PredicateResult& r,
                                 const ThesisTrace& trace, int step) {
  if (step <= 0 || step > static_cast<int>(trace.size())) return predicateSummary(c, r);
  const ThesisStep& s = trace[static_cast<std::size_t>(step - 1)];
  Explanation e;
  // The title names the step's test and its outcome (the test's name alone read as a
  // finding: "closest rim point of D2 inside the obstacle" over "outside, go on").
  e.title = "Thesis step " + std::to_string(s.number) + " (" + lowerFirst(s.title) + "): " +
            (s.decided ? std::string("decides ") + (s.result ? "hit" : "miss")
                       : (passOutcome(s).empty() ? std::string() : passOutcome(s) + "; ") +
                             "goes on to step " + std::to_string(s.number + 1));
  e.source = (c.kind == CaseKind::CircleCircle  ? "thesis 3.4.1, step "
              : c.kind == CaseKind::PointCircle ? "thesis 3.3.1, step "
                                                : "thesis 3.2.1, step ") +
             std::to_string(s.number);
  if (c.kind == CaseKind::CircleCircle && s.number >= 2 && s.number <= 4)
    e.source += " (closest point on a circle: appendix A.1)";
  else if (c.kind == CaseKind::CircleCircle && s.number == 7)
    e.source += " (midpoint test: appendix A.3)";
  else if (c.kind == CaseKind::CircleCircle && s.number == 8)
    e.source += " (regions: Fig. 3.5)";
  e.text = s.why.empty() ? std::string("(no numbers recorded for this step)") : s.why;
  e.text += ".\n\n";
  // The exact answer for the same volume: regions 1 and 3 of a circle-circle connection
  // (the thesis's volume), the convex hull otherwise.
  const bool exact = c.kind == CaseKind::CircleCircle ? r.regions13 : r.hull;
  if (s.decided && s.result != exact)
    e.text += "This step decides: " + std::string(s.result ? "hit" : "miss") +
              ". That is wrong here: the exact test of the same volume says " +
              (exact ? std::string("hit") : "miss (gap " + view_text::fixed(r.gap, 3) + " m)") +
              ". The thesis's shortcut errs on this case: its false " +
              (s.result ? "positive." : "negative.");
  else if (s.decided)
    e.text += "This step decides: " + std::string(s.result ? "hit" : "miss") + ".";
  else
    e.text += "This step does not decide; the procedure goes on to step " +
              std::to_string(s.number + 1) + ".";
  return e;
}

}  // namespace vtp
