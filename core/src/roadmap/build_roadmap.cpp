#include "vtp/roadmap/build_roadmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "vtp/roadmap/portal_graph.h"
#include "vtp/roadmap/sphere_sampler.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/triangle_mesh.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// When a given domain reaches far beyond the scene (one side more than 100 times the scene's
// largest side), that is what a sphere limit met says first: a maze with a domain 1e9 long
// was told to raise --r-min or --max-spheres (the sixth hostile campaign). Empty otherwise.
std::string domainBeyondScene(const Aabb& domain, const Aabb& scene) {
  if (domain.empty() || scene.empty()) return {};
  const Vec3 d = domain.size(), s = scene.size();
  const double side = std::max({s.x, s.y, s.z});
  const char* axes[3] = {"x", "y", "z"};
  const double sides[3] = {d.x, d.y, d.z};
  int widest = 0;
  for (int k = 1; k < 3; ++k)
    if (sides[k] > sides[widest]) widest = k;
  if (!(side > 0.0) || !(sides[widest] > 100.0 * side)) return {};
  std::ostringstream m;
  m.precision(3);
  m << "the domain is " << sides[widest] << " long along " << axes[widest]
    << ", more than 100 times the scene's largest side (" << side
    << "): give a domain that fits the scene (the scenario's \"domain\"), or ";
  return m.str();
}

}  // namespace

