#pragma once
// What an example case exists to show, stated in its file ("expect") and checked against
// evaluate(): an example called a false negative must be one. Every claim is optional.

#include <optional>
#include <string>
#include <vector>

namespace vtp {

struct PredicateResult;

struct CaseClaims {
  std::optional<bool> overlapping;  // circle-circle: D1 and D2 meet
  std::optional<int> pointRegion;   // region (0 to 4) of the ball's center
  std::optional<bool> thesis;       // the thesis's verdict (true: HIT)
  std::optional<int> thesisStep;    // the step that decided
  std::optional<int> thesisRegion;  // the region found at step 8
  std::optional<bool> regions13;
  std::optional<bool> hull;
  std::optional<bool> segment;
  std::optional<bool> sphere;
  std::optional<double> covered;  // segment-frustum: the covered fraction, to 1e-6

  bool empty() const;
};

// One line per claim the result does not meet ("thesis: claimed miss, got HIT (step 7)").
std::vector<std::string> unmetClaims(const CaseClaims& claims, const PredicateResult& result);

}  // namespace vtp
