#include "plan_command.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "exit_codes.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/io/scenario.h"
#include "vtp/io/scenario_query.h"
#include "vtp/planning/flight.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/smoothing/smoother.h"

namespace vtp::cli {
namespace {

using Json = nlohmann::ordered_json;

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

Json points(const std::vector<Vec3>& pts) {
  Json a = Json::array();
  for (const Vec3& p : pts)
    a.push_back({p.x, p.y, p.z});
  return a;
}

// JSON has no infinity: a clearance without obstacles is null.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json metricsJson(const PathMetrics& m) {
  Json j;
  j["length"] = m.length;
  j["visibility"] = m.visibility;
  j["clearance_static"] = number(m.clearanceStatic);
  j["clearance_obstacles"] = number(m.clearanceObstacles);
  j["smoothness"] = m.smoothness;
  return j;
}

// The scenario's roadmap: a roadmap file (scenario or --cache) that exists and matches the
// scene and camera radius is loaded; otherwise the roadmap is built (the scenario's build
// parameters, or the defaults) and written to that file when one is named.
Roadmap obtainRoadmap(const Scenario& s, const TriangleMesh& mesh, const RayScene& scene,
                      const PlanOptions& o, std::ostream& err) {
  const std::string file = !o.cachePath.empty() ? o.cachePath : s.roadmap.resolvedFile;
  if (!file.empty() && std::filesystem::exists(file)) {
    try {
      Roadmap map = readRoadmap(file, mesh.hash());
      if (map.cameraRadius <= s.cameraRadius + 1e-12) return map;
      err << "vtp plan: " << file << " was built for camera radius " << map.cameraRadius
          << " m, the scenario needs " << s.cameraRadius << " m; rebuilding\n";
    } catch (const RoadmapFileError& e) {
      if (e.kind() != RoadmapFileError::Kind::WrongScene) throw;
      err << "vtp plan: " << file << " belongs to another scene; rebuilding\n";
    }
  }
  const ScenarioBuild b = s.roadmap.build.value_or(ScenarioBuild{});
  SamplerParams p;
  p.rMin = b.rMin;
  p.rMax = b.rMax;
  p.coverage = b.coverage;
  p.seed = b.seed;
  p.domain = s.domain;
  Roadmap map = buildRoadmap(scene, mesh, p, s.cameraRadius, b.visibilityRays, o.threads);
  if (!file.empty()) writeRoadmap(file, map);
  return map;
}

}  // namespace

