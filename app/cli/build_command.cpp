#include "build_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "error_text.h"
#include "exit_codes.h"
#include "progress_bar.h"
#include "scenario_roadmap.h"
#include "scene_source.h"
#include "vtp/io/build_recipe.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp::cli {

int runBuild(const BuildOptions& o, std::ostream& out, std::ostream& err) {
  try {
    requireOutputPath(o.outPath, "--out", {o.scene});
    SceneSource source = resolveScene(o.scene);
    requireOutputPath(o.outPath, "--out", source.files);
    // Somebody else's file is not overwritten (as `vtp plan --cache` refuses it).
    refuseForeignFile(o.outPath, "--out");
    // Before anything that can fail on a scene on its side (its free space, its scale).
    if (!source.note.empty()) err << "vtp build: note: " << source.note << '\n';
    if (!(o.scale > 0.0) || !std::isfinite(o.scale)) throw InputError("--scale must be > 0");
    if (o.scale != 1.0) {
      for (Vec3& v : source.mesh.vertices)
        v *= o.scale;
      if (source.domain)
        source.domain = Aabb{source.domain->lo * o.scale, source.domain->hi * o.scale};
    }
    const Aabb bounds = source.mesh.bounds();
    // The reader's smallest scene, after the scale too (a 4 m scene at --scale 1e-12 built
    // balls of 1e-13, exit 0, where the same scale in a scenario was refused).
    if (const Vec3 size = bounds.size(); !(std::max({size.x, size.y, size.z}) >= kMinSceneExtent)) {
      std::ostringstream m;
      m.precision(3);
      m << "--scale " << o.scale << " makes the scene " << std::max({size.x, size.y, size.z})
        << " units across, below the smallest of " << kMinSceneExtent
        << " (user guide, \"Limits\")";
      throw InputError(m.str());
    }
    for (const double v :
         {bounds.lo.x, bounds.lo.y, bounds.lo.z, bounds.hi.x, bounds.hi.y, bounds.hi.z})
      if (!(std::abs(v) <= kMaxCoordinate)) {
        std::ostringstream m;
        m << "--scale " << o.scale << " puts the scene beyond the coordinate limit of 1e9 "
          << "(user guide, \"Limits\")";
        throw InputError(m.str());
      }
    const RayScene scene(source.mesh);
    // Options given on the command line win over the scenario's, which win over defaults
    // that follow the scene's size (vtp/io/build_recipe.h: the rule `vtp plan` and the GUI
    // build with too).
    BuildChoices given;
    given.rMin = o.rMin;
    given.rMax = o.rMax;
    given.coverage = o.coverage;
    given.seed = o.seed;
    given.visibilityRays = o.visibilityRays;
    given.cameraRadius = o.cameraRadius;
    given.rejectionBudget = o.rejectionBudget;
    given.maxSpheres = o.maxSpheres;
    std::optional<ScenarioBuild> fromScenario = source.build;
    if (fromScenario && o.scale != 1.0) {
      if (fromScenario->rMin) *fromScenario->rMin *= o.scale;
      if (fromScenario->rMax) *fromScenario->rMax *= o.scale;
    }
    std::optional<double> scenarioRadius = source.cameraRadius;
    if (scenarioRadius) *scenarioRadius *= o.scale;
    const Aabb domain = source.domain ? *source.domain : source.mesh.bounds();
    const BuildRecipe recipe = buildRecipe(scene, domain, source.domain.has_value(),
                                           withScenario(given, fromScenario, scenarioRadius));
    const SamplerParams& params = recipe.sampler;
    const double rc = recipe.cameraRadius;
    const int visibilityRays = recipe.visibilityRays;
    const std::optional<SceneScale>& scale = recipe.scale;
    if (!o.json) {
      out << "scene: " << source.description << '\n';
      if (scale)
        out << "scale: median clearance " << fmtReadable(scale->medianClearance, 4) << " ("
            << scale->freeSamples << " free samples), unit " << scale->unit << ": r_min "
            << params.rMin << ", r_max " << params.rMax << ", camera radius " << rc
            << " (the unset ones from the scale)\n";
      // Before the long work, also into a file or pipe (where the stream is fully buffered:
      // a redirected build showed nothing for minutes, the seventh hostile campaign).
      out << std::flush;
    }

    BuildStats stats;
    Roadmap map;
    {
      ProgressBar bar;
      Progress progress = bar.progress();
      map = buildRoadmap(scene, source.mesh, params, rc, visibilityRays, o.threads, &progress,
                         &stats);
    }
    // Again: a file that is not a roadmap may have been made there during the build (a
    // 9-minute build replaced it). It is kept, and the roadmap goes beside it, under a name
    // nothing holds. An --out that was absent at this check is written only if it is still
    // absent when the write ends (a file made during the write is kept too); one that held
    // a roadmap is replaced, as asked.
    const auto besideIt = [&](const std::string& why) -> InputError {
      for (int n = 1; n <= 100; ++n) {
        const std::string beside = o.outPath + ".new" + (n > 1 ? "." + std::to_string(n) : "");
        std::error_code ec;
        if (std::filesystem::exists(beside, ec) || ec) continue;
        try {
          requireOutputPath(beside, "--out", source.files);
          if (writeRoadmap(beside, map, false))
            return InputError("--out " + quotedPath(o.outPath) + ": " + why +
                              "; it is kept, and the roadmap was written to " + quotedPath(beside));
        } catch (const std::exception&) {  // that name will not do: the next one
        }
      }
      return InputError("--out " + quotedPath(o.outPath) + ": " + why + "; it is kept, and no " +
                        "name beside it could be written: the roadmap was not written");
    };
    bool replace = false;
    try {
      refuseForeignFile(o.outPath, "--out");
      std::error_code ec;
      replace = std::filesystem::exists(o.outPath, ec);
    } catch (const InputError&) {
      throw besideIt("a file that is not a roadmap file appeared there during the build");
    }
    if (!writeRoadmap(o.outPath, map, replace))
      throw besideIt("a file appeared there while the roadmap was written");

    if (o.json) {
      using Json = nlohmann::ordered_json;
      Json j;
      j["parameters"] = {
          {"r_min", map.params.rMin},
          {"r_max", params.rMax},
          {"camera_radius", rc},
          {"coverage_target", params.coverage},
          {"unit", scale ? scale->unit : 1.0},
          {"median_clearance", scale ? Json(scale->medianClearance) : Json(nullptr)}};
      j["spheres"] = map.spheres.size();
      j["portals"] = map.portals.size();
      j["edges"] = map.edges.size();
      j["components"] = map.componentCount;
      j["coverage"] = map.coverage;
      j["stopping_coverage"] = map.stoppingCoverage;
      j["time_s"] = {{"sampling", stats.samplingS},
                     {"portals", stats.portalsS},
                     {"visibility", stats.visibilityS},
                     {"total", stats.totalS}};
      const VisibilityStats& t = stats.table;
      j["rays"] = t.rays;
      j["rays_per_s"] = t.raysPerS;
      j["table"] = {{"bytes", t.tableBytes},
                    {"blocks", t.blocks},
                    {"blocks_settled", t.blocksSettled},
                    {"quadrants_settled", t.quadrantsSettled},
                    {"quarters_settled", t.subBlocksSettled},
                    {"pairs_by_blocks", t.pairsByBlocks},
                    {"pairs_stopped_early", t.stoppedEarly},
                    {"coded_blocks", t.codedBlocks},
                    {"dense_blocks", t.denseBlocks}};
      out << j.dump() << '\n';
    } else {
      const char* stop[] = {"coverage target", "rejection budget", "sphere limit"};
      const VisibilityStats& t = stats.table;
      out << "spheres: " << map.spheres.size() << " (" << map.counts.candidates
          << " candidates; stopped by the " << stop[static_cast<int>(map.counts.stop)] << ")\n"
          << "portals: " << map.portals.size() << ", edges: " << map.edges.size()
          << ", components: " << map.componentCount << '\n'
          << "coverage: " << fmtNumber(map.coverage, 4) << " (independent sample; stopping "
          << "estimate " << fmtNumber(map.stoppingCoverage, 4) << ")\n"
          << "visibility: " << t.rays << " rays, " << fmtReadable(t.raysPerS / 1e6, 3)
          << " Mrays/s, " << t.blocksSettled << " of " << t.blocks
          << " blocks settled by one ray a pair, " << t.stoppedEarly
          << " pairs stopped early, table " << fmtReadable(t.tableBytes / 1048576.0, 3) << " MiB ("
          << t.codedBlocks << " coded and " << t.denseBlocks << " dense blocks)\n"
          << "time: sampling " << fmtReadable(stats.samplingS, 3) << " s, portals "
          << fmtReadable(stats.portalsS, 3) << " s, visibility "
          << fmtReadable(stats.visibilityS, 3) << " s, total " << fmtReadable(stats.totalS, 3)
          << " s\n";
      // (Before "wrote": the line above said r_min 0.25 and this one came after the file.)
      if (map.params.rMin < params.rMin)
        out << "r_min: lowered from " << params.rMin << " to " << map.params.rMin
            << " to reach the coverage target (free space narrower than camera radius + r_min "
               "was left; a default r_min is halved up to 3 times)\n";
      out << "wrote " << o.outPath << '\n';
    }
    return kExitOk;
  } catch (const std::exception& e) {
    err << "vtp build: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
