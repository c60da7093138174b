#pragma once
// The sphere sampler of SPEC 2.1: spheres of free space from a seeded low-discrepancy
// sequence of candidates (R3 sequence of Roberts, with a seeded Cranley-Patterson shift).
//
// The spheres are usable balls of the configuration space of a camera of radius rc_b
// (SamplerParams::cameraRadius, SPEC 2.0). Candidate n is rejected when it lies inside an
// existing ball or inside geometry, or when its usable radius min(distance to geometry -
// rc_b - clearanceEpsilon L, r_max, distance to the nearest center - centerEpsilon L) is
// below r_min (L: the domain's diagonal). Coverage is
// that of the free configuration space: domain points outside geometry and at least rc_b
// from it. Sampling stops when the
// stopping estimate of coverage (a fixed Monte Carlo sample, stream 1 of the seed) reaches
// the target, after rejectionBudget consecutive rejections (unless r_min may still be
// halved, SamplerParams::rMinHalvings), or at maxSpheres.
//
// Determinism: the geometry queries of a fixed-size batch of candidates run in parallel;
// accept/reject is decided serially in candidate order, so the result depends on the seed
// and parameters only, never on the thread count.

#include <cstdint>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/aabb.h"
#include "vtp/support/progress.h"

namespace vtp {

class RayScene;

struct SamplerResult {
  std::vector<Ball> spheres;
  std::vector<SphereInsertion> insertions;
  SamplerCounts counts;
  double stoppingCoverage = 0.0;
  double rMin = 0.0;  // the r_min in force at the end (after SamplerParams::rMinHalvings)
  // When the sampler stopped early because the sphere limit could not be enough (a build
  // that refuses a short coverage, SamplerParams::requireCoverage or refuseAtSphereLimit):
  // the spheres a linear extrapolation of the last window's coverage gain needs in all (a
  // lower bound: the gain per sphere only falls as the free space fills). Else 0.
  std::uint64_t projectedSpheres = 0;
};

// Point n of the shifted R3 sequence in the unit cube (the candidate before scaling).
Vec3 r3Point(std::uint64_t n, const Vec3& shift);
// The seeded shift of the candidate sequence.
Vec3 r3Shift(std::uint64_t seed);

// threads <= 0: all cores. Throws BuildCancelled when progress->cancel is set.
SamplerResult sampleSpheres(const RayScene& scene, const Aabb& domain, const SamplerParams& params,
                            int threads, Progress* progress = nullptr,
                            std::uint32_t maxSpheres = 0xffffffffu);

// Fraction of free configuration-space points (domain points outside geometry and at
// least cameraRadius from it) covered by at least one ball: `samples` uniform pseudo-random
// points of stream `stream` of the seed. The roadmap reports stream 2; the sampler stops on
// stream 1.
double estimateCoverage(const RayScene& scene, const Aabb& domain, const std::vector<Ball>& spheres,
                        int samples, std::uint64_t seed, std::uint64_t stream, int threads,
                        double cameraRadius = 0.0);

}  // namespace vtp
