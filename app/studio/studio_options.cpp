#include "studio_options.h"

#include <charconv>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>

#include "shot_manifest.h"
#include "vtp/io/predicate_json.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp::studio {
namespace {

// Whether the file reads as a predicate cases file ("cases" in its first 4 KB, as the
// window's File > Open tells them apart: DocumentController::kindOf); an unreadable file
// counts as one (its error is the case reader's).
bool isCasesFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return true;
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find("\"cases\"") != std::string::npos;
}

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
         "                  [--steps FROM:TO[:BY]] [--fps N] [--explain OUT.txt]\n"
         "       vtp-studio --shots MANIFEST.json --out DIR\n"
         "  STAGE: predicate (FILE: predicate cases) or scene, spheres, portals, graph,\n"
         "         visibility, or search, obstacles, cones, smoothing, camera (FILE: a\n"
         "         scenario; its roadmap is loaded or built from its build parameters,\n"
         "         deterministically; the plan stages plan its query). Without --stage:\n"
         "         predicate for a cases file (or with --case), else scene.\n"
         "  --compare STRATEGY:ALPHA (plan stages, with --screenshot): compare mode, the\n"
         "         query planned again with another strategy and/or alpha (\"sphere:0\",\n"
         "         \"segment\", \":0.5\"), A left and B right.\n"
         "  --screenshot renders the view headless to OUT.png (needs an X server) and exits,\n"
         "         with OUT.text.json beside it: every text the picture shows.\n"
         "  --steps FROM:TO[:BY] (with --screenshot OUT.png) renders steps FROM to TO as an\n"
         "         image sequence OUT_0000.png, ... (numbered by step); with --screenshot\n"
         "         OUT.ogv as one video (Ogg Theora) at --fps N frames per second (1 to 120;\n"
         "         default 10, the camera stage 30 / BY: its real time).\n"
         "  --explain OUT.txt writes the Explain panel's words for the stage and step (what\n"
         "         was computed, its numbers, the thesis section) to OUT.txt, or to standard\n"
         "         output for -; no X server needed (compare mode: plan A's).\n"
         "  --shots MANIFEST.json --out DIR renders every shot of a screenshot manifest in\n"
         "         one process to DIR/NAME.png and DIR/NAME.text.json (docs/testing.md,\n"
         "         \"Screenshot suites\"); compare with `vtp compare-dir BASELINES DIR`.\n"
         "  Exit code 0 on success, 2 on an error (the message names the file or option).\n";
}

