#include "headless.h"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include "plan_runner.h"
#include "scene_document.h"
#include "shot_manifest.h"
#include "vtp/io/png_image.h"
#include "vtp/io/scenario.h"
#include "vtp/io/screenshot_text.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/support/file_paths.h"
#include "vtp/widgets/compare_view.h"
#include "vtp/widgets/explain.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/roadmap_view.h"
#include "vtp/widgets/video_writer.h"
#include "x_display.h"

namespace vtp::studio {
namespace {

// A scenario loaded once for every shot of it: the document, its roadmap, and (for the
// plan stages) the planner and the query's plan.
struct LoadedScenario {
  SceneDocument doc;
  std::shared_ptr<const Roadmap> map;
  std::unique_ptr<RayScene> scene;
  std::unique_ptr<Planner> planner;
  std::shared_ptr<PlanRecords> plan;
  double lengthUnit = 1.0;  // the scene's, as the planner measures it (Planner::lengthUnit)
};

class ScenarioCache {
 public:
  LoadedScenario& roadmap(const std::string& path) {
    auto& slot = loaded_[path];
    if (!slot) {
      auto s = std::make_unique<LoadedScenario>();
      s->doc = scenarioDocument(path);
      s->map = std::make_shared<const Roadmap>(scenarioRoadmap(s->doc));
      s->scene = std::make_unique<RayScene>(*s->doc.mesh);  // the unit's, then the planner's
      s->lengthUnit = measureSceneScale(*s->scene, s->map->domain, s->map->params.seed).unit;
      slot = std::move(s);
    }
    return *slot;
  }
  LoadedScenario& plan(const std::string& path) {
    LoadedScenario& s = roadmap(path);
    if (!s.doc.scenario) throw UsageError(path + ": the plan stages need a scenario file");
    if (!s.plan) {
      s.planner = std::make_unique<Planner>(*s.map, *s.scene);
      s.plan =
          runPlan(*s.planner, scenarioQuery(*s.doc.scenario), scenarioObstacles(*s.doc.scenario));
    }
    return s;
  }