Roadmap buildRoadmap(const RayScene& scene, const TriangleMesh& mesh, const SamplerParams& params,
                     double cameraRadius, int visibilityRays, int threads, Progress* progress,
                     BuildStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  BuildStats local;
  Roadmap map;
  map.params = params;
  map.params.cameraRadius = cameraRadius;
  map.cameraRadius = cameraRadius;
  map.sceneHash = mesh.hash();
  map.domain = params.domain ? *params.domain : mesh.bounds();

  // Stage `spheres`, then the independent coverage sample (stream 2).
  // The sampler stops one sphere beyond its limit, or beyond what the visibility table's
  // memory limit allows.
  const std::uint64_t tableMax = VisibilityTable::maxSpheresWithin(kDefaultTableBytes);
  const std::uint64_t maxSpheres =
      std::min<std::uint64_t>({params.maxSpheres, tableMax, 0xfffffffeu});
  SamplerResult sampled = sampleSpheres(scene, map.domain, map.params, threads, progress,
                                        static_cast<std::uint32_t>(maxSpheres + 1));
  if (sampled.spheres.size() > maxSpheres && maxSpheres == tableMax && visibilityRays > 0) {
    throw CapacityError(
        "the sampler reached " + std::to_string(sampled.spheres.size()) +
        " spheres; their visibility table would need at least " +
        std::to_string(VisibilityTable::bytesAtLeast(sampled.spheres.size()) >> 20) +
        " MiB, over the limit of " + std::to_string(kDefaultTableBytes >> 20) +
        " MiB: raise r_min or lower the coverage target");
  }
  if (sampled.spheres.empty()) {
    std::ostringstream m;
    // The sampler gives up after rejection-budget misses in a row: with a small budget it
    // may give up before it found free space that is there.
    const bool smallBudget = params.rejectionBudget < SamplerParams{}.rejectionBudget;
    m << "no usable ball: "
      << (smallBudget
              ? "the sampler found no point within its " + std::to_string(params.rejectionBudget) +
                    " tries (--rejection-budget) that is"
              : std::string("no point of the domain is"))
      << " at least camera radius + r_min (" << cameraRadius << " + " << params.rMin
      << ") from the geometry and from the domain's faces; "
      << (smallBudget ? "raise --rejection-budget, or " : "")
      << "lower --r-min or --camera-radius (or check the scene's units and the domain)";
    throw EmptyRoadmapError(m.str());
  }
  const bool atLimit = sampled.counts.stop == SamplerCounts::StopReason::MaxSpheres;
  if ((params.requireCoverage || (params.refuseAtSphereLimit && atLimit)) &&
      sampled.stoppingCoverage < params.coverage &&
      sampled.counts.stop != SamplerCounts::StopReason::Coverage) {
    std::ostringstream m;
    m << "coverage " << sampled.stoppingCoverage << " is below the target " << params.coverage
      << ": ";
    if (sampled.counts.stop == SamplerCounts::StopReason::MaxSpheres) {
      const std::string domain =
          params.domain ? domainBeyondScene(*params.domain, mesh.bounds()) : std::string();
      if (sampled.projectedSpheres > 0)
        m << "at " << sampled.spheres.size() << " usable balls the coverage grew so slowly that "
          << "the target needs at least " << sampled.projectedSpheres << ", beyond the limit of "
          << maxSpheres << "; " << domain << "raise --r-min (now " << sampled.rMin
          << "), lower --coverage or raise --max-spheres (now " << params.maxSpheres << ")";
      else
        m << "the sampler reached its limit of " << maxSpheres << " usable balls; " << domain
          << "raise --r-min (now " << sampled.rMin
          << "), lower --coverage or raise --max-spheres (now " << params.maxSpheres << ")";
    } else {
      m << sampled.spheres.size() << " usable balls, then " << params.rejectionBudget
        << " candidates in a row were rejected";
      const int usual = SamplerParams{}.rejectionBudget;
      // Only advice that can be followed: a coverage that is a valid target (it said "e.g.
      // 0", which --coverage refuses), and a budget far below the default named first.
      const double lower = std::floor(sampled.stoppingCoverage * 100) / 100;
      if (params.rejectionBudget < usual / 10) {
        m << " (a budget that small stops the sampler early): raise --rejection-budget (the "
          << "default is " << usual << ")";
      } else {
        m << " (r_min " << sampled.rMin << ": the free space left is narrower than camera radius "
          << cameraRadius << " + r_min); lower --r-min (e.g. " << sampled.rMin / 2 << ")";
        if (lower > 0.0) m << " or --coverage (e.g. " << lower << ")";
        m << ", or raise --rejection-budget";
      }
    }
    throw CoverageShortError(m.str());
  }
  map.params.rMin = sampled.rMin;
  map.params.rMinHalvings = 0;
  map.spheres = std::move(sampled.spheres);
  map.insertions = std::move(sampled.insertions);
  map.counts = sampled.counts;
  map.stoppingCoverage = sampled.stoppingCoverage;
  map.coverage = estimateCoverage(scene, map.domain, map.spheres, params.coverageSamples,
                                  params.seed, 2, threads, cameraRadius);
  local.samplingS = secondsSince(start);

  // Stages `portals` and `graph`.
  const auto tPortals = std::chrono::steady_clock::now();
  if (progress != nullptr && progress->cancelled()) throw BuildCancelled();
  if (progress != nullptr && progress->report) progress->report(0.0, "portals");
  map.portals = computePortals(map.spheres, 0.0);  // every meeting of two usable balls
  if (progress != nullptr && progress->report) progress->report(1.0, "portals");
  map.edges = computeEdges(map.spheres, map.portals);
  map.componentCount = connectedComponents(map.portals.size(), map.edges, map.component);
  if (progress != nullptr && progress->report) progress->report(1.0, "graph");
  local.portalsS = secondsSince(tPortals);

  // Stage `visibility`.
  if (visibilityRays > 0) {
    VisibilityParams vp;
    vp.rays = visibilityRays;
    // k0 = K / 2 up to 16: the early stop's bound depends on k0 alone; a larger K refines
    // the pairs that are not stopped (docs/visibility.md).
    vp.earlyStopRays = visibilityRays >= 2 ? std::min(16, visibilityRays / 2) : 0;
    vp.seed = params.seed;
    map.visibility = computeVisibility(scene, map.spheres, vp, threads, progress, &local.table);
    map.visibilityRays = vp.rays;
    map.earlyStopRays = vp.earlyStopRays;
    local.visibilityS = local.table.seconds;
  }
  local.totalS = secondsSince(start);
  if (stats != nullptr) *stats = local;
  return map;
}

}  // namespace vtp
