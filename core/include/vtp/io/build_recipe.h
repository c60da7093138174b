#pragma once
// The roadmap build a scene or scenario asks for: one rule for `vtp build`, for `vtp plan`
// when it builds a roadmap, and for the GUI's Roadmap dock (README, "vtp build").
// Each value is the one given (the command line's or the dock's), else the scenario's
// (`roadmap.build`, `camera_radius`), else a default: r_min, r_max and the camera radius
// follow the scene's size (vtp/roadmap/scene_scale.h: 0.25 u, 2 u and 0.1 u, u = 1 for a
// scene in metres), coverage 0.9, seed 1, K = 32. A default r_min may be halved up to 3
// times where the free space is narrower; a build that falls short of its coverage target
// is refused either way (CoverageShortError, with the parameter to change).
// Pure functions: safe on any thread.

#include <cstdint>
#include <optional>
#include <string>

#include "vtp/io/scenario.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

class RayScene;

// The values a caller sets; unset ones come from the scenario, then the defaults.
struct BuildChoices {
  std::optional<double> rMin, rMax, coverage, cameraRadius;
  std::optional<std::uint64_t> seed;
  std::optional<int> visibilityRays;
  int rejectionBudget = SamplerParams{}.rejectionBudget;
  std::uint32_t maxSpheres = kDefaultMaxSpheres;
};

struct BuildRecipe {
  SamplerParams sampler;  // with the domain, the r_min halvings and requireCoverage set
  double cameraRadius = kDefaultCameraRadius;
  int visibilityRays = kDefaultVisibilityRays;
  std::optional<SceneScale> scale;  // measured when some value follows the scene's size
  // "r_min 0.25, r_max 2, camera radius 0.1, coverage 0.9" and, when the scale set some of
  // them, " (r_min and r_max from the scene's size: median clearance 1.3, unit 1)".
  std::string summary() const;
};

// The scenario's build parameters and camera radius under the given ones.
BuildChoices withScenario(BuildChoices given, const std::optional<ScenarioBuild>& build,
                          std::optional<double> cameraRadius);

// The recipe on `scene` for the sampling domain `domain` (the scenario's, or the mesh's
// bounds: `explicitDomain` says whether the sampler is given it). Throws InputError when a
// value is out of range, or when the scale is needed and the domain has no free space.
BuildRecipe buildRecipe(const RayScene& scene, const Aabb& domain, bool explicitDomain,
                        const BuildChoices& choices);

}  // namespace vtp