 private:
  std::map<std::string, std::unique_ptr<LoadedScenario>> loaded_;
};

// The shot's camera (its own, else the scenario's); a stage that shows one edge test
// (obstacles) looks closely at it, from that direction. False when there is none.
template <class SetCamera>
bool shotCamera(const Shot& shot, const SceneDocument& doc, const std::optional<Ball>& edge,
                SetCamera setCamera) {
  std::optional<ScenarioView> v = shot.camera;
  if (!v && doc.scenario) v = doc.scenario->view;
  if (!v) return false;
  setCamera(v->position, v->focalPoint, v->up);
  if (edge && !shot.camera) {
    const Vec3 dir = normalized(v->position - v->focalPoint);
    setCamera(edge->center + dir * (edge->radius * 6.0), edge->center, v->up);
  }
  return true;
}

void checkStep(int step, int last, const Shot& shot, const char* what) {
  if (step > last)
    throw UsageError("--step " + std::to_string(step) + ": the " + shot.stage + " stage of " +
                     shot.scenario + what + " has steps 0 to " + std::to_string(last));
}

// Compare mode of a plan stage: plan B is the scenario's query with the shot's strategy
// and alpha; both sides share the camera (the obstacles stage: zoomed on A's edge test).
void renderCompare(const Shot& shot, LoadedScenario& s, const std::string& png) {
  Query qb = s.plan->query;
  if (shot.compareStrategy) qb.strategy = *shot.compareStrategy;
  if (shot.compareAlpha) qb.alpha = *shot.compareAlpha;
  const auto b = runPlan(*s.planner, qb, scenarioObstacles(*s.doc.scenario));
  CompareView view;
  view.setScene(*s.doc.mesh, s.doc.domain, s.doc.name);
  view.setRoadmap(s.map);
  view.setPlans(s.plan, b);
  view.setStage(*planStageFromName(shot.stage));
  checkStep(shot.step, view.lastStep(), shot, " compared");
  view.setStep(shot.step);
  if (!shotCamera(shot, s.doc, view.view(0).shownEdgeExtent(),
                  [&](const Vec3& p, const Vec3& f, const Vec3& up) { view.setCamera(p, f, up); }))
    view.resetCamera(0.5 * shot.width / shot.height, shot.width / 2);
  renderToPng(view, shot.width, shot.height, png);
}

// The views as a shot shows them (its screenshot and its Explain text share them): the
// scenario's scene and roadmap at a stage; a roadmap stage at the shot's step; a plan stage
// at the shot's step over a base view at the scene stage.
void showScenario(RoadmapView& view, const LoadedScenario& s, RoadmapStage stage) {
  view.setScene(*s.doc.mesh, s.doc.domain, s.doc.name);
  view.setLengthUnit(s.lengthUnit);
  view.setRoadmap(s.map);
  view.setStage(stage);
}

void showRoadmapStep(RoadmapView& view, const Shot& shot, const LoadedScenario& s) {
  showScenario(view, s, *roadmapStageFromName(shot.stage));
  checkStep(shot.step, view.lastStep(), shot, "");
  view.setStep(shot.step);
}

void showPlanStep(PlanView& view, const Shot& shot, const LoadedScenario& s) {
  view.setShown(true);
  view.setStage(*planStageFromName(shot.stage));
  view.setPlan(s.plan);
  checkStep(shot.step, view.lastStep(), shot, "");
  view.setStep(shot.step);
}

void renderPlan(const Shot& shot, ScenarioCache& cache, const std::string& png) {
  LoadedScenario& s = cache.plan(shot.scenario);
  if (shot.compare) {
    renderCompare(shot, s, png);
    return;
  }
  RoadmapView base;
  showScenario(base, s, RoadmapStage::Scene);
  PlanView view(base);
  showPlanStep(view, shot, s);
  // (Looking along the disks' crossing line would show the X of the regions, but inside a
  // maze the walls hide it; the Predicate Lab shows that view.)
  if (!shotCamera(shot, s.doc, view.shownEdgeExtent(),
                  [&](const Vec3& p, const Vec3& f, const Vec3& up) { base.setCamera(p, f, up); }))
    base.resetCamera(static_cast<double>(shot.width) / shot.height, shot.width);
  renderToPng(base, view, shot.width, shot.height, png);
}

void renderRoadmap(const Shot& shot, ScenarioCache& cache, const std::string& png) {
  LoadedScenario& s = cache.roadmap(shot.scenario);
  RoadmapView view;
  showRoadmapStep(view, shot, s);
  if (!shotCamera(shot, s.doc, std::nullopt,
                  [&](const Vec3& p, const Vec3& f, const Vec3& up) { view.setCamera(p, f, up); }))
    view.resetCamera(static_cast<double>(shot.width) / shot.height, shot.width);
  renderToPng(view, shot.width, shot.height, png);
}

void renderShot(const Shot& shot, ScenarioCache& cache, const std::string& png) {
  if (isPlanStage(shot.stage)) {
    renderPlan(shot, cache, png);
  } else if (isRoadmapStage(shot.stage)) {
    renderRoadmap(shot, cache, png);
  } else {
    // A step past the case's last is refused, as in the other stages (it was drawn as the
    // last step, so "step 99" showed step 4 and said so only in the picture).
    PredicateView view;
    view.setCase(loadCase(shot.scenario, shot.caseId));
    checkStep(shot.step, view.stepCount(), shot, "");
    view.setStep(shot.step);
    renderToPng(view, shot.width, shot.height, png);
  }
}

Shot shotOf(const StudioOptions& o) {
  Shot s;
  s.name = "screenshot";
  s.scenario = o.scenario;
  s.caseId = o.caseId;
  s.stage = o.stage;
  s.step = o.step;
  s.width = o.width;
  s.height = o.height;
  s.compare = o.compare;
  s.compareStrategy = o.compareStrategy;
  s.compareAlpha = o.compareAlpha;
  return s;
}

// The Explain panel's words for the shot's stage and step, from the views set up as for a
// screenshot but not rendered (no X server needed). Compare mode: plan A's.
Explanation explainShot(const Shot& shot, ScenarioCache& cache) {
  if (isPlanStage(shot.stage)) {
    LoadedScenario& s = cache.plan(shot.scenario);
    RoadmapView base;
    showScenario(base, s, RoadmapStage::Scene);
    PlanView view(base);
    showPlanStep(view, shot, s);
    return explainPlanStep(*s.map, *s.plan, view.stage(), view.step(), view.shownEdgeTest());
  }
  if (isRoadmapStage(shot.stage)) {
    LoadedScenario& s = cache.roadmap(shot.scenario);
    RoadmapView view;
    showRoadmapStep(view, shot, s);
    return explainRoadmapStep(*s.map, view.stage(), view.step(), s.lengthUnit);
  }
  const PredicateCase c = loadCase(shot.scenario, shot.caseId);
  PredicateView view;
  view.setCase(c);
  checkStep(shot.step, view.stepCount(), shot, "");
  view.setStep(shot.step);
  return explainPredicateStep(c, view.result(), view.trace(), view.step());
}

// Plain text: the title, the paragraphs, the source line.
std::string explanationText(const Explanation& e) {
  return e.title + "\n\n" + e.text + "\n\n" + (e.source.empty() ? "" : "From " + e.source + ".\n");
}

// The files a headless run reads: the scenario, its mesh and roadmap files (or a cases file).
std::vector<std::string> inputsOf(const std::string& scenario) {
  std::vector<std::string> inputs = {scenario};
  try {
    const Scenario s = readScenario(scenario);
    inputs.push_back(s.scene.resolvedFile);
    inputs.push_back(s.roadmap.resolvedFile);
  } catch (const std::exception&) {
    // Not a scenario (a cases file): the file itself is the input; its errors come later.
  }
  return inputs;
}

void writeExplanation(const StudioOptions& o, ScenarioCache& cache, std::ostream& out) {
  const std::string text = explanationText(explainShot(shotOf(o), cache));
  if (o.explain == "-") {
    out << text << std::flush;
    // (Standard output full or closed: the words were lost and the exit was 0.)
    if (!out) throw std::runtime_error("cannot write the explanation to standard output");
  } else {
    writeFileAtomically(o.explain, text);
  }
}

// Debian's VTK renders through X only: without a display it aborts; say so instead.
void requireDisplay() {
  const std::string problem = xDisplayProblem();
  if (!problem.empty()) throw UsageError("headless " + problem);
}

}  // namespace

// OUT.png -> OUT_0042.png.
std::string sequencePath(const std::string& png, int step) {
  std::string stem = png;
  if (stem.size() >= 4 && stem.compare(stem.size() - 4, 4, ".png") == 0)
    stem.resize(stem.size() - 4);
  char number[16];
  std::snprintf(number, sizeof number, "_%04d.png", step);
  return stem + number;
}

// Every file a --screenshot run writes is refused up front when it is a folder, pipe or
// device (a PNG renamed over /dev/null replaced the device), or one of the run's inputs (the
// scenario, its mesh and roadmap files; a cases file): PNG and text sidecar, each image of a
// sequence, the video.
void requireScreenshotOutputs(const StudioOptions& o) {
  const std::vector<std::string> inputs = inputsOf(o.scenario);
  if (!o.explain.empty() && o.explain != "-") {
    requireOutputPath(o.explain, "--explain", inputs);
    if (o.explain == o.screenshot || o.explain == screenshotTextPath(o.screenshot))
      throw UsageError("--explain " + o.explain + ": the screenshot writes that file");
  }
  if (o.screenshot.empty()) return;
  const auto require = [&](const std::string& png) {
    requireOutputPath(png, "--screenshot", inputs);
    if (!isVideoPath(png)) requireOutputPath(screenshotTextPath(png), "--screenshot", inputs);
  };
  if (!o.stepsFrom || isVideoPath(o.screenshot)) {
    require(o.screenshot);
    return;
  }
  for (int step = *o.stepsFrom; step <= *o.stepsTo; step += o.stepsBy)
    require(sequencePath(o.screenshot, step));
}

int runScreenshot(const StudioOptions& o, std::ostream& err) {
  try {
    requireScreenshotOutputs(o);
    requireDisplay();
    disableMultisampling();
    ScenarioCache cache;
    if (!o.stepsFrom) {
      renderShot(shotOf(o), cache, o.screenshot);
      if (!o.explain.empty()) writeExplanation(o, cache, std::cout);
      return 0;
    }
    // An image sequence: the scenario is loaded and planned once for all of its steps.
    Shot shot = shotOf(o);
    const int count = (*o.stepsTo - *o.stepsFrom) / o.stepsBy + 1;
    // Progress on a terminal only (a count that rewrites itself); the last line always.
    const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) == 1;
    int done = 0;
    // The last step checked first, named as the range given (a video past the stage's end
    // failed after every frame before it, as "--step 182", a number never typed).
    const int last = *o.stepsFrom + (count - 1) * o.stepsBy;
    try {
      Shot probe = shot;
      probe.step = last;
      (void)explainShot(probe, cache);  // the views set up as for the shot, not rendered
    } catch (const UsageError& e) {
      const std::string what = e.what();
      const auto colon = what.find(": ");
      const std::string range = std::to_string(*o.stepsFrom) + ":" + std::to_string(*o.stepsTo) +
                                (o.stepsBy > 1 ? ":" + std::to_string(o.stepsBy) : "");
      throw UsageError("--steps " + range + " (last step " + std::to_string(last) + ")" +
                       (what.rfind("--step ", 0) == 0 && colon != std::string::npos
                            ? what.substr(colon)
                            : ": " + what));
    }
    if (isVideoPath(o.screenshot)) {
      // One video: each step rendered to a temporary PNG, read back, then removed.
      // The camera stage's frames are 1/30 s apart: every BY-th of them at 30 / BY per second
      // is its real time (at 30, `--steps 0:180:3` played a 6 s flight in 2 s), rounded to a
      // whole number (the encoder's rate is an integer): exact when BY divides 30.
      const int fps =
          o.fps > 0
              ? o.fps
              : (o.stage == "camera" ? std::max(1, static_cast<int>(std::lround(30.0 / o.stepsBy)))
                                     : 10);
      VideoWriter video(o.screenshot, fps);
      // In a folder of its own (mkdtemp: created exclusively, mode 0700): a fixed name in
      // /tmp ("vtp_video_frame_<pid>.png") wrote through a link planted there.
      std::string folder = (std::filesystem::temp_directory_path() / "vtp_video_XXXXXX").string();
      if (::mkdtemp(folder.data()) == nullptr)
        throw std::runtime_error("cannot make a temporary folder for the video's frames in " +
                                 std::filesystem::temp_directory_path().string() + ": " +
                                 std::strerror(errno));
      const std::filesystem::path frame = std::filesystem::path(folder) / "frame.png";
      struct Remove {  // the folder with its frame and text sidecar, also on an error
        std::filesystem::path dir;
        ~Remove() {
          std::error_code ec;
          std::filesystem::remove_all(dir, ec);
        }
      } remove{folder};
      for (int step = *o.stepsFrom; step <= *o.stepsTo; step += o.stepsBy) {
        shot.step = step;
        renderShot(shot, cache, frame.string());
        video.add(readPng(frame.string()));
        ++done;
        if (terminal) err << "\rvtp-studio: " << done << " of " << count << " frames" << std::flush;
      }
      video.finish();
      if (terminal) err << '\n';
      err << "vtp-studio: " << done << " frames at " << fps << " per second, " << o.screenshot
          << '\n';
      return 0;
    }
    // The last step first: a range past the stage's end is refused before any image is
    // written (it left images 286 to 289 of 286:300 behind).
    shot.step = last;
    renderShot(shot, cache, sequencePath(o.screenshot, last));
    ++done;
    for (int step = *o.stepsFrom; step < last; step += o.stepsBy) {
      shot.step = step;
      renderShot(shot, cache, sequencePath(o.screenshot, step));
      ++done;
      if (terminal) err << "\rvtp-studio: " << done << " of " << count << " images" << std::flush;
    }
    if (terminal) err << '\n';
    err << "vtp-studio: " << done << " images, " << sequencePath(o.screenshot, *o.stepsFrom)
        << " to " << sequencePath(o.screenshot, *o.stepsFrom + (count - 1) * o.stepsBy) << '\n';
    return 0;
  } catch (const std::exception& e) {
    err << "vtp-studio: " << e.what() << '\n';
    return 2;
  }
}

