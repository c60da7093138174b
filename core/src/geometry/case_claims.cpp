#include "vtp/geometry/case_claims.h"

#include <cmath>
#include <sstream>

#include "vtp/geometry/predicate_case.h"

namespace vtp {
namespace {

std::string verdict(bool hit) {
  return hit ? "HIT" : "miss";
}

}  // namespace

bool CaseClaims::empty() const {
  return !overlapping && !pointRegion && !thesis && !thesisStep && !thesisRegion && !regions13 &&
         !hull && !segment && !sphere && !covered;
}

std::vector<std::string> unmetClaims(const CaseClaims& c, const PredicateResult& r) {
  std::vector<std::string> out;
  auto boolean = [&](const char* name, const std::optional<bool>& claim,
                     const std::optional<bool>& got, const std::string& detail = {}) {
    if (!claim) return;
    if (!got) {
      out.push_back(std::string(name) + ": claimed " + verdict(*claim) +
                    ", but the case does not compute it");
    } else if (*claim != *got) {
      out.push_back(std::string(name) + ": claimed " + verdict(*claim) + ", got " + verdict(*got) +
                    detail);
    }
  };
  auto integer = [&](const char* name, const std::optional<int>& claim, int got) {
    if (claim && *claim != got)
      out.push_back(std::string(name) + ": claimed " + std::to_string(*claim) + ", got " +
                    std::to_string(got));
  };
  const bool connection = r.kind != CaseKind::SegmentFrustum;
  const std::string thesisDetail = " (step " + std::to_string(r.thesis.step) + ")";
  if (c.overlapping && *c.overlapping != r.overlapping)
    out.push_back(std::string("overlapping: claimed ") + (*c.overlapping ? "true" : "false") +
                  ", got " + (r.overlapping ? "true" : "false"));
  integer("point_region", c.pointRegion, r.pointRegion);
  boolean("thesis", c.thesis, connection ? std::optional(r.thesis.intersects) : std::nullopt,
          thesisDetail);
  integer("thesis_step", c.thesisStep, r.thesis.step);
  integer("thesis_region", c.thesisRegion, r.thesis.region);
  boolean("regions13", c.regions13, connection ? std::optional(r.regions13) : std::nullopt);
  std::ostringstream gap;
  gap << " (gap " << r.gap << ")";
  boolean("hull", c.hull, connection ? std::optional(r.hull) : std::nullopt, gap.str());
  boolean("segment", c.segment, connection ? std::optional(r.segment) : std::nullopt);
  boolean("sphere", c.sphere, r.sphere);
  if (c.covered) {
    if (connection) {
      out.push_back("covered: claimed, but only segment-frustum cases compute it");
    } else if (!(std::fabs(*c.covered - r.covered.fraction) <= 1e-6)) {
      std::ostringstream s;
      s.precision(9);
      s << "covered: claimed " << *c.covered << ", got " << r.covered.fraction;
      out.push_back(s.str());
    }
  }
  return out;
}

}  // namespace vtp
