#include "scenario_roadmap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string_view>

#include "error_text.h"
#include "progress_bar.h"
#include "vtp/io/build_recipe.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"

namespace vtp::cli {

std::string fmtNumber(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string fmtReadable(double v, int digits) {
  if (std::isfinite(v) && std::abs(v) >= std::pow(10.0, digits)) {
    std::ostringstream s;
    s << std::fixed;
    s.precision(0);
    s << v;
    return s.str();
  }
  return fmtNumber(v, digits);
}

namespace {

// Why map cannot serve the scenario (empty when it can): its camera radius rc_b is below
// the scenario's, or its domain is another.
std::string misfit(const Roadmap& map, const Scenario& s, const TriangleMesh& mesh,
                   const RayScene& scene) {
  std::ostringstream m;
  m.precision(9);
  if (map.cameraRadius < s.cameraRadius) {
    // Every digit where nine do not tell them apart (0.3 against 0.30000000000000004 read
    // "built for 0.3; the scenario's is 0.3").
    if (fmtNumber(map.cameraRadius, 9) == fmtNumber(s.cameraRadius, 9)) m.precision(17);
    // (The unit as the planner measures it: Planner::lengthUnit.)
    const char* units = lengthUnitName(measureSceneScale(scene, map.domain, map.params.seed).unit);
    m << "it was built for camera radius " << map.cameraRadius << ' ' << units
      << " and serves queries up to that radius; the scenario's camera radius is " << s.cameraRadius
      << ' ' << units;
    return m.str();
  }
  const Aabb domain = s.domain ? *s.domain : mesh.bounds();
  if (!(map.domain.lo == domain.lo && map.domain.hi == domain.hi)) {
    m << "it was built for another domain, (" << map.domain.lo.x << ", " << map.domain.lo.y << ", "
      << map.domain.lo.z << ") to (" << map.domain.hi.x << ", " << map.domain.hi.y << ", "
      << map.domain.hi.z << ")";
    return m.str();
  }
  return {};
}

}  // namespace

// The first sphere whose usable ball would let a camera of the roadmap's radius closer to
// the geometry than that radius ("sphere 12 (radius 0.75) is 0.4 from the geometry, less
// than its radius + 0.3"), or nothing. Every sphere, exactly: only on a failed certificate.
std::string brokenClaim(const Roadmap& map, const RayScene& scene) {
  for (std::size_t i = 0; i < map.spheres.size(); ++i) {
    const Ball& b = map.spheres[i];
    const double need = b.radius + map.cameraRadius;
    const double d = scene.distanceToGeometry(b.center, need);
    if (d < need * (1.0 - 1e-9) - 1e-12) {
      std::ostringstream m;
      m << "sphere " << i << " (radius " << b.radius << ") is " << d
        << " from the geometry, less than its radius + " << map.cameraRadius;
      return m.str();
    }
  }
  return {};
}

namespace {

// The scenario's roadmap (README "vtp plan"):
// - a file the scenario names is the user's: loaded when it fits, refused (exit 2, with
//   the command that builds a fitting one) when it does not, never rewritten; built and
//   written only when it does not exist yet;
// - a --cache file is the tool's: rebuilt, with a message saying why, when it is missing,
//   unreadable, of another scene, domain or a smaller camera radius.
// Why a cached roadmap was built with other parameters than the scenario's build asks for
// (empty when they agree): the cache is the tool's, so it is rebuilt (it was used as it was:
// a scenario asking for coverage 0.9 planned on a cache of 0.756; the fifth campaign). An
// r_min or r_max the scenario leaves out follows the scene and is not compared.
std::string buildMisfit(const Roadmap& map, const Scenario& s) {
  const ScenarioBuild want = s.roadmap.build.value_or(ScenarioBuild{});
  std::string why;
  const auto differs = [&](const char* name, const std::string& built, const std::string& asked) {
    if (built == asked) return;
    why += (why.empty() ? "it was built with " : ", ") + std::string(name) + " " + built +
           " where the scenario asks for " + asked;
  };
  differs("coverage", fmtNumber(map.params.coverage), fmtNumber(want.coverage));
  differs("seed", std::to_string(map.params.seed), std::to_string(want.seed));
  differs("visibility_rays", std::to_string(map.visibilityRays),
          std::to_string(want.visibilityRays));
  if (want.rMin) differs("r_min", fmtNumber(map.params.rMin), fmtNumber(*want.rMin));
  if (want.rMax) differs("r_max", fmtNumber(map.params.rMax), fmtNumber(*want.rMax));
  return why;
}

}  // namespace

namespace {

// A file that is not a roadmap, or one of a newer vtp: somebody else's.
bool foreign(const RoadmapFileError& e) {
  return e.kind() == RoadmapFileError::Kind::NotRoadmap ||
         e.kind() == RoadmapFileError::Kind::NewerVersion;
}

InputError notOverwriting(const std::string& option, const std::string& file,
                          const RoadmapFileError& e) {
  std::string what = e.what();  // "\"FILE\": not a roadmap file ...": named once
  const std::string named = "\"" + file + "\": ";
  if (what.rfind(named, 0) == 0) what.erase(0, named.size());
  return InputError(option + " " + file + ": " + what +
                    "; not overwriting it (name a roadmap file, or a new one)");
}

}  // namespace

void refuseForeignFile(const std::string& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;                               // absent (an unreadable one is named by the write)
  std::string head(std::size_t{1} << 20, '\0');  // past any header (decodeRoadmap)
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) return;
  try {
    (void)decodeRoadmap(head, path);
  } catch (const RoadmapFileError& e) {
    if (foreign(e)) throw notOverwriting(option, path, e);
  }
}

namespace {
// A path as one shell word: as it is when it holds only characters no shell reads, else in
// single quotes (a quote inside closed, escaped and opened again).
std::string shellWord(const std::string& path) {
  const bool plain = !path.empty() && std::all_of(path.begin(), path.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::string_view("_./-+=:,@%").find(c) != std::string_view::npos;
  });
  if (plain) return path;
  std::string q = "'";
  for (const char c : path)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

Roadmap obtainRoadmap(const Scenario& s, const TriangleMesh& mesh, const RayScene& scene,
                      const PlanOptions& o, std::ostream& err, std::string& loadedFrom) {
  const bool cache = !o.cachePath.empty();
  const std::string file = cache ? o.cachePath : s.roadmap.resolvedFile;
  // Whether the file was there to begin with: a file that appears during the build is the
  // user's (their own `vtp build` finished first) and is kept (the ninth hostile campaign:
  // it was renamed over).
  const bool existed = !file.empty() && std::filesystem::exists(file);
  // Commands that each make this scenario plan, as they can be pasted: one rebuilds the
  // named file (the user's to replace; before, the advice wrote FILE.new, which the scenario
  // does not name, so the next plan failed again), with the scenario's own camera radius (a
  // rounded copy on the command line could still fall short of it); one keeps it and plans
  // on a cache. A file that is not a roadmap (or one of a newer vtp) gets the second only:
  // `vtp build` will not overwrite it.
  const std::string named = file.empty() ? std::string("MAP") : file;
  const std::string stem = named.size() > 7 && named.compare(named.size() - 7, 7, ".vtpmap") == 0
                               ? named.substr(0, named.size() - 7)
                               : named;
  const std::string keepHint = "to keep it: vtp plan " + shellWord(o.scenario) + " --cache " +
                               shellWord(stem + "-fit.vtpmap");
  const std::string buildHint = "to rebuild it for this scenario (replacing it): vtp build " +
                                shellWord(o.scenario) + " --out " + shellWord(named) + "; or, " +
                                keepHint;
  if (existed) {
    if (!cache) {
      Roadmap map;
      try {
        map = readRoadmap(file, mesh.hash());
      } catch (const RoadmapFileError& e) {
        // (A file that cannot be read at all is named as it is: no build would help.)
        if (e.kind() == RoadmapFileError::Kind::Io) throw;
        throw InputError("the scenario's roadmap file " + file + ": " + e.what() +
                         " (the file is left as it is; " + (foreign(e) ? keepHint : buildHint) +
                         ")");
      }
      const std::string why = misfit(map, s, mesh, scene);
      if (!why.empty())
        throw InputError("the scenario's roadmap file " + file + " does not fit: " + why +
                         " (the file is left as it is; " + buildHint + ")");
      loadedFrom = file;
      return map;
    }
    try {
      Roadmap map = readRoadmap(file, mesh.hash());
      std::string why = misfit(map, s, mesh, scene);
      if (why.empty()) why = buildMisfit(map, s);
      if (why.empty()) {
        loadedFrom = file;
        return map;
      }
      err << "vtp plan: rebuilding the cache " << file << ": " << why << '\n';
    } catch (const RoadmapFileError& e) {
      // The cache is rebuilt only over a roadmap file (of another scene, version or radius,
      // or damaged); a file that is not one, or one of a newer vtp, is somebody else's.
      if (foreign(e) || e.kind() == RoadmapFileError::Kind::Io)
        throw notOverwriting("--cache", file, e);
      err << "vtp plan: rebuilding the cache " << file << ": " << errorText(e) << '\n';
    }
  } else if (cache) {
    // Where it will be written, checked before the build (a folder that does not exist, a
    // device: refused after minutes of building, the sixth hostile campaign).
    requireOutputPath(file, "--cache");
    err << "vtp plan: building the cache " << file << ": it does not exist yet\n";
  } else if (!file.empty()) {
    requireOutputPath(file, "the scenario's roadmap.file");
    err << "vtp plan: building the scenario's roadmap file " << file << ": it does not exist yet\n";
  } else {
    err << "vtp plan: building the roadmap (the scenario names no file; --cache FILE keeps it)\n";
  }
  // The rule `vtp build` follows (vtp/io/build_recipe.h), for the query's camera radius: a
  // scenario's r_min and r_max, else the scene's size; refused when short of coverage.
  BuildChoices given;
  given.cameraRadius = s.cameraRadius;
  const Aabb domain = s.domain.value_or(mesh.bounds());
  BuildRecipe recipe =
      buildRecipe(scene, domain, s.domain.has_value(), withScenario(given, s.roadmap.build, {}));
  // As `vtp build`: a build that stops below its coverage target at the sampler's sphere
  // limit (a domain far larger than the scene) is refused before the visibility table of
  // 100,000 spheres is computed (the campaign's H2 ran for minutes).
  recipe.sampler.refuseAtSphereLimit = true;
  err << "vtp plan: building with " << recipe.summary() << '\n';
  Roadmap map;
  {
    ProgressBar bar;
    Progress progress = bar.progress();
    map = buildRoadmap(scene, mesh, recipe.sampler, recipe.cameraRadius, recipe.visibilityRays,
                       o.threads, &progress);
  }
  // As `vtp build` says it: the line above named the r_min it started from.
  if (map.params.rMin < recipe.sampler.rMin)
    err << "vtp plan: r_min lowered from " << recipe.sampler.rMin << " to " << map.params.rMin
        << " to reach the coverage target\n";
  if (!file.empty() && !writeRoadmap(file, map, existed))
    err << "vtp plan: " << file
        << " appeared while this run built it: it is left as it is, and this run's roadmap "
           "is planned on without being written\n";
  return map;
}

}  // namespace vtp::cli
