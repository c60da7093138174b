#include "vtp/roadmap/sphere_sampler.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>

#include "../support/parallel.h"
#include "sphere_grid.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/support/splitmix.h"

namespace vtp {
namespace {

// Candidates evaluated per parallel batch. Fixed (not derived from the thread count), so
// the batches and hence the result are the same for every thread count.
constexpr std::size_t kBatch = 512;

// R3 generators 1/phi^k (phi = 1.2207440846..., the plastic number) as 64-bit fixed point,
// so that point n is exact for every n.
constexpr std::uint64_t kAlpha[3] = {0xd1b54a32d192ed03ULL, 0xabc98388fb8fac02ULL,
                                     0x8cb92ba72f3d8dd7ULL};

std::uint64_t fixedPoint(double u) {
  return static_cast<std::uint64_t>(u * 0x1.0p64);
}

Vec3 inDomain(const Aabb& d, const Vec3& u) {
  const Vec3 s = d.size();
  return {d.lo.x + u.x * s.x, d.lo.y + u.y * s.y, d.lo.z + u.z * s.z};
}

// The stream-th independent sample of the seed: uniform pseudo-random domain points.
std::vector<Vec3> uniformPoints(const Aabb& d, int count, std::uint64_t seed,
                                std::uint64_t stream) {
  SplitMix64 rng(pairSeed(seed, 0xc0febabeu, static_cast<std::uint32_t>(stream)));
  std::vector<Vec3> points(static_cast<std::size_t>(std::max(0, count)));
  for (Vec3& p : points) {
    const double x = rng.uniform(), y = rng.uniform(), z = rng.uniform();
    p = inDomain(d, {x, y, z});
  }
  return points;
}

// A point of the free configuration space: outside geometry and at least rc from it.
bool configurationFree(const RayScene& scene, const Vec3& p, double cameraRadius) {
  if (scene.inside(p)) return false;
  return !(cameraRadius > 0.0) || scene.distanceToGeometry(p, cameraRadius) >= cameraRadius;
}

std::vector<std::uint8_t> freeFlags(const RayScene& scene, const std::vector<Vec3>& points,
                                    double cameraRadius, const detail::ParallelRunner& runner) {
  std::vector<std::uint8_t> free(points.size(), 0);
  runner.forChunks(points.size(), 256, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k != end; ++k)
      free[k] = configurationFree(scene, points[k], cameraRadius) ? 1 : 0;
  });
  return free;
}

struct Candidate {
  Vec3 p;
  bool insideSphere = false;
  bool insideGeometry = false;
  double clearance = 0.0;
};

}  // namespace

Vec3 r3Shift(std::uint64_t seed) {
  SplitMix64 rng(pairSeed(seed, 0x5eedu, 0x3u));
  const double x = rng.uniform(), y = rng.uniform(), z = rng.uniform();
  return {x, y, z};
}

Vec3 r3Point(std::uint64_t n, const Vec3& shift) {
  const auto coord = [n](double s, std::uint64_t alpha) {
    const std::uint64_t v = fixedPoint(s) + n * alpha;  // wraps: the fractional part
    return static_cast<double>(v >> 11) * 0x1.0p-53;
  };
  return {coord(shift.x, kAlpha[0]), coord(shift.y, kAlpha[1]), coord(shift.z, kAlpha[2])};
}

