#include "scene_document.h"

#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/ray_scene.h"

#include <filesystem>
#include <limits>

#include "vtp/io/build_recipe.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"

namespace vtp::studio {

namespace fs = std::filesystem;

SceneDocument proceduralDocument(const std::string& generator, std::uint64_t seed) {
  SceneDocument d;
  d.mesh = std::make_shared<const TriangleMesh>(makeProceduralScene(generator, seed));
  d.name = generator;
  d.generator = generator;
  d.seed = seed;
  d.domain = d.mesh->bounds();
  return d;
}

SceneDocument meshDocument(const std::string& path, const LoadOptions& load) {
  SceneDocument d;
  d.mesh = std::make_shared<const TriangleMesh>(loadScene(path, load));
  d.name = fs::path(path).filename().string();
  d.meshPath = path;
  d.load = load;
  d.domain = d.mesh->bounds();
  if (!load.up) d.sideways = sidewaysFloorPlan(d.domain);
  return d;
}

SceneDocument scenarioDocument(const std::string& path) {
  SceneDocument d;
  Scenario s = readScenario(path);
  d.mesh = std::make_shared<const TriangleMesh>(loadScenarioScene(s));
  d.name = fs::path(path).stem().string();
  d.scenarioPath = path;
  d.generator = s.scene.generator;
  d.seed = s.scene.seed;
  d.meshPath = s.scene.resolvedFile;
  d.domainFromScenario = s.domain.has_value();
  d.domain = s.domain.value_or(d.mesh->bounds());
  d.scenario = std::move(s);
  return d;
}

BuildSettings buildSettingsOf(const SceneDocument& doc, double* lengthUnit) {
  BuildSettings b;
  if (lengthUnit != nullptr) *lengthUnit = 1.0;
  if (!doc.mesh || doc.mesh->triangles.empty() || doc.domain.empty()) return b;
  const RayScene scene(*doc.mesh);
  BuildChoices given;
  if (doc.scenario)
    given = withScenario(given, doc.scenario->roadmap.build, doc.scenario->cameraRadius);
  const BuildRecipe recipe = buildRecipe(scene, doc.domain, doc.domainFromScenario, given);
  b.sampler = recipe.sampler;
  b.sampler.domain.reset();  // set from the document when building
  b.cameraRadius = recipe.cameraRadius;
  b.visibilityRays = recipe.visibilityRays;
  if (lengthUnit != nullptr)
    *lengthUnit = recipe.scale ? recipe.scale->unit  // measured with the sampler's seed
                               : measureSceneScale(scene, doc.domain, recipe.sampler.seed).unit;
  return b;
}

Scenario scenarioOf(const SceneDocument& doc, const BuildSettings& settings) {
  Scenario s;
  if (doc.scenario) {
    s = *doc.scenario;
  } else {
    const Vec3 c = doc.domain.empty() ? Vec3{} : doc.domain.center();
    s.focus = s.start = s.goal = c;
  }
  s.scene = {};
  if (!doc.generator.empty()) {
    s.scene.generator = doc.generator;
    s.scene.seed = doc.seed;
  } else {
    s.scene.file = doc.meshPath;
    s.scene.resolvedFile = doc.meshPath;
    s.scene.load = doc.scenario ? doc.scenario->scene.load : doc.load;
  }
  ScenarioBuild b;
  b.rMin = settings.sampler.rMin;
  b.rMax = settings.sampler.rMax;
  b.coverage = settings.sampler.coverage;
  b.seed = settings.sampler.seed;
  b.visibilityRays = std::max(1, settings.visibilityRays);
  s.roadmap = {};
  s.roadmap.build = b;
  s.cameraRadius = settings.cameraRadius;
  if (doc.domainFromScenario) s.domain = doc.domain;
  return s;
}

Roadmap buildDocumentRoadmap(const SceneDocument& doc, const BuildSettings& settings,
                             Progress* progress, BuildStats* stats) {
  if (!doc.mesh) throw SceneError("no scene loaded");
  const RayScene scene(*doc.mesh);
  SamplerParams params = settings.sampler;
  params.domain = doc.domain;
  params.refuseAtSphereLimit = true;  // refused, not a table of 100,000 spheres
  params.requireCoverage = true;      // as `vtp build` and `vtp plan` (build_recipe.h)
  return buildRoadmap(scene, *doc.mesh, params, settings.cameraRadius, settings.visibilityRays,
                      settings.threads, progress, stats);
}

Roadmap scenarioRoadmap(const SceneDocument& doc) {
  if (doc.scenario && !doc.scenario->roadmap.file.empty())
    return readRoadmap(doc.scenario->roadmap.resolvedFile, doc.mesh->hash());
  return buildDocumentRoadmap(doc, buildSettingsOf(doc));
}

Query queryOnRoadmap(const Roadmap& map, const Query& placeholder) {
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> component(map.spheres.size(), kNone);
  for (std::size_t p = 0; p < map.portals.size(); ++p) {
    component[map.portals[p].sphereA] = map.component[p];
    component[map.portals[p].sphereB] = map.component[p];
  }
  // The ball nearest to p (by its centre) among those `keep` accepts; kNone when none does.
  const auto nearest = [&](const Vec3& p, const auto& keep) {
    std::uint32_t best = kNone;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::uint32_t s = 0; s < map.spheres.size(); ++s)
      if (component[s] != kNone && keep(s) && distance(map.spheres[s].center, p) < bestD) {
        bestD = distance(map.spheres[s].center, p);
        best = s;
      }
    return best;
  };
  const std::uint32_t start = nearest(placeholder.start, [](std::uint32_t) { return true; });
  if (start == kNone) return placeholder;
  std::uint32_t goal = nearest(placeholder.goal, [&](std::uint32_t s) {
    return s != start && component[s] == component[start];
  });
  if (goal == kNone) goal = start;  // a component of one ball
  const std::uint32_t focus = nearest(placeholder.focus, [](std::uint32_t) { return true; });
  Query q = placeholder;
  q.start = map.spheres[start].center;
  q.goal = map.spheres[goal].center;
  q.focus = map.spheres[focus].center;
  return q;
}

}  // namespace vtp::studio