int runPlan(const PlanOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    Scenario s = readScenario(o.scenario);
    if (o.strategy) {
      const auto st = strategyFromName(*o.strategy);
      if (!st)
        throw InputError("--strategy \"" + *o.strategy +
                         "\": expected thesis, regions13, hull, sphere or segment");
      s.strategy = *st;
    }
    if (o.alpha) {
      if (!(*o.alpha >= 0.0) || !std::isfinite(*o.alpha))
        throw InputError("--alpha must be a finite number >= 0");
      s.alpha = *o.alpha;
    }
    const std::optional<Heuristic> heuristic = heuristicFromName(o.heuristic);
    if (!heuristic)
      throw InputError("--heuristic \"" + o.heuristic +
                       "\": expected visibility, euclidean or dijkstra");
    if (o.playTime && !(*o.playTime > 0.0 && std::isfinite(*o.playTime)))
      throw InputError("--time must be a positive number of seconds");
    if (o.duration && !(*o.duration > 0.0 && std::isfinite(*o.duration)))
      throw InputError("--duration must be a positive number of seconds");

    const TriangleMesh mesh = loadScenarioScene(s);
    const RayScene scene(mesh);
    const Roadmap map = obtainRoadmap(s, mesh, scene, o, err);
    const Planner planner(map, scene);
    const std::vector<Obstacle> obstacles = scenarioObstacles(s);

    Query q = scenarioQuery(s);
    q.heuristic = *heuristic;

    MetricsInput measure;
    measure.scene = &scene;
    measure.focus = s.focus;
    measure.obstacles = obstacles;

    Json j;
    PlanResult plan;
    std::vector<Vec3> path;
    std::vector<CameraFrame> frames;
    double smoothingMs = 0.0, searchMs = 0.0;
    std::uint64_t expanded = 0, tested = 0, blocked = 0;
    std::uint64_t refinedProcessed = 0;  // the heuristic's refinement (planner.h, Heuristic)
    PathMetrics flight;
    Json flightExtra;
    if (o.playTime) {
      // Play the moving obstacles: replans at 5 Hz from the camera's carrot.
      FlightParams fp;
      fp.playTime = *o.playTime;
      fp.duration = o.duration.value_or(*o.playTime);
      const FlightResult f = fly(planner, q, obstacles, fp);
      plan = f.firstPlan;
      frames = f.frames;
      for (const CameraFrame& c : frames) {
        path.push_back(c.position);
        measure.times.push_back(c.t);
      }
      smoothingMs = f.smoothingMs;
      searchMs = f.searchMs;
      expanded = f.expanded;
      tested = f.edgesTested;
      blocked = f.edgesBlocked;
      flightExtra = {{"time", *o.playTime},
                     {"replans", f.replans},
                     {"failed_replans", f.failedReplans},
                     {"frames", frames.size()}};
      if (!f.started) path.clear(), frames.clear(), measure.times.clear();
    } else {
      plan = planner.plan(q);
      searchMs = plan.searchMs;
      expanded = plan.expanded;
      tested = plan.edgesTested;
      blocked = plan.edgesBlocked;
      refinedProcessed = plan.staticSettled;
      if (plan.status == PlanResult::Status::Ok) {
        const SmoothedPath sm = smoothPath(plan.coarse, smoothingContext(planner, q));
        smoothingMs = sm.ms;
        path = sm.points;
        CameraParams cp;
        if (o.duration) cp.duration = *o.duration;
        frames = followPath(path, s.focus, cp);
      }
    }
    const bool ok = plan.status == PlanResult::Status::Ok;
    const std::vector<Vec3> coarse = pathPoints(plan.coarse);

    j["status"] = ok ? "ok" : "no_path";
    j["reason"] = plan.reason;
    j["coarse"] = points(coarse);
    j["path"] = points(path);
    j["cost"] = ok ? Json(plan.coarse.cost) : Json(nullptr);
    Json m = ok ? metricsJson(measurePath(path, measure)) : Json::object();
    if (!ok) {
      for (const char* k :
           {"length", "visibility", "clearance_static", "clearance_obstacles", "smoothness"})
        m[k] = nullptr;
    }
    m["expanded"] = expanded;
    m["edges_tested"] = tested;
    m["edges_blocked"] = blocked;
    m["time_ms"] = {{"search", searchMs}, {"smoothing", smoothingMs}, {"total", msSince(t0)}};
    j["metrics"] = m;
    if (ok) {
      MetricsInput coarseMeasure = measure;
      coarseMeasure.times.clear();
      // The same keys as "metrics": the search counters are the coarse path's own, and it
      // took no smoothing.
      Json cm = metricsJson(measurePath(coarse, coarseMeasure));
      cm["expanded"] = expanded;
      cm["edges_tested"] = tested;
      cm["edges_blocked"] = blocked;
      cm["time_ms"] = {{"search", searchMs}, {"smoothing", 0.0}, {"total", searchMs}};
      j["coarse_metrics"] = cm;
    } else {
      j["coarse_metrics"] = nullptr;
    }
    if (o.playTime) j["flight"] = flightExtra;

    if (!o.trajectoryPath.empty() && !frames.empty())
      writeFileAtomically(o.trajectoryPath, trajectoryCsv(frames));

    if (o.json) {
      out << j.dump() << '\n';
    } else {
      out << "status: " << (ok ? "ok" : "no_path") << (ok ? "" : " (" + plan.reason + ")") << '\n';
      if (ok) {
        const Json& mm = j["metrics"];
        out << "coarse: " << coarse.size() << " nodes, cost " << plan.coarse.cost << '\n'
            << "path: " << path.size() << " points, length " << mm["length"] << " m, visibility "
            << mm["visibility"] << ", clearance " << mm["clearance_static"] << " m (static) "
            << mm["clearance_obstacles"] << " m (obstacles), smoothness " << mm["smoothness"]
            << " rad/m\n";
        if (o.playTime)
          out << "flight: " << flightExtra["replans"] << " replans ("
              << flightExtra["failed_replans"] << " without a path), " << frames.size()
              << " frames\n";
      }
      out << "search: " << expanded << " expansions";
      if (refinedProcessed > 0)
        out << " (heuristic refined at " << q.staticRefineAfter << ": " << refinedProcessed
            << " nodes of the static Dijkstra)";
      out << ", " << tested << " edges tested, " << blocked << " blocked; time " << searchMs
          << " ms search, " << smoothingMs << " ms smoothing, " << m["time_ms"]["total"]
          << " ms total\n";
      if (!o.trajectoryPath.empty() && !frames.empty()) out << "wrote " << o.trajectoryPath << '\n';
    }
    return ok ? kExitOk : kExitNoPath;
  } catch (const std::exception& e) {
    err << "vtp plan: " << e.what() << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