SamplerResult sampleSpheres(const RayScene& scene, const Aabb& domain, const SamplerParams& params,
                            int threads, Progress* progress, std::uint32_t maxSpheres) {
  SamplerResult out;
  out.rMin = params.rMin;
  if (domain.empty() || !(params.rMax > 0.0) || params.rMin > params.rMax) return out;
  const detail::ParallelRunner runner(threads);

  // The stopping estimate: a fixed sample of free points (stream 1), covered flags.
  const std::vector<Vec3> samples = uniformPoints(domain, params.coverageSamples, params.seed, 1);
  const double rc = std::max(0.0, params.cameraRadius);
  const double diagonal = length(domain.size());
  const double clearanceMargin = params.clearanceEpsilon * diagonal;
  const double centerMargin = params.centerEpsilon * diagonal;
  const std::vector<std::uint8_t> sampleFree = freeFlags(scene, samples, rc, runner);
  std::vector<std::uint8_t> covered(samples.size(), 0);
  std::size_t freeCount = 0, coveredCount = 0;
  const double cell = params.rMax + centerMargin;
  detail::PointGrid sampleGrid(cell);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!sampleFree[k]) continue;
    ++freeCount;
    sampleGrid.insert(static_cast<std::uint32_t>(k), samples[k]);
  }
  const auto coverage = [&] {
    return freeCount == 0 ? 1.0 : static_cast<double>(coveredCount) / freeCount;
  };
  if (coverage() >= params.coverage) {
    out.counts.stop = SamplerCounts::StopReason::Coverage;
    out.stoppingCoverage = coverage();
    return out;
  }

  // Centers, for containment (radius <= rMax <= cell) and nearest-center queries.
  detail::PointGrid centers(cell);
  const auto insideSphere = [&](const Vec3& p) {
    bool inside = false;
    centers.forEachNear(p, [&](std::uint32_t id) {
      if (!inside && contains(out.spheres[id], p)) inside = true;
    });
    return inside;
  };

  const Vec3 shift = r3Shift(params.seed);
  std::vector<Candidate> batch(kBatch);
  std::uint64_t next = 0;
  std::uint32_t consecutive = 0;
  std::uint32_t rejectedSinceLast = 0;
  int batchesSinceReport = 0;
  double rMin = params.rMin;
  int halvingsLeft = std::max(0, params.rMinHalvings);
  // A build that refuses a coverage short of its target at the sphere limit need not
  // sample up to the limit to learn that (a 12-triangle box at coverage 0.99 sampled for
  // minutes towards 100,000 balls): once r_min can shrink no more, every `window` balls the
  // coverage gained over the window, extrapolated linearly, says how many balls the target
  // needs at least; beyond 1.5 times the limit the sampler stops there.
  const bool refusesShort = params.requireCoverage || params.refuseAtSphereLimit;
  const std::size_t window = std::max<std::size_t>(2000, maxSpheres / 50);
  std::size_t windowStart = 0;
  double windowCoverage = 0.0;
  for (;;) {
    if (progress != nullptr && progress->cancelled()) throw BuildCancelled();
    // Geometry queries of the batch, in parallel; the sphere state is read-only here.
    runner.forChunks(kBatch, 16, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k) {
        Candidate& c = batch[k];
        c = Candidate{inDomain(domain, r3Point(next + k, shift))};
        c.insideSphere = insideSphere(c.p);
        if (c.insideSphere) continue;
        c.insideGeometry = scene.inside(c.p);
        if (c.insideGeometry) continue;
        c.clearance = scene.distanceToGeometry(c.p, params.rMax + rc + clearanceMargin);
      }
    });

    // Accept or reject in candidate order.
    for (std::size_t k = 0; k < kBatch; ++k) {
      const Candidate& c = batch[k];
      ++out.counts.candidates;
      bool accepted = false;
      if (c.insideSphere || insideSphere(c.p)) {
        ++out.counts.insideSphere;
      } else if (c.insideGeometry) {
        ++out.counts.insideGeometry;
      } else {
        // The usable radius (SPEC 2.0): the clearance beyond rc_b.
        double r = std::min(c.clearance - rc - clearanceMargin, params.rMax);
        centers.forEachNear(c.p, [&](std::uint32_t id) {
          r = std::min(r, distance(out.spheres[id].center, c.p) - centerMargin);
        });
        if (r >= rMin && r > 0.0) {
          accepted = true;
          const auto id = static_cast<std::uint32_t>(out.spheres.size());
          out.spheres.push_back({c.p, r});
          centers.insert(id, c.p);
          sampleGrid.forEachNear(c.p, [&](std::uint32_t s) {
            if (!covered[s] && contains(out.spheres.back(), samples[s])) {
              covered[s] = 1;
              ++coveredCount;
            }
          });
          out.insertions.push_back({next + k, rejectedSinceLast, static_cast<float>(coverage())});
          rejectedSinceLast = 0;
          consecutive = 0;
        } else {
          ++out.counts.tooSmall;
        }
      }
      if (!accepted) {
        ++consecutive;
        ++rejectedSinceLast;
      }
      // Stopping rules.
      const bool budgetSpent =
          consecutive >= static_cast<std::uint32_t>(std::max(1, params.rejectionBudget));
      if (accepted && coverage() >= params.coverage) {
        out.counts.stop = SamplerCounts::StopReason::Coverage;
      } else if (budgetSpent && coverage() < params.coverage && halvingsLeft > 0) {
        --halvingsLeft;  // the free space left is narrower than r_min: smaller balls
        rMin *= 0.5;
        out.rMin = rMin;
        consecutive = 0;
        continue;
      } else if (budgetSpent) {
        out.counts.stop = SamplerCounts::StopReason::RejectionBudget;
      } else if (out.spheres.size() >= maxSpheres) {
        out.counts.stop = SamplerCounts::StopReason::MaxSpheres;
      } else if (accepted && refusesShort && halvingsLeft == 0 &&
                 out.spheres.size() >= windowStart + window) {
        const double gained = coverage() - windowCoverage;
        const double perSphere = gained / static_cast<double>(out.spheres.size() - windowStart);
        const double needed = perSphere > 0.0 ? (params.coverage - coverage()) / perSphere : 1e18;
        windowStart = out.spheres.size();
        windowCoverage = coverage();
        if (static_cast<double>(out.spheres.size()) + needed <= 1.5 * maxSpheres) continue;
        out.projectedSpheres = static_cast<std::uint64_t>(
            std::min(1e18, static_cast<double>(out.spheres.size()) + needed));
        out.counts.stop = SamplerCounts::StopReason::MaxSpheres;
      } else {
        continue;
      }
      out.stoppingCoverage = coverage();
      if (progress != nullptr && progress->report) progress->report(1.0, "spheres");
      return out;
    }
    next += kBatch;

    if (progress != nullptr && progress->report && ++batchesSinceReport >= 8) {
      batchesSinceReport = 0;
      // The last per cent of coverage takes longest: the bar follows the uncovered fraction
      // on a log scale (0.9 of a 0.97 target is 65 %), the rejection budget and the sphere
      // limit, whichever is furthest.
      const double budget = static_cast<double>(consecutive) / std::max(1, params.rejectionBudget);
      const double c = coverage();
      const double towardsTarget =
          params.coverage < 1.0
              ? std::log1p(-std::min(c, params.coverage)) / std::log1p(-params.coverage)
              : c;
      const double towardsLimit =
          static_cast<double>(out.spheres.size()) / std::max(1u, maxSpheres);
      progress->report(std::clamp(std::max({towardsTarget, budget, towardsLimit}), 0.0, 0.999),
                       "spheres");
      if (progress->note) {
        char text[128];
        std::snprintf(text, sizeof text, "coverage %.3f of %.3f, %zu spheres, r_min %.3g", c,
                      params.coverage, out.spheres.size(), rMin);
        progress->note(text);
      }
    }
  }
}

