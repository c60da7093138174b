#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "error_text.h"
#include "exit_codes.h"
#include "progress_bar.h"
#include "scenario_roadmap.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/io/build_recipe.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/io/scenario.h"
#include "vtp/io/scenario_query.h"
#include "vtp/planning/certificate.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"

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

}  // namespace

namespace {

// The output field at a dotted path ("metrics.visibility"), or nullptr.
const Json* fieldAt(const Json& j, const std::string& path) {
  const Json* at = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? dot : dot - from);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

// --check: every claim of the scenario against the output; exit 0 when all hold, 1 when
// one does not (each named on err), 2 when the scenario states none.
int checkClaims(const Scenario& s, const Json& j, const std::string& file, std::ostream& err) {
  if (s.expect.empty()) {
    err << "vtp plan: --check: " << file << " states no claims (\"expect\")\n";
    return kExitError;
  }
  int unmet = 0;
  for (const ScenarioClaim& c : s.expect) {
    const Json* v = fieldAt(j, c.field);
    std::string problem;
    std::ostringstream want;
    want.precision(6);
    if (c.isText)
      want << '"' << c.text << '"';
    else if (c.isBool)
      want << (c.number != 0.0 ? "true" : "false");
    else if (c.kind == ScenarioClaim::Kind::AtLeast)
      want << "at least " << c.number;
    else if (c.kind == ScenarioClaim::Kind::AtMost)
      want << "at most " << c.number;
    else
      want << c.number;
    if (v == nullptr) {
      problem = "not in the output";
    } else if (c.isText) {
      if (!v->is_string() || v->get<std::string>() != c.text) problem = "got " + v->dump();
    } else if (c.isBool) {
      if (!v->is_boolean() || v->get<bool>() != (c.number != 0.0)) problem = "got " + v->dump();
    } else if (!v->is_number()) {
      problem = "got " + v->dump();
    } else {
      const double x = v->get<double>();
      const bool holds = c.kind == ScenarioClaim::Kind::AtLeast  ? x >= c.number
                         : c.kind == ScenarioClaim::Kind::AtMost ? x <= c.number
                                                                 : x == c.number;
      if (!holds) problem = "got " + v->dump();
    }
    if (!problem.empty()) {
      err << "vtp plan: " << file << ": claim " << c.field << ": " << want.str() << ", " << problem
          << '\n';
      ++unmet;
    }
  }
  if (unmet > 0) return kExitDifferent;
  err << "vtp plan: every claim of " << file << " holds (" << s.expect.size() << ")\n";
  return kExitOk;
}

}  // namespace