int runExplain(const StudioOptions& o, std::ostream& out, std::ostream& err) {
  try {
    requireScreenshotOutputs(o);
    ScenarioCache cache;
    writeExplanation(o, cache, out);
    return 0;
  } catch (const std::exception& e) {
    err << "vtp-studio: " << e.what() << '\n';
    return 2;
  }
}

int runShots(const std::string& manifest, const std::string& outDir, std::ostream& out,
             std::ostream& err) {
  std::vector<Shot> shots;
  try {
    requireDisplay();
    shots = readShotManifest(manifest);
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (!std::filesystem::is_directory(outDir))
      throw UsageError("--out " + outDir + ": not a folder and cannot be created" +
                       (ec ? ": " + ec.message() : std::string()));
    // Before any shot: no output (a PNG, a sidecar, or the stale ones removed first) may be
    // an input (the manifest, a shot's scenario or cases file, its mesh and roadmap): the
    // stale-sidecar removal deleted a scenario named like a sidecar, and a manifest named
    // like one was overwritten by a shot's text.
    std::vector<std::string> inputs = {manifest};
    for (const Shot& shot : shots)
      for (const std::string& in : inputsOf(shot.scenario))
        inputs.push_back(in);
    for (const Shot& shot : shots) {
      const std::string png = (std::filesystem::path(outDir) / (shot.name + ".png")).string();
      requireOutputPath(png, "--out", inputs);
      requireOutputPath(screenshotTextPath(png), "--out", inputs);
    }
  } catch (const std::exception& e) {
    err << "vtp-studio: " << e.what() << '\n';
    return 2;
  }
  disableMultisampling();
  ScenarioCache cache;
  int failed = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const Shot& shot = shots[i];
    const std::string png = (std::filesystem::path(outDir) / (shot.name + ".png")).string();
    // An old output must not stand in for a shot that fails now.
    std::error_code ec;
    std::filesystem::remove(png, ec);
    std::filesystem::remove(screenshotTextPath(png), ec);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      renderShot(shot, cache, png);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char line[64];
      std::snprintf(line, sizeof line, " (%.2f s)", s);
      out << "[" << i + 1 << "/" << shots.size() << "] " << shot.name << line << std::endl;
    } catch (const std::exception& e) {
      ++failed;
      err << "vtp-studio: shot \"" << shot.name << "\" (" << shot.scenario << "): " << e.what()
          << '\n';
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[96];
  std::snprintf(line, sizeof line, "%zu of %zu shots rendered in %.1f s", shots.size() - failed,
                shots.size(), total);
  out << line << " to " << outDir << '\n';
  return failed == 0 ? 0 : 2;
}

}  // namespace vtp::studio