double estimateCoverage(const RayScene& scene, const Aabb& domain, const std::vector<Ball>& spheres,
                        int samples, std::uint64_t seed, std::uint64_t stream, int threads,
                        double cameraRadius) {
  if (samples <= 0 || domain.empty()) return 0.0;
  double maxRadius = 0.0;
  for (const Ball& b : spheres)
    maxRadius = std::max(maxRadius, b.radius);
  detail::PointGrid grid(maxRadius > 0.0 ? maxRadius : 1.0);
  for (std::size_t k = 0; k < spheres.size(); ++k)
    grid.insert(static_cast<std::uint32_t>(k), spheres[k].center);

  const std::vector<Vec3> points = uniformPoints(domain, samples, seed, stream);
  const detail::ParallelRunner runner(threads);
  std::atomic<std::size_t> freeCount{0}, coveredCount{0};
  runner.forChunks(points.size(), 256, [&](std::size_t begin, std::size_t end) {
    std::size_t free = 0, covered = 0;
    for (std::size_t k = begin; k != end; ++k) {
      const Vec3& p = points[k];
      if (!configurationFree(scene, p, cameraRadius)) continue;
      ++free;
      bool in = false;
      grid.forEachNear(p, [&](std::uint32_t id) {
        if (!in && contains(spheres[id], p)) in = true;
      });
      if (in) ++covered;
    }
    freeCount += free;
    coveredCount += covered;
  });
  return freeCount == 0 ? 1.0
                        : static_cast<double>(coveredCount.load()) / static_cast<double>(freeCount);
}

}  // namespace vtp
