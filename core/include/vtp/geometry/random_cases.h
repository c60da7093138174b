#pragma once
// Seeded random predicate cases, shared by `vtp predicate --random`, the lab's "Find a
// disagreement" and the property tests. Deterministic in the seed on every platform
// (own generator and distributions, no std:: distributions).
//
// The mix includes the near-degenerate constellations: balls within 1e-9 to 1e-3 of
// touching the volume, almost parallel and coplanar disks, balls near the crossing line
// of overlapping disks, zero-radius balls, roadmap-like disks cut from overlapping spheres.

#include <cstdint>
#include <optional>

#include "vtp/geometry/predicate_case.h"
#include "vtp/support/splitmix.h"

namespace vtp {

// The random cases' generator: SplitMix64 with the distributions the cases need.
class Rng : public SplitMix64 {
 public:
  explicit Rng(std::uint64_t seed) : SplitMix64(seed) {}
  double normal();  // standard normal (Box-Muller)
  Vec3 unitVector();
  Vec3 inBall(double radius);  // uniform in the ball of that radius around 0
  int below(int n);            // uniform in [0, n), from the high bits
};

// One case of the given kind (or of a random connection kind when kind is empty).
// Case i of a seed is randomCase(seed * 1'000'003 + i, ...), so cases can be replayed
// one by one.
PredicateCase randomCase(std::uint64_t seed, std::optional<CaseKind> kind = std::nullopt);

}  // namespace vtp
