#include "vtp/widgets/verdict_text.h"

#include <cstdio>
#include <sstream>

namespace vtp {
namespace {

std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

}  // namespace

std::string verdictLines(const PredicateResult& r) {
  std::ostringstream out;
  if (r.kind == CaseKind::SegmentFrustum) {
    out << "covered    " << format("%.4f", r.covered.fraction) << "\n";
    out << "intervals  " << r.covered.intervals.size();
    for (const auto& i : r.covered.intervals)
      out << "  [" << format("%.3f", i.t0) << ", " << format("%.3f", i.t1) << "]";
    return out.str();
  }
  out << "thesis     " << hitWord(r.thesis.intersects) << "  step " << r.thesis.step;
  if (r.thesis.region > 0) out << ", region " << r.thesis.region;
  out << "\n";
  out << "regions13  " << hitWord(r.regions13) << "\n";
  out << "hull       " << hitWord(r.hull) << "  gap " << format("%.4g", r.gap) << " m\n";
  out << "segment    " << hitWord(r.segment) << "\n";
  out << "sphere     " << (r.sphere ? hitWord(*r.sphere) : "-   ")
      << (r.sphere ? "" : "  (no parent)");
  return out.str();
}

std::string verdictSummary(const PredicateResult& r) {
  if (r.kind == CaseKind::SegmentFrustum)
    return "covered fraction " + format("%.4f", r.covered.fraction);
  std::ostringstream out;
  auto word = [](bool b) { return b ? "HIT" : "miss"; };
  out << "thesis " << word(r.thesis.intersects) << " (step " << r.thesis.step << ")"
      << " | regions13 " << word(r.regions13) << " | hull " << word(r.hull) << " (gap "
      << format("%.3g", r.gap) << " m) | segment " << word(r.segment);
  if (r.sphere) out << " | sphere " << word(*r.sphere);
  return out.str();
}

std::string caseTitle(const PredicateCase& c, const PredicateResult& r) {
  // "segment-frustum: segment-frustum" said nothing twice: an id that is the kind's name
  // stands alone.
  const std::string kind(kindName(c.kind));
  std::string t = c.id == kind ? kind : (c.id.empty() ? std::string("case") : c.id) + ": " + kind;
  if (c.kind == CaseKind::CircleCircle)
    t += r.overlapping ? ", overlapping disks" : ", disjoint disks";
  if (c.kind != CaseKind::SegmentFrustum) {
    t += r.pointRegion > 0 ? ", ball center in region " + std::to_string(r.pointRegion)
                           : ", ball center outside";
  }
  return t;
}

std::string stepText(const ThesisTrace& trace, int step) {
  if (step <= 0 || step > static_cast<int>(trace.size())) return {};
  const ThesisStep& s = trace[step - 1];
  std::string t = "Step " + std::to_string(s.number) + " (" + std::to_string(step) + " of " +
                  std::to_string(trace.size()) + "): " + s.title;
  t += s.decided ? (s.result ? " -> decided HIT" : " -> decided miss") : " -> undecided";
  return t;
}

}  // namespace vtp
