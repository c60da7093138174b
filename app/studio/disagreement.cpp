#include "disagreement.h"

#include <string>

#include "vtp/geometry/random_cases.h"
#include "vtp/widgets/verdict_text.h"

namespace vtp::studio {

std::optional<Disagreement> findDisagreement(Strategy a, Strategy b, std::uint64_t seed,
                                             int maxTries, std::optional<CaseKind> kind) {
  for (int i = 0; i < maxTries; ++i) {
    PredicateCase c = randomCase(seed * 1'000'003ULL + static_cast<std::uint64_t>(i), kind);
    if (c.kind == CaseKind::SegmentFrustum) continue;
    if (strategiesDisagree(evaluate(c), a, b)) {
      c.id = std::string(name(a)) + "-vs-" + std::string(name(b)) + "-seed" + std::to_string(seed) +
             "-case" + std::to_string(i);
      return Disagreement{c, i + 1};
    }
  }
  return std::nullopt;
}

}  // namespace vtp::studio
