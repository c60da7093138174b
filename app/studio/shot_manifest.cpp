#include "shot_manifest.h"

#include <charconv>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "studio_options.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"
#include "vtp/support/json_checks.h"
#include "vtp/support/json_error_text.h"

namespace vtp::studio {
namespace {

using nlohmann::json;

bool goodName(const std::string& n) {
  if (n.empty() || n.size() > 120 || n[0] == '.') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

}  // namespace

void parseCompare(const std::string& s, const std::string& what, std::optional<Strategy>& strategy,
                  std::optional<double>& alpha) {
  const auto colon = s.find(':');
  const std::string st = s.substr(0, colon);
  if (!st.empty()) {
    strategy = strategyFromName(st);
    if (!strategy)
      throw UsageError(what + ": unknown strategy \"" + st +
                       "\" (thesis, regions13, hull, sphere, segment)");
  }
  if (colon != std::string::npos) {
    const std::string al = s.substr(colon + 1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(al.data(), al.data() + al.size(), v);
    if (ec != std::errc() || end != al.data() + al.size() || !(v >= 0.0) || v > 1e6)
      throw UsageError(what + ": alpha must be a number from 0 to 1e6, got \"" + al + "\"");
    alpha = v;
  }
  if (!strategy && !alpha) throw UsageError(what + ": expected STRATEGY:ALPHA, STRATEGY or :ALPHA");
}

std::vector<Shot> readShotManifest(const std::string& path) {
  const std::string text = readInputFile(path, "shot manifest", kMaxJsonBytes);
  auto fail = [&](const std::string& where, const std::string& what) {
    throw InputError(path + ": " + where + (where.empty() ? "" : ": ") + what);
  };
  json root;
  if (const auto u = jsonNumberOutOfRange(text)) fail("", *u);
  if (const auto d = jsonNestedTooDeep(text)) fail("", *d);
  // A key twice (the last won in silence: "stage" spheres then camera rendered the camera),
  // a NUL byte (the rest was dropped): the eighth hostile campaign.
  if (const auto o = jsonReadsOtherwise(text)) fail("", *o);
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    fail("", "malformed JSON: " + jsonErrorText(e.what()));
  }
  if (!root.is_object() || !root.contains("shots") || !root["shots"].is_array())
    fail("", "expected an object with an array \"shots\"");
  for (const auto& item : root.items())
    if (item.key() != "shots")
      fail("", "field \"" + item.key() + "\": unknown (a manifest holds \"shots\" only)");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::vector<Shot> shots;
  std::set<std::string> names;
  for (std::size_t i = 0; i < root["shots"].size(); ++i) {
    const json& j = root["shots"][i];
    std::string where = "shot #" + std::to_string(i + 1);
    if (!j.is_object()) fail(where, "expected an object");
    Shot s;
    auto str = [&](const char* key) -> std::string {
      const json& v = j[key];
      if (!v.is_string()) fail(where, std::string("field \"") + key + "\": expected a string");
      return v.get<std::string>();
    };
    auto integer = [&](const json& v, const std::string& field, int lo, int hi) {
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        fail(where, "field \"" + field + "\": expected an integer from " + std::to_string(lo) +
                        " to " + std::to_string(hi));
      return v.get<int>();
    };
    auto vec3 = [&](const json& v, const std::string& field) {
      if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
          !v[2].is_number())
        fail(where, "field \"" + field + "\": expected an array of 3 numbers");
      const Vec3 p{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
      for (double c : {p.x, p.y, p.z})
        if (!std::isfinite(c) || std::abs(c) > 1e9)
          fail(where, "field \"" + field + "\": coordinates must be finite, within 1e9");
      return p;
    };
    if (!j.contains("name")) fail(where, "field \"name\": missing");
    s.name = str("name");
    if (!goodName(s.name))
      fail(where,
           "field \"name\": \"" + s.name +
               "\" is not a file stem (letters, digits, '_', '-', '.'; not starting with '.')");
    // NAME.diff.png is the difference picture of shot NAME (vtp compare-dir writes and
    // clears it): a shot of that name was never compared, then deleted as a stale diff.
    if (s.name.size() >= 5 && s.name.compare(s.name.size() - 5, 5, ".diff") == 0)
      fail(where, "field \"name\": \"" + s.name +
                      "\" ends in \".diff\", the name of another shot's difference picture");
    where = "shot \"" + s.name + "\"";
    if (!names.insert(s.name).second) fail(where, "a second shot of this name");
    if (!j.contains("scenario")) fail(where, "field \"scenario\": missing");
    const std::filesystem::path sc = str("scenario");
    s.scenario = (sc.is_absolute() ? sc : base / sc).lexically_normal().string();
    for (const auto& [key, v] : j.items()) {
      if (key == "name" || key == "scenario") continue;
      if (key == "stage") {
        s.stage = str("stage");
        if (s.stage != "predicate" && !isRoadmapStage(s.stage) && !isPlanStage(s.stage))
          fail(where, "field \"stage\": unknown stage \"" + s.stage +
                          "\" (predicate, scene, spheres, portals, graph, visibility, search, "
                          "obstacles, cones, smoothing, camera)");
      } else if (key == "step") {
        s.step = integer(v, "step", 0, 100000000);
      } else if (key == "size") {
        if (!v.is_array() || v.size() != 2) fail(where, "field \"size\": expected [width, height]");
        s.width = integer(v[0], "size[0]", 16, 8192);
        s.height = integer(v[1], "size[1]", 16, 8192);
      } else if (key == "case") {
        s.caseId = str("case");
      } else if (key == "compare") {
        try {
          parseCompare(str("compare"), "field \"compare\"", s.compareStrategy, s.compareAlpha);
          s.compare = true;
        } catch (const UsageError& e) {
          fail(where, e.what());
        }
      } else if (key == "bound") {
        if (!v.is_number() || !(v.get<double>() >= 0.0) || v.get<double>() > 100.0)
          fail(where, "field \"bound\": expected a per cent from 0 to 100");
        s.bound = v.get<double>();
      } else if (key == "camera") {
        if (!v.is_object() || !v.contains("position") || !v.contains("focal_point"))
          fail(where, "field \"camera\": expected {\"position\", \"focal_point\", \"up\"}");
        ScenarioView view;
        view.position = vec3(v["position"], "camera.position");
        view.focalPoint = vec3(v["focal_point"], "camera.focal_point");
        if (v.contains("up")) view.up = vec3(v["up"], "camera.up");
        // A camera with no direction to look has no picture (VTK draws an empty view).
        const Vec3 look = view.focalPoint - view.position;
        if (!(length(look) > 0.0))
          fail(where, "field \"camera.focal_point\": the same point as the position");
        if (!(length(view.up) > 0.0)) fail(where, "field \"camera.up\": zero vector");
        for (const auto& [ck, cv] : v.items())
          if (ck != "position" && ck != "focal_point" && ck != "up")
            fail(where, "field \"camera." + ck + "\": unknown (position, focal_point, up)");
        s.camera = view;
      } else if (key == "description") {
        s.description = str("description");
      } else {
        fail(where, "field \"" + key +
                        "\": unknown (name, scenario, stage, step, size, case, compare, bound, "
                        "camera, description)");
      }
    }
    if (s.compare && !isPlanStage(s.stage))
      fail(where, "\"compare\" needs a plan stage (search, obstacles, cones, smoothing, camera)");
    if (s.camera && s.stage == "predicate")
      fail(where,
           "\"camera\" is for the roadmap and plan stages (the predicate stage frames "
           "its case)");
    shots.push_back(std::move(s));
  }
  if (shots.empty()) fail("", "the manifest has no shots");
  return shots;
}

}  // namespace vtp::studio
