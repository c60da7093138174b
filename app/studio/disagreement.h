#pragma once
// "Find a disagreement": sample the seeded random cases until two strategies disagree.
// Pure and deterministic (case i of a seed is randomCase(seed * 1'000'003 + i)).

#include <cstdint>
#include <optional>

#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/predicate_case.h"

namespace vtp::studio {

struct Disagreement {
  PredicateCase found;
  int tries = 0;  // cases sampled, including the one found
};

// nullopt when maxTries cases agree. A strategy that gives no verdict on a case (sphere
// without a parent) never disagrees.
std::optional<Disagreement> findDisagreement(Strategy a, Strategy b, std::uint64_t seed,
                                             int maxTries,
                                             std::optional<CaseKind> kind = std::nullopt);

}  // namespace vtp::studio
