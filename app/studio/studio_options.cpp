#include "studio_options.h"

#include <charconv>
#include <optional>
#include <ostream>

#include "plan_runner.h"
#include "scene_document.h"
#include "vtp/io/predicate_json.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/widgets/compare_view.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp::studio {
namespace {

int toInt(const std::string& s, const std::string& option) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size())
    throw UsageError(option + ": expected an integer, got \"" + s + "\"");
  return v;
}

}  // namespace

std::string usage() {
  return "usage: vtp-studio [FILE] [--scenario FILE] [--case ID] [--stage STAGE] [--step N]\n"
         "                  [--compare STRATEGY:ALPHA] [--screenshot OUT.png] [--size WxH]\n"
         "  STAGE: predicate (FILE: predicate cases) or scene, spheres, portals, graph,\n"
         "         visibility, or search, obstacles, cones, smoothing, camera (FILE: a\n"
         "         scenario; its roadmap is loaded or built from its build parameters,\n"
         "         deterministically; the plan stages plan its query).\n"
         "  --compare STRATEGY:ALPHA (plan stages, with --screenshot): compare mode, the\n"
         "         query planned again with another strategy and/or alpha (\"sphere:0\",\n"
         "         \"segment\", \":0.5\"), A left and B right.\n"
         "  --screenshot renders the view headless to OUT.png (needs an X server) and exits,\n"
         "         with OUT.text.json beside it: every text the picture shows.\n"
         "  Exit code 0 on success, 2 on an error (the message names the file or option).\n";
}

StudioOptions parseOptions(const std::vector<std::string>& args) {
  StudioOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--scenario") {
      o.scenario = value();
    } else if (a == "--case") {
      o.caseId = value();
    } else if (a == "--stage") {
      o.stage = value();
    } else if (a == "--step") {
      o.step = toInt(value(), a);
      if (o.step < 0) throw UsageError("--step: must be 0 or more");
    } else if (a == "--compare") {
      const std::string& s = value();
      const auto colon = s.find(':');
      const std::string st = s.substr(0, colon);
      if (!st.empty()) {
        o.compareStrategy = strategyFromName(st);
        if (!o.compareStrategy)
          throw UsageError("--compare: unknown strategy \"" + st +
                           "\" (thesis, regions13, hull, sphere, segment)");
      }
      if (colon != std::string::npos) {
        const std::string al = s.substr(colon + 1);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(al.data(), al.data() + al.size(), v);
        if (ec != std::errc() || end != al.data() + al.size() || !(v >= 0.0))
          throw UsageError("--compare: alpha must be a number >= 0, got \"" + al + "\"");
        o.compareAlpha = v;
      }
      if (!o.compareStrategy && !o.compareAlpha)
        throw UsageError("--compare: expected STRATEGY:ALPHA, STRATEGY or :ALPHA");
      o.compare = true;
    } else if (a == "--screenshot") {
      o.screenshot = value();
    } else if (a == "--size") {
      const std::string& s = value();
      const auto x = s.find('x');
      if (x == std::string::npos) throw UsageError("--size: expected WxH, got \"" + s + "\"");
      o.width = toInt(s.substr(0, x), a);
      o.height = toInt(s.substr(x + 1), a);
      if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw UsageError("--size: " + s + " is out of range (16 to 8192)");
    } else if (!a.empty() && a[0] == '-') {
      // Qt's own options (-platform, -style, ...) pass through in GUI mode.
      if (a.rfind("--", 0) == 0) throw UsageError("unknown option " + a);
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw UsageError("unexpected argument " + a);
    }
  }
  if (o.stage != "predicate" && !isRoadmapStage(o.stage) && !isPlanStage(o.stage))
    throw UsageError("--stage " + o.stage +
                     ": unknown stage (predicate, scene, spheres, portals, graph, visibility, "
                     "search, obstacles, cones, smoothing, camera)");
  if (!o.screenshot.empty() && o.scenario.empty())
    throw UsageError("--screenshot needs --scenario FILE");
  if (o.compare && !isPlanStage(o.stage))
    throw UsageError("--compare needs a plan stage (search, obstacles, cones, smoothing, camera)");
  return o;
}

PredicateCase loadCase(const std::string& path, const std::string& id) {
  const std::vector<PredicateCase> cases = readPredicateCases(path);
  if (cases.empty()) throw UsageError(path + ": the file has no cases");
  for (const PredicateCase& c : cases)
    if (id.empty() || c.id == id) return c;
  throw UsageError(path + ": no case with id \"" + id + "\"");
}

bool isRoadmapStage(const std::string& stage) {
  return roadmapStageFromName(stage).has_value();
}

bool isPlanStage(const std::string& stage) {
  return planStageFromName(stage).has_value();
}

