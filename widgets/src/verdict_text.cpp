#include "vtp/widgets/verdict_text.h"

#include <cstdio>
#include <cstring>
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

int thesisStepCount(CaseKind kind) {
  switch (kind) {
    case CaseKind::CircleCircle:
      return 8;  // thesis 3.3.2, with the midpoint test and the regions of overlapping disks
    case CaseKind::PointCircle:
      return 7;  // 3.3.1
    case CaseKind::PointPoint:
      return 3;  // the segment test
    case CaseKind::SegmentFrustum:
      return 0;
  }
  return 0;
}

std::string passOutcome(const ThesisStep& s) {
  if (s.decided) return {};
  // The recorded numbers end ": <finding>, go on" (geometry/ccc.cpp, oblique_cone.cpp,
  // segment.cpp).
  const std::size_t colon = s.why.rfind(": ");
  if (colon == std::string::npos) return {};
  std::string found = s.why.substr(colon + 2);
  for (const char* tail : {", go on", "go on"})
    if (found.size() >= std::strlen(tail) &&
        found.compare(found.size() - std::strlen(tail), std::string::npos, tail) == 0) {
      found.erase(found.size() - std::strlen(tail));
      break;
    }
  if (found.empty() || found.size() > 60 || found.find('\n') != std::string::npos) return {};
  return found;
}

std::string stepText(const ThesisTrace& trace, int step, int procedureSteps) {
  if (step <= 0 || step > static_cast<int>(trace.size())) return {};
  const ThesisStep& s = trace[static_cast<std::size_t>(step - 1)];
  // "Step 7 of 8", the thesis's numbering; "(7 of 7)" counted the steps this case took and
  // hid the procedure's length, and "obstacle center inside the volume -> decided miss"
  // read as a contradiction (a review): a deciding test now says its answer.
  std::string t = "Step " + std::to_string(s.number) +
                  (procedureSteps > 0 ? " of " + std::to_string(procedureSteps) : "") + ": " +
                  s.title;
  const bool regionStep = s.number == 8 && procedureSteps == 8;  // decided by a region
  if (s.decided) {
    const std::string verdict = s.result ? "HIT" : "miss";
    t += regionStep ? " -> decides " + verdict
                    : std::string(" -> ") + (s.result ? "yes" : "no") + ", so " + verdict +
                          " (decided here)";
  } else if (step < static_cast<int>(trace.size())) {
    const std::string found = passOutcome(s);
    if (!found.empty()) t += ": " + found;
    t += " -> on to step " + std::to_string(trace[static_cast<std::size_t>(step)].number);
  } else {
    t += " -> not decided";
  }
  return t;
}

}  // namespace vtp
