#include "vtp/io/build_recipe.h"

#include <algorithm>
#include <sstream>

#include "vtp/scene/ray_scene.h"
#include "vtp/support/input_error.h"
#include "vtp/support/input_limits.h"

namespace vtp {

BuildChoices withScenario(BuildChoices given, const std::optional<ScenarioBuild>& build,
                          std::optional<double> cameraRadius) {
  if (build) {
    if (!given.rMin) given.rMin = build->rMin;
    if (!given.rMax) given.rMax = build->rMax;
    if (!given.coverage) given.coverage = build->coverage;
    if (!given.seed) given.seed = build->seed;
    if (!given.visibilityRays) given.visibilityRays = build->visibilityRays;
  }
  if (!given.cameraRadius) given.cameraRadius = cameraRadius;
  return given;
}

BuildRecipe buildRecipe(const RayScene& scene, const Aabb& domain, bool explicitDomain,
                        const BuildChoices& c) {
  BuildRecipe r;
  SamplerParams& p = r.sampler;
  // Named as the command line (--r-min) and the scenario (roadmap.build.r_min) name them.
  auto number = [](double v) {
    std::ostringstream m;
    m << v;
    return m.str();
  };
  // The domain is flat along axis k, for the reason `why`.
  const std::string whose = explicitDomain ? "the domain given" : "the scene's bounds";
  const auto flat = [&](int k, const std::string& why) {
    throw InputError(std::string("the sampling domain is flat in ") + "xyz"[k] + why +
                     "; give a domain with room for the camera (a scenario's \"domain\")");
  };
  // A flat scene (one triangle, a floor) has bounds of no volume: every ball would stick
  // out of the domain (the campaign's one-triangle mesh built 65,756 of them in 28 s).
  const Vec3 size = domain.size();
  const double sides[3] = {size.x, size.y, size.z};
  for (int k = 0; k < 3; ++k)
    if (!(sides[k] > 0.0)) flat(k, " (" + whose + " have no volume)");
  // Nearly flat: thinner than a millionth of its middle side (a plate, not a needle: a
  // domain 1e9 long is refused later, by what its sphere limit says).
  double sorted[3] = {size.x, size.y, size.z};
  std::sort(sorted, sorted + 3);
  for (int k = 0; k < 3; ++k)
    if (sides[k] < 1e-6 * sorted[1])
      flat(k, ": " + number(sides[k]) + " thick (" + whose +
                  "), less than a millionth of its width " + number(sorted[1]));
  if (explicitDomain) p.domain = domain;
  if (!c.rMin || !c.rMax || !c.cameraRadius) {
    r.scale = measureSceneScale(scene, domain, c.seed.value_or(1));
    if (r.scale->freeSamples == 0)
      throw InputError(
          "the domain has no free space (every sample point is inside geometry); "
          "give --r-min, --r-max and --camera-radius, or check the domain");
  }
  p.rMin = c.rMin.value_or(r.scale ? r.scale->rMin() : kDefaultRMin);
  p.rMax = c.rMax.value_or(r.scale ? r.scale->rMax() : kDefaultRMax);
  p.coverage = c.coverage.value_or(p.coverage);
  p.seed = c.seed.value_or(p.seed);
  p.rejectionBudget = c.rejectionBudget;
  p.maxSpheres = c.maxSpheres;
  // A default r_min may shrink where the free space is narrower; a given one is kept, and
  // a build that falls short of its coverage target is refused either way.
  p.rMinHalvings = c.rMin ? 0 : 3;
  p.requireCoverage = true;
  r.visibilityRays = c.visibilityRays.value_or(kDefaultVisibilityRays);
  r.cameraRadius =
      c.cameraRadius.value_or(r.scale ? r.scale->cameraRadius() : kDefaultCameraRadius);
  if (!(p.rMin > 0.0) || !(p.rMax >= p.rMin) || !(p.rMax <= kMaxCoordinate))
    throw InputError(
        "need 0 < r_min <= r_max <= 1e9 (--r-min, --r-max; roadmap.build.r_min, "
        "r_max): r_min " +
        number(p.rMin) + ", r_max " + number(p.rMax));
  // Below 1: the sampler's estimate never reaches 1 (a target of 1 sampled until the
  // rejection budget ran out, minutes on a room, then failed the target).
  if (!(p.coverage > 0.0 && p.coverage < 1.0))
    throw InputError("the coverage (--coverage) must be in (0, 1), not " + number(p.coverage) +
                     (p.coverage == 1.0 ? " (a sampled estimate never reaches 1; try 0.95)" : ""));
  if (r.visibilityRays < 0)
    throw InputError("the visibility rays (--visibility-rays) must be >= 0, not " +
                     std::to_string(r.visibilityRays));
  if (!(r.cameraRadius >= 0.0) || !(r.cameraRadius <= kMaxCoordinate))
    throw InputError(
        "the camera radius (--camera-radius, camera_radius) must be in [0, 1e9], not " +
        number(r.cameraRadius));
  // Thinner than the camera it is built for, a domain is flat as well (a box 4e-12 thick
  // built 16 balls of radius up to 1.3 standing out of it, exit 0: the seventh hostile
  // campaign; below, the thinness relative to the domain's length is refused first).
  for (int k = 0; k < 3; ++k)
    if (sides[k] < 2.0 * r.cameraRadius)
      flat(k, ": " + number(sides[k]) + " thick (" + whose +
                  "), less than the camera's diameter (2 x " + number(r.cameraRadius) + ")");
  return r;
}

std::string BuildRecipe::summary() const {
  std::ostringstream m;
  m << "r_min " << sampler.rMin << ", r_max " << sampler.rMax << ", camera radius " << cameraRadius
    << ", coverage " << sampler.coverage;
  if (scale)
    m << " (the unset ones from the scene's size: median clearance " << scale->medianClearance
      << ", unit " << scale->unit << ")";
  return m.str();
}

}  // namespace vtp