namespace {

// The scenario's camera; a stage that shows one edge test (obstacles) looks closely at it,
// from the scenario's direction.
template <class SetCamera>
void scenarioCamera(const ScenarioView& v, const std::optional<Ball>& edge, SetCamera setCamera) {
  setCamera(v.position, v.focalPoint, v.up);
  if (edge) {
    const Vec3 dir = normalized(v.position - v.focalPoint);
    setCamera(edge->center + dir * (edge->radius * 6.0), edge->center, v.up);
  }
}

// Compare mode of a plan stage: plan B is the scenario's query with --compare's strategy
// and alpha; both sides share the scenario's camera (the obstacles stage: zoomed on A's edge
// test).
void renderCompareScreenshot(const StudioOptions& o, const SceneDocument& doc,
                             const std::shared_ptr<const Roadmap>& map, const Planner& planner,
                             std::shared_ptr<PlanRecords> a) {
  Query qb = a->query;
  if (o.compareStrategy) qb.strategy = *o.compareStrategy;
  if (o.compareAlpha) qb.alpha = *o.compareAlpha;
  const auto b = runPlan(planner, qb, scenarioObstacles(*doc.scenario));
  CompareView view;
  view.setScene(*doc.mesh, doc.domain, doc.name);
  view.setRoadmap(map);
  view.setPlans(std::move(a), b);
  view.setStage(*planStageFromName(o.stage));
  if (o.step > view.lastStep())
    throw UsageError("--step " + std::to_string(o.step) + ": the " + o.stage + " stage of " +
                     o.scenario + " compared has steps 0 to " + std::to_string(view.lastStep()));
  view.setStep(o.step);
  if (doc.scenario->view) {
    scenarioCamera(*doc.scenario->view, view.view(0).shownEdgeExtent(),
                   [&](const Vec3& p, const Vec3& f, const Vec3& up) { view.setCamera(p, f, up); });
  } else {
    view.resetCamera(0.5 * o.width / o.height);
  }
  renderToPng(view, o.width, o.height, o.screenshot);
}

// A plan stage of a scenario: its roadmap, its query planned, the stage's step rendered.
void renderPlanScreenshot(const StudioOptions& o) {
  const SceneDocument doc = scenarioDocument(o.scenario);
  if (!doc.scenario) throw UsageError(o.scenario + ": the plan stages need a scenario file");
  auto map = std::make_shared<const Roadmap>(scenarioRoadmap(doc));
  const RayScene scene(*doc.mesh);
  const Planner planner(*map, scene);
  const auto records =
      runPlan(planner, scenarioQuery(*doc.scenario), scenarioObstacles(*doc.scenario));
  if (o.compare) {
    renderCompareScreenshot(o, doc, map, planner, records);
    return;
  }
  RoadmapView base;
  base.setScene(*doc.mesh, doc.domain, doc.name);
  base.setRoadmap(map);
  base.setStage(RoadmapStage::Scene);
  PlanView view(base);
  view.setShown(true);
  view.setStage(*planStageFromName(o.stage));
  view.setPlan(records);
  if (o.step > view.lastStep())
    throw UsageError("--step " + std::to_string(o.step) + ": the " + o.stage + " stage of " +
                     o.scenario + " has steps 0 to " + std::to_string(view.lastStep()));
  view.setStep(o.step);
  if (doc.scenario->view) {
    // (Looking along the disks' crossing line would show the X of the regions, but inside a
    // maze the walls hide it; the Predicate Lab shows that view.)
    scenarioCamera(*doc.scenario->view, view.shownEdgeExtent(),
                   [&](const Vec3& p, const Vec3& f, const Vec3& up) { base.setCamera(p, f, up); });
  } else {
    base.resetCamera(static_cast<double>(o.width) / o.height);
  }
  renderToPng(base, view, o.width, o.height, o.screenshot);
}

// A roadmap stage of a scenario, rendered off screen.
void renderRoadmapScreenshot(const StudioOptions& o) {
  const SceneDocument doc = scenarioDocument(o.scenario);
  auto map = std::make_shared<const Roadmap>(scenarioRoadmap(doc));
  RoadmapView view;
  view.setScene(*doc.mesh, doc.domain, doc.name);
  view.setRoadmap(map);
  view.setStage(*roadmapStageFromName(o.stage));
  if (o.step > view.lastStep())
    throw UsageError("--step " + std::to_string(o.step) + ": the " + o.stage + " stage of " +
                     o.scenario + " has steps 0 to " + std::to_string(view.lastStep()));
  view.setStep(o.step);
  if (doc.scenario && doc.scenario->view) {
    const ScenarioView& v = *doc.scenario->view;
    view.setCamera(v.position, v.focalPoint, v.up);
  } else {
    view.resetCamera(static_cast<double>(o.width) / o.height);
  }
  renderToPng(view, o.width, o.height, o.screenshot);
}

}  // namespace

int runScreenshot(const StudioOptions& o, std::ostream& err) {
  try {
    if (isPlanStage(o.stage)) {
      disableMultisampling();
      renderPlanScreenshot(o);
      return 0;
    }
    if (isRoadmapStage(o.stage)) {
      disableMultisampling();
      renderRoadmapScreenshot(o);
      return 0;
    }
    const PredicateCase c = loadCase(o.scenario, o.caseId);
    disableMultisampling();
    renderCaseToPng(c, o.step, o.width, o.height, o.screenshot);
    return 0;
  } catch (const std::exception& e) {
    err << "vtp-studio: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace vtp::studio