StudioOptions parseOptions(const std::vector<std::string>& args) {
  StudioOptions o;
  // An option given twice is refused, as vtp's are: the last one won in silence
  // (`--step 3 --step 4` showed step 4: the eighth hostile campaign).
  std::set<std::string> given;
  bool stageGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
      if (!given.insert(a).second) throw UsageError(a + " given twice (which one is meant?)");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--scenario") {
      const std::string& v = value();
      if (!o.scenario.empty())
        throw UsageError("--scenario " + v + ": the file " + o.scenario +
                         " is already given (which one is meant?)");
      o.scenario = v;
    } else if (a == "--case") {
      o.caseId = value();
    } else if (a == "--stage") {
      o.stage = value();
      stageGiven = true;
    } else if (a == "--step") {
      o.step = toInt(value(), a);
      if (o.step < 0) throw UsageError("--step: must be 0 or more");
      o.stepGiven = true;
    } else if (a == "--compare") {
      parseCompare(value(), "--compare", o.compareStrategy, o.compareAlpha);
      o.compare = true;
    } else if (a == "--shots") {
      o.shots = value();
    } else if (a == "--out") {
      o.outDir = value();
    } else if (a == "--steps") {
      const std::string& v = value();
      const auto c1 = v.find(':');
      if (c1 == std::string::npos)
        throw UsageError("--steps: expected FROM:TO[:BY], got \"" + v + "\"");
      const auto c2 = v.find(':', c1 + 1);
      o.stepsFrom = toInt(v.substr(0, c1), a);
      o.stepsTo =
          toInt(v.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1), a);
      if (c2 != std::string::npos) o.stepsBy = toInt(v.substr(c2 + 1), a);
      if (*o.stepsFrom < 0 || *o.stepsTo < *o.stepsFrom || o.stepsBy < 1 ||
          (*o.stepsTo - *o.stepsFrom) / o.stepsBy >= 100000)
        throw UsageError("--steps " + v +
                         ": expected 0 <= FROM <= TO, BY >= 1, at most 100000 images");
    } else if (a == "--screenshot") {
      o.screenshot = value();
      if (o.screenshot.empty()) throw UsageError("--screenshot needs a file name (OUT.png)");
    } else if (a == "--explain") {
      o.explain = value();
      if (o.explain.empty())
        throw UsageError("--explain needs a file name (OUT.txt, or - for standard output)");
    } else if (a == "--fps") {
      o.fps = toInt(value(), a);
      if (o.fps < 1 || o.fps > 120) throw UsageError("--fps: must be 1 to 120");
    } else if (a == "--size") {
      const std::string& s = value();
      const auto x = s.find('x');
      if (x == std::string::npos) throw UsageError("--size: expected WxH, got \"" + s + "\"");
      o.width = toInt(s.substr(0, x), a);
      o.height = toInt(s.substr(x + 1), a);
      if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw UsageError("--size: " + s + " is out of range (16 to 8192)");
    } else if (!a.empty() && a[0] == '-') {
      // Qt's own options (-platform, -style, ...) pass through in GUI mode; their values are
      // not a scenario file (`-platform offscreen --scenario S` took "offscreen" for one).
      if (a.rfind("--", 0) == 0) throw UsageError("unknown option " + a);
      static const std::set<std::string> kQtValued = {
          "-platform",    "-platformpluginpath", "-platformtheme", "-plugin", "-qwindowgeometry",
          "-qwindowicon", "-qwindowtitle",       "-session",       "-style",  "-stylesheet",
          "-display",     "-geometry",           "-title",         "-name",   "-qmljsdebugger"};
      if (kQtValued.count(a) != 0 && i + 1 < args.size()) ++i;
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw UsageError("unexpected argument " + a);
    }
  }
  // Without --stage the file says which: a cases file opens the Predicate Lab, anything else
  // (a scenario, a mesh, a roadmap) the scene stage (a scenario was read as cases: "expected
  // an object with an array "cases"", a new user's first contact).
  if (!stageGiven && !o.scenario.empty() && o.caseId.empty() && !isCasesFile(o.scenario))
    o.stage = "scene";
  if (o.stage != "predicate" && !isRoadmapStage(o.stage) && !isPlanStage(o.stage))
    throw UsageError("--stage " + o.stage +
                     ": unknown stage (predicate, scene, spheres, portals, graph, visibility, "
                     "search, obstacles, cones, smoothing, camera)");
  if (!o.screenshot.empty() && o.scenario.empty())
    throw UsageError("--screenshot needs --scenario FILE");
  if (!o.explain.empty() && o.scenario.empty()) throw UsageError("--explain needs --scenario FILE");
  if (!o.explain.empty() && o.stepsFrom)
    throw UsageError("--explain explains one step: use --step N, not --steps");
  if (!o.explain.empty() && o.explain == o.scenario)
    throw UsageError("--explain " + o.explain + ": the output would overwrite the input");
  if (isVideoPath(o.screenshot) && !o.stepsFrom)
    throw UsageError("--screenshot " + o.screenshot +
                     ": a video needs the steps it shows, --steps FROM:TO[:BY]");
  if (o.fps != 0 && !isVideoPath(o.screenshot))
    throw UsageError("--fps goes with a video, --screenshot OUT.ogv");
  if (!o.screenshot.empty() && o.screenshot == o.scenario)
    throw UsageError("--screenshot " + o.screenshot + ": the output would overwrite the input");
  if (o.stepsFrom && o.screenshot.empty())
    throw UsageError(
        "--steps FROM:TO[:BY] needs --screenshot OUT.png (the images are OUT_0000.png, ...)");
  if (!o.shots.empty() && (o.outDir.empty() || !o.screenshot.empty()))
    throw UsageError("--shots MANIFEST needs --out DIR (and no --screenshot)");
  if (!o.shots.empty() && !o.scenario.empty())
    throw UsageError("--shots MANIFEST renders the scenarios its shots name: no scenario " +
                     o.scenario);
  if (!o.outDir.empty() && o.shots.empty())
    throw UsageError("--out DIR goes with --shots MANIFEST");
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

bool isVideoPath(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".ogv") == 0;
}

bool isRoadmapStage(const std::string& stage) {
  return roadmapStageFromName(stage).has_value();
}

bool isPlanStage(const std::string& stage) {
  return planStageFromName(stage).has_value();
}

}  // namespace vtp::studio