int runPlan(const PlanOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    Scenario s = readScenario(o.scenario);
    const std::vector<std::string> inputs = {o.scenario, s.scene.resolvedFile,
                                             s.roadmap.resolvedFile};
    if (!o.cachePath.empty()) requireOutputPath(o.cachePath, "--cache", inputs);
    if (!o.trajectoryPath.empty()) {
      std::vector<std::string> all = inputs;
      all.push_back(o.cachePath);
      requireOutputPath(o.trajectoryPath, "--trajectory", all);
    }
    if (o.strategy) {
      const auto st = strategyFromName(*o.strategy);
      if (!st)
        throw InputError("--strategy \"" + *o.strategy +
                         "\": expected thesis, regions13, hull, sphere or segment");
      s.strategy = *st;
    }
    if (o.alpha) {
      if (!(*o.alpha >= 0.0) || !(*o.alpha <= kMaxAlpha))
        throw InputError("--alpha must be a number in [0, 1e6]");
      s.alpha = *o.alpha;
    }
    const std::optional<Heuristic> heuristic = heuristicFromName(o.heuristic);
    if (!heuristic)
      throw InputError("--heuristic \"" + o.heuristic +
                       "\": expected visibility, euclidean or dijkstra");
    if (o.playTime && !(*o.playTime > 0.0 && *o.playTime <= kMaxPlayTime))
      throw InputError("--time must be a number of seconds in (0, 3600]");
    if (o.duration && !(*o.duration > 0.0 && *o.duration <= kMaxPlayTime))
      throw InputError("--duration must be a number of seconds in (0, 3600]");
    // A flight that ends before its transition does stops halfway, and its metrics describe
    // half a path (the goal never reached).
    if (o.playTime && o.duration && *o.duration > *o.playTime) {
      std::ostringstream m;
      m << "--duration " << *o.duration << " s is longer than the flight (--time " << *o.playTime
        << " s): the camera would stop before the goal; give --time at least --duration";
      throw InputError(m.str());
    }

    LoadReport loaded;
    const TriangleMesh mesh = loadScenarioScene(s, &loaded);
    // The files the mesh refers to are inputs too (known once it is read).
    if (!loaded.filesRead.empty()) {
      if (!o.cachePath.empty()) requireOutputPath(o.cachePath, "--cache", loaded.filesRead);
      if (!o.trajectoryPath.empty())
        requireOutputPath(o.trajectoryPath, "--trajectory", loaded.filesRead);
    }
    const RayScene scene(mesh);
    std::string loadedFrom;  // the file the roadmap was read from; empty: built now
    const Roadmap map = obtainRoadmap(s, mesh, scene, o, err, loadedFrom);
    const Planner planner(map, scene);
    const std::vector<Obstacle> obstacles = scenarioObstacles(s);

    Query q = scenarioQuery(s);
    q.heuristic = *heuristic;
    const MotionValidator validator(scene, map.domain, q.cameraRadius);

    MetricsInput measure;
    measure.scene = &scene;
    measure.focus = s.focus;
    measure.obstacles = obstacles;
    const double unit = planner.lengthUnit();  // the scene's (Planner::lengthUnit)
    measure.lengthUnit = unit;

    Json j;
    PlanResult plan;
    std::vector<Vec3> path;
    std::vector<CameraFrame> frames;
    double smoothingMs = 0.0, searchMs = 0.0;
    std::uint64_t expanded = 0, tested = 0, blocked = 0;
    std::uint64_t refinedProcessed = 0;  // the heuristic's refinement (planner.h, Heuristic)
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
      // Where the camera ends: a transition too short for the camera to follow the path
      // (--time 1 over 15 m) ends short of the goal, or past it, and that was "ok" in
      // silence (the fifth hostile campaign). Within the camera radius counts as reached.
      const double endToGoal =
          frames.empty() ? distance(q.start, q.goal) : distance(frames.back().position, q.goal);
      flightExtra = {{"time", *o.playTime},
                     {"replans", f.replans},
                     {"failed_replans", f.failedReplans},
                     {"replans_from_camera", f.cameraReplans},
                     {"frames", frames.size()},
                     {"end_to_goal", endToGoal},
                     {"reached_goal", endToGoal <= std::max(q.cameraRadius, 1e-9)}};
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
        cp.settleTolerance *= unit;
        if (o.duration) cp.duration = *o.duration;
        cp.validator = &validator;
        for (const Obstacle& ob : obstacles)
          cp.keepOut.push_back(ob.at(0.0));
        frames = followPath(path, s.focus, cp);
      }
    }
    bool ok = plan.status == PlanResult::Status::Ok;
    const std::vector<Vec3> coarse = pathPoints(plan.coarse);

    // Certification (certificate.h) of everything reported: the coarse path, the smoothed
    // path and the camera's frames with the obstacles at time 0, or the first coarse path
    // (time 0) and a flight's frames with the obstacles at each frame's time.
    std::string status = ok ? "ok" : "no_path";
    std::string reason = plan.reason;
    int exitCode = ok ? kExitOk : kExitNoPath;
    Json certificate = nullptr;
    if (ok) {
      std::vector<Vec3> framePoints;
      for (const CameraFrame& f : frames)
        framePoints.push_back(f.position);
      std::vector<PlanPart> parts;
      if (o.playTime) {
        // The first plan's coarse path is reported too ("coarse", "coarse_metrics"), with
        // the obstacles where they were when it was planned (time 0).
        parts.push_back({"coarse path", coarse, {}});
        parts.push_back({"flight", path, measure.times});
      } else {
        parts.push_back({"coarse path", coarse, {}});
        parts.push_back({"smoothed path", path, {}});
        parts.push_back({"camera frames", framePoints, {}});
      }
      const PlanVerdict verdict =
          certifyPlan(validator, parts, obstacles, q.strategy == Strategy::Hull,
                      o.playTime.has_value(), std::string(name(q.strategy)), unit);
      const double staticMin = verdict.clearanceStatic;
      const double obstacleMin = verdict.clearanceObstacles;
      if (verdict.status == PlanVerdict::Status::InternalError) {
        // A roadmap read from a file may claim a camera radius its spheres do not keep (a
        // file edited, or written by another tool, with valid checksums): then the file is
        // at fault, not the planner (exit 2, naming it).
        if (!loadedFrom.empty()) {
          const std::string broken = brokenClaim(map, scene);
          if (!broken.empty())
            throw InputError("the roadmap file " + loadedFrom +
                             " does not keep the camera radius " + fmtNumber(map.cameraRadius) +
                             " it was built for: " + broken + " (rebuild it with vtp build)");
        }
        status = "internal_error";
        reason = verdict.reason;
        exitCode = kExitInternal;
      } else if (verdict.status == PlanVerdict::Status::ObstacleHit) {
        status = "obstacle_hit";
        reason = verdict.reason;
        exitCode = kExitObstacleHit;
      }
      certificate = {{"clearance_static", number(staticMin)},
                     {"clearance_obstacles", number(obstacleMin)},
                     {"clearance_cap", 2.0 * q.cameraRadius},
                     {"camera_radius", q.cameraRadius},
                     {"roadmap_camera_radius", map.cameraRadius}};
    }

    j["status"] = status;
    j["reason"] = reason;
    j["reason_code"] =
        ok || status != "no_path" ? Json(nullptr) : Json(std::string(name(plan.why)));
    j["certificate"] = certificate;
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
    // The camera along the static path ends where its frames end: a --duration too short for
    // it to follow the path stopped 5 m short of the goal with "status: ok" and nothing said
    // (the sixth hostile campaign). Within the camera radius counts as reached.
    Json cameraExtra = nullptr;
    if (!o.playTime && ok && !frames.empty()) {
      const double endToGoal = distance(frames.back().position, q.goal);
      cameraExtra = {{"frames", frames.size()},
                     {"end_to_goal", endToGoal},
                     {"reached_goal", endToGoal <= std::max(q.cameraRadius, 1e-9)}};
    }
    j["camera"] = cameraExtra;
    j["roadmap"] = {{"spheres", map.spheres.size()}, {"portals", map.portals.size()},
                    {"edges", map.edges.size()},     {"components", map.componentCount},
                    {"coverage", map.coverage},      {"camera_radius", map.cameraRadius}};
    j["length_unit"] = unit;  // the scene's (Planner::lengthUnit): 1 in metres

    // Without a path the file still says this run's result, its header and no frame: an
    // earlier run's frames were left in it (the fifth hostile campaign).
    if (!o.trajectoryPath.empty()) writeFileAtomically(o.trajectoryPath, trajectoryCsv(frames));

    if (o.json) {
      out << j.dump() << '\n';
    } else {
      out << "status: " << status << (reason.empty() ? "" : " (" + reason + ")") << '\n';
      // Four significant digits for a reader ("0.799999 m" read as noise; the JSON keeps
      // every digit).
      auto shown = [](const Json& v) {
        return v.is_number() ? fmtReadable(v.get<double>(), 4) : v.dump();
      };
      if (ok) {
        const Json& mm = j["metrics"];
        // Lengths in the scene's unit: "m" in a metre scene, "units" in any other.
        const std::string units = lengthUnitName(unit);
        out << "coarse: " << coarse.size() << " nodes, cost " << shown(plan.coarse.cost) << '\n'
            << "path: " << path.size() << " points, length " << shown(mm["length"]) << ' ' << units
            << ", visibility " << shown(mm["visibility"]) << ", the camera's centre "
            << shown(mm["clearance_static"]) << ' ' << units << " from the geometry"
            << (mm["clearance_obstacles"].is_null() ? std::string(" (no obstacles)")
                                                    : " and " + shown(mm["clearance_obstacles"]) +
                                                          ' ' + units + " from the obstacles")
            << " (camera radius " << fmtNumber(q.cameraRadius, 6) << ' ' << units
            << "), smoothness " << shown(mm["smoothness"]) << " rad/" << perLengthUnitName(unit)
            << '\n';
        if (!cameraExtra.is_null() && !cameraExtra["reached_goal"].get<bool>())
          out << "camera: " << frames.size() << " frames; the camera ends "
              << shown(cameraExtra["end_to_goal"]) << ' ' << units
              << " from the goal, not at it, after its transition and 3 s of settling (a longer "
                 "--duration gives it a slower target)\n";
        if (o.playTime) {
          out << "flight: " << flightExtra["replans"] << " replans ("
              << flightExtra["failed_replans"] << " without a path";
          if (flightExtra["replans_from_camera"].get<int>() > 0)
            out << ", " << flightExtra["replans_from_camera"]
                << " from the camera, held back by an obstacle";
          out << "), " << frames.size() << " frames";
          if (flightExtra["reached_goal"].get<bool>())
            out << ", the camera at the goal\n";
          else {
            // What the run shows, not a guess: how long the camera had after the transition,
            // and the replans that found no path.
            const double settle = *o.playTime - o.duration.value_or(*o.playTime);
            out << "; the camera ends " << shown(flightExtra["end_to_goal"]) << ' ' << units
                << " from the goal, not at it, " << fmtNumber(settle, 3)
                << " s after its transition";
            if (flightExtra["failed_replans"].get<int>() > 0)
              out << " (" << flightExtra["failed_replans"] << " replans found no path: an obstacle "
                  << "across the way?)";
            if (settle < 1.0)
              out << " (a --duration 1 s or more shorter than --time lets it settle)";
            out << '\n';
          }
        }
      }
      out << "search: " << expanded << " expansions";
      if (refinedProcessed > 0)
        out << " (heuristic refined after " << refinementStart(q.staticRefineAfter) << ": "
            << refinedProcessed << " nodes processed by the static A* from the goal)";
      out << ", " << tested << " edges tested, " << blocked << " blocked; time " << shown(searchMs)
          << " ms search, " << shown(smoothingMs) << " ms smoothing, "
          << shown(m["time_ms"]["total"])
          << " ms in all (the roadmap's reading or building included)\n";
      if (!o.trajectoryPath.empty())
        out << "wrote " << o.trajectoryPath << " (" << frames.size() << " frames)\n";
    }
    // A static plan's frames have times, but its obstacles stood still at their places at
    // time 0: flown at those times past moving obstacles, the camera may meet them (a new
    // user's exported trajectory came within 0.1 m of one, under its camera radius).
    if (!o.trajectoryPath.empty() && !o.playTime && ok &&
        std::any_of(obstacles.begin(), obstacles.end(),
                    [](const Obstacle& b) { return b.moves(); }))
      err << "vtp plan: note: " << o.trajectoryPath
          << "'s frames avoid the obstacles where they are at time 0, not as they move; give "
             "--time T to fly while they move and replan\n";
    // A focus outside the domain is allowed (the thing looked at may stand outside the space
    // the camera may use), but one below the floor or far away is more often a typo: it was
    // planned at visibility 0 with nothing said (a new user's trial).
    if (!map.domain.empty() && !map.domain.contains(s.focus))
      err << "vtp plan: note: the focus (" << fmtNumber(s.focus.x, 6) << ", "
          << fmtNumber(s.focus.y, 6) << ", " << fmtNumber(s.focus.z, 6)
          << ") is outside the roadmap's domain; the camera looks at it from inside the domain\n";
    // A ball holding the focus casts no shadow (SPEC 3: a target's own bounding ball is no
    // occluder), so the visibility can rise as such a ball moves onto the focus: said (the
    // hostile campaign took it for a wrong result).
    for (std::size_t k = 0; k < obstacles.size(); ++k)
      if (contains(obstacles[k].at(0.0), s.focus)) {
        err << "vtp plan: note: the focus lies inside obstacle " << k
            << " (at time 0): a ball that holds the focus is taken for its own bounding ball "
               "and casts no shadow (SPEC 3, visibility cones)\n";
        break;
      }
    if (exitCode == kExitInternal) err << "vtp plan: " << reason << '\n';
    if (o.check) {
      const int claims = checkClaims(s, j, o.scenario, err);
      // A failed certificate (4) or an obstacle hit (5) is not for the claims to pass over:
      // it wins unless a claim expects exactly that status (a scenario that shows a cheaper
      // strategy hitting an obstacle). Before, claims on other fields exited 0.
      if (exitCode == kExitInternal || exitCode == kExitObstacleHit) {
        const bool expected =
            std::any_of(s.expect.begin(), s.expect.end(), [&](const ScenarioClaim& c) {
              return c.field == "status" && c.isText && c.text == status;
            });
        if (!expected) {
          err << "vtp plan: --check: the plan's status is " << status << " (exit " << exitCode
              << "), which no claim of " << o.scenario << " expects\n";
          return exitCode;
        }
      }
      return claims;
    }
    return exitCode;
  } catch (const std::exception& e) {
    err << "vtp plan: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
