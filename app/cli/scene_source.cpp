#include "scene_source.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vtp/io/predicate_json.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/scene/up_axis_check.h"
#include "vtp/support/file_paths.h"

namespace vtp::cli {
namespace {

bool isProceduralName(const std::string& name) {
  const std::vector<std::string> names = proceduralSceneNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

SceneSource procedural(const std::string& name, std::uint64_t seed) {
  SceneSource s;
  s.mesh = makeProceduralScene(name, seed);  // throws SceneError listing the names
  s.description = "procedural \"" + name + "\" seed " + std::to_string(seed);
  return s;
}

}  // namespace

SceneSource resolveScene(const std::string& arg) {
  // gen:NAME[:SEED]
  if (arg.rfind("gen:", 0) == 0) {
    const std::string rest = arg.substr(4);
    const std::size_t colon = rest.find(':');
    std::uint64_t seed = 1;
    if (colon != std::string::npos) {
      const std::string seedText = rest.substr(colon + 1);
      // Digits only: std::stoull would take "-1" as 18446744073709551615.
      bool digits = !seedText.empty() && seedText.size() <= 20;
      for (const char c : seedText)
        digits = digits && c >= '0' && c <= '9';
      // No leading zero, as for --seed (which CLI11 would read as octal): "010" was read as
      // 10 here and refused there (the eighth hostile campaign).
      if (!digits || (seedText.size() == 20 && seedText > "18446744073709551615") ||
          (seedText.size() > 1 && seedText[0] == '0'))
        throw InputError("\"" + arg.substr(0, 60) +
                         "\": the seed after the second ':' must be a whole number from 0 to "
                         "18446744073709551615, written without a leading zero");
      seed = std::stoull(seedText);
    }
    return procedural(rest.substr(0, colon), seed);
  }
  std::error_code ec;
  if (!std::filesystem::exists(arg, ec)) {
    if (isProceduralName(arg)) return procedural(arg, 1);
    // Not "no such file" when the path cannot be looked up at all (a name over 255 bytes,
    // a path over 4095, a folder it may not enter): the check names the reason.
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      requireInputFile(arg, "scene");
    std::string names;
    for (const std::string& n : proceduralSceneNames())
      names += (names.empty() ? "" : ", ") + n;
    throw InputError(quotedPath(arg) + ": no such file, and not a procedural scene (" + names +
                     "; or gen:NAME[:SEED])");
  }
  SceneSource s;
  LoadReport report;
  const std::string ext = std::filesystem::path(arg).extension().string();
  if (ext == ".json" || ext == ".JSON") {
    const Scenario scenario = readScenario(arg);
    s.mesh = loadScenarioScene(scenario, &report);
    s.domain = scenario.domain;
    s.build = scenario.roadmap.build;
    s.cameraRadius = scenario.cameraRadius;
    s.description =
        "scenario \"" + arg + "\" (" + std::to_string(s.mesh.triangles.size()) + " triangles)";
    s.files = {arg, scenario.scene.resolvedFile};
    s.files.insert(s.files.end(), report.filesRead.begin(), report.filesRead.end());
    return s;
  }
  s.mesh = loadScene(arg, {}, &report);
  // What the reader dropped, said (a coincident copy or a zero-area triangle changes what a
  // user counts in the file).
  std::string dropped;
  if (report.duplicateDropped > 0)
    dropped += ", " + std::to_string(report.duplicateDropped) + " duplicate dropped";
  if (report.degenerateDropped > 0)
    dropped += ", " + std::to_string(report.degenerateDropped) + " degenerate dropped";
  s.description =
      "file \"" + arg + "\" (" + std::to_string(report.triangles) + " triangles" + dropped + ")";
  s.note = upAxisNote(report.bounds, arg);
  s.files = {arg};  // and what the mesh refers to (a glTF's buffers, an OBJ's mtllib)
  s.files.insert(s.files.end(), report.filesRead.begin(), report.filesRead.end());
  return s;
}

std::string upAxisNote(const Aabb& bounds, const std::string& file) {
  const std::optional<SidewaysPlan> plan = sidewaysFloorPlan(bounds);
  if (!plan) return {};
  const char* axis = axisName(plan->axis);
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
  const nlohmann::json shown = ec ? file : absolute.string();  // quoted and escaped by dump()
  std::ostringstream m;
  m.precision(3);
  m << "the scene is " << plan->height
    << " tall along its up axis (y, as the file says or assimp assumes) and " << plan->thin
    << " along " << axis << ": a floor plan standing on its side? If " << axis
    << " is its up axis, build from a scenario with \"scene\": {\"file\": " << shown.dump()
    << ", \"up\": \"" << axis << "\"}";
  return m.str();
}

}  // namespace vtp::cli
