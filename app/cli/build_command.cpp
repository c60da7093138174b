#include "build_command.h"

#include <nlohmann/json.hpp>
#include <ostream>

#include "exit_codes.h"
#include "progress_bar.h"
#include "scene_source.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/ray_scene.h"

namespace vtp::cli {

int runBuild(const BuildOptions& o, std::ostream& out, std::ostream& err) {
  try {
    SceneSource source = resolveScene(o.scene);
    // Options given on the command line win over the scenario's, which win over defaults.
    SamplerParams params;
    const ScenarioBuild fromScenario = source.build.value_or(ScenarioBuild{});
    params.rMin = o.rMin.value_or(source.build ? fromScenario.rMin : params.rMin);
    params.rMax = o.rMax.value_or(source.build ? fromScenario.rMax : params.rMax);
    params.coverage = o.coverage.value_or(source.build ? fromScenario.coverage : params.coverage);
    params.seed = o.seed.value_or(source.build ? fromScenario.seed : params.seed);
    params.rejectionBudget = o.rejectionBudget;
    params.domain = source.domain;
    const int visibilityRays =
        o.visibilityRays.value_or(source.build ? fromScenario.visibilityRays : 32);
    const double cameraRadius = o.cameraRadius.value_or(source.cameraRadius.value_or(0.1));
    if (!(params.rMin > 0.0) || !(params.rMax >= params.rMin))
      throw InputError("need 0 < --r-min <= --r-max");
    if (!(params.coverage > 0.0 && params.coverage <= 1.0))
      throw InputError("--coverage must be in (0, 1]");
    if (visibilityRays < 0) throw InputError("--visibility-rays must be >= 0");
    if (!(cameraRadius >= 0.0)) throw InputError("--camera-radius must be >= 0");
    const RayScene scene(source.mesh);

    BuildStats stats;
    Roadmap map;
    {
      ProgressBar bar;
      Progress progress = bar.progress();
      map = buildRoadmap(scene, source.mesh, params, cameraRadius, visibilityRays, o.threads,
                         &progress, &stats);
    }
    writeRoadmap(o.outPath, map);

    if (o.json) {
      nlohmann::ordered_json j;
      j["spheres"] = map.spheres.size();
      j["portals"] = map.portals.size();
      j["edges"] = map.edges.size();
      j["components"] = map.componentCount;
      j["coverage"] = map.coverage;
      j["time_s"] = {{"sampling", stats.samplingS},
                     {"portals", stats.portalsS},
                     {"visibility", stats.visibilityS},
                     {"total", stats.totalS}};
      j["rays"] = stats.rays;
      j["rays_per_s"] = stats.raysPerS;
      out << j.dump() << '\n';
    } else {
      const char* stop[] = {"coverage target", "rejection budget", "sphere limit"};
      out << "scene: " << source.description << '\n'
          << "spheres: " << map.spheres.size() << " (" << map.counts.candidates
          << " candidates; stopped by the " << stop[static_cast<int>(map.counts.stop)] << ")\n"
          << "portals: " << map.portals.size() << ", edges: " << map.edges.size()
          << ", components: " << map.componentCount << '\n'
          << "coverage: " << map.coverage << " (independent sample; stopping estimate "
          << map.stoppingCoverage << ")\n"
          << "visibility: " << stats.rays << " rays, " << stats.raysPerS / 1e6 << " Mrays/s, "
          << stats.pairsStoppedEarly << " pairs stopped early, table "
          << stats.tableBytes / 1048576.0 << " MiB\n"
          << "time: sampling " << stats.samplingS << " s, portals " << stats.portalsS
          << " s, visibility " << stats.visibilityS << " s, total " << stats.totalS << " s\n"
          << "wrote " << o.outPath << '\n';
    }
    return kExitOk;
  } catch (const std::exception& e) {
    err << "vtp build: " << e.what() << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
