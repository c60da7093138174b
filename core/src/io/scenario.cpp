#include "vtp/io/scenario.h"

#include "../support/json_message.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"
#include "vtp/support/utf8.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vtp/scene/procedural.h"

namespace vtp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Reads fields, naming the scenario and the dotted field path in every error.
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError("scenario \"" + name_ + "\": field \"" + field + "\": " + what);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // Refuses members not in `known` (typos would otherwise pass silently).
  void onlyKnown(const json& obj, const std::string& path,
                 std::initializer_list<const char*> known) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const bool comment = it.key() == "comment";
      if (comment && !it->is_string()) fail(join(path, it.key()), "expected a string");
      if (!comment && !detail::isKnownKey(it.key(), known))
        fail(join(path, it.key()), detail::unknownFieldMessage(known));
    }
  }

  const json& member(const json& obj, const std::string& key, const std::string& path) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing");
    return *it;
  }

  void object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "not a finite number");
    if (v != 0.0 && std::abs(v) < kMinNormalNumber)
      fail(path, "a subnormal number (magnitude below 2.2e-308); write 0");
    if (std::abs(v) > kMaxCoordinate) fail(path, "beyond the limit of 1e9 (README, \"Limits\")");
    return v;
  }

  double nonNegative(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (v < 0.0) fail(path, "expected a non-negative number");
    return v;
  }

  double positive(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (!(v > 0.0)) fail(path, "expected a positive number");
    return v;
  }

  std::uint64_t unsignedInt(const json& j, const std::string& path) const {
    if (!j.is_number_integer() ||
        (j.is_number_integer() && !j.is_number_unsigned() && j.get<std::int64_t>() < 0)) {
      fail(path, "expected a non-negative integer");
    }
    return j.get<std::uint64_t>();
  }

  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
  }

  Vec3 vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }

 private:
  std::string name_;
};

std::string resolve(const std::string& file, const std::string& baseDir) {
  const fs::path p(file);
  if (p.is_absolute() || baseDir.empty()) return p.lexically_normal().string();
  return (fs::path(baseDir) / p).lexically_normal().string();
}

json toJson(const Vec3& v) {
  return json::array({v.x, v.y, v.z});
}

ScenarioScene readScene(const Reader& r, const json& j, const std::string& baseDir) {
  const std::string path = "scene";
  r.object(j, path);
  ScenarioScene s;
  const bool gen = j.contains("generator"), file = j.contains("file");
  if (gen == file) r.fail(path, "expected exactly one of \"generator\" or \"file\"");
  if (gen) {
    r.onlyKnown(j, path, {"generator", "seed"});
    s.generator = r.string(j["generator"], "scene.generator");
    const auto names = proceduralSceneNames();
    if (std::find(names.begin(), names.end(), s.generator) == names.end()) {
      std::string list;
      for (const auto& n : names)
        list += (list.empty() ? "" : ", ") + n;
      r.fail("scene.generator", "unknown generator \"" + s.generator + "\" (known: " + list + ")");
    }
    if (j.contains("seed")) s.seed = r.unsignedInt(j["seed"], "scene.seed");
  } else {
    r.onlyKnown(j, path, {"file", "scale", "up"});
    s.file = r.string(j["file"], "scene.file");
    if (s.file.empty()) r.fail("scene.file", "empty path");
    s.resolvedFile = resolve(s.file, baseDir);
    if (j.contains("scale")) s.load.scale = r.positive(j["scale"], "scene.scale");
    if (j.contains("up")) {
      const std::string up = r.string(j["up"], "scene.up");
      if (up == "x")
        s.load.up = UpAxis::X;
      else if (up == "y")
        s.load.up = UpAxis::Y;
      else if (up == "z")
        s.load.up = UpAxis::Z;
      else
        r.fail("scene.up", "expected \"x\", \"y\" or \"z\"");
    }
  }
  return s;
}

ScenarioRoadmap readRoadmap(const Reader& r, const json& j, const std::string& baseDir) {
  r.object(j, "roadmap");
  r.onlyKnown(j, "roadmap", {"file", "build"});
  ScenarioRoadmap m;
  if (j.contains("file") == j.contains("build")) {
    r.fail("roadmap", "expected exactly one of \"file\" or \"build\"");
  }
  if (j.contains("file")) {
    m.file = r.string(j["file"], "roadmap.file");
    if (m.file.empty()) r.fail("roadmap.file", "empty path");
    m.resolvedFile = resolve(m.file, baseDir);
    return m;
  }
  const json& b = j["build"];
  r.object(b, "roadmap.build");
  r.onlyKnown(b, "roadmap.build", {"r_min", "r_max", "coverage", "seed", "visibility_rays"});
  ScenarioBuild p;
  if (b.contains("r_min")) p.rMin = r.positive(b["r_min"], "roadmap.build.r_min");
  if (b.contains("r_max")) p.rMax = r.positive(b["r_max"], "roadmap.build.r_max");
  if (p.rMin && p.rMax && *p.rMax < *p.rMin) r.fail("roadmap.build.r_max", "smaller than r_min");
  if (b.contains("coverage")) {
    p.coverage = r.positive(b["coverage"], "roadmap.build.coverage");
    if (p.coverage >= 1.0)
      r.fail("roadmap.build.coverage",
             "expected a number in (0, 1) (a sampled estimate never "
             "reaches 1)");
  }
  if (b.contains("seed")) p.seed = r.unsignedInt(b["seed"], "roadmap.build.seed");
  if (b.contains("visibility_rays")) {
    const std::uint64_t k = r.unsignedInt(b["visibility_rays"], "roadmap.build.visibility_rays");
    if (k < 1 || k > 65536) r.fail("roadmap.build.visibility_rays", "expected 1 to 65536");
    p.visibilityRays = static_cast<int>(k);
  }
  m.build = p;
  return m;
}

ScenarioObstacle readObstacle(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.onlyKnown(j, path, {"center", "radius", "velocity", "keyframes"});
  ScenarioObstacle o;
  o.center = r.vec3(r.member(j, "center", path), path + ".center");
  o.radius = r.nonNegative(r.member(j, "radius", path), path + ".radius");
  if (j.contains("velocity") && j.contains("keyframes"))
    r.fail(path, "has both \"velocity\" and \"keyframes\": give one motion");
  if (j.contains("velocity")) o.velocity = r.vec3(j["velocity"], path + ".velocity");
  if (j.contains("keyframes")) {
    const json& k = j["keyframes"];
    if (!k.is_array() || k.empty()) r.fail(path + ".keyframes", "expected a non-empty array");
    for (std::size_t i = 0; i < k.size(); ++i) {
      const std::string kp = path + ".keyframes[" + std::to_string(i) + "]";
      r.object(k[i], kp);
      r.onlyKnown(k[i], kp, {"t", "center"});
      Keyframe f;
      f.t = r.number(r.member(k[i], "t", kp), kp + ".t");
      f.center = r.vec3(r.member(k[i], "center", kp), kp + ".center");
      if (!o.keyframes.empty() && !(f.t > o.keyframes.back().t)) {
        r.fail(kp + ".t", "keyframe times must increase strictly");
      }
      o.keyframes.push_back(f);
    }
  }
  return o;
}

}  // namespace

Vec3 ScenarioObstacle::centerAt(double t) const {
  return Obstacle{Ball{center, radius}, velocity, keyframes}.at(t).center;  // one motion model
}

Scenario parseScenario(const std::string& text, const std::string& baseDir,
                       const std::string& name) {
  const Reader r(name);
  json root;
  if (const auto u = jsonNumberOutOfRange(text))
    throw InputError("scenario \"" + name + "\": " + *u);
  if (const auto d = jsonNestedTooDeep(text))
    throw InputError("scenario \"" + name + "\": malformed JSON: " + *d);
  std::string duplicate;
  try {
    root = detail::parseJsonOnce(text, duplicate);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e309
    throw InputError("scenario \"" + name + "\": malformed JSON: " + detail::jsonMessage(e));
  }
  if (!duplicate.empty())
    throw InputError("scenario \"" + name + "\": " + duplicate + " (which one is meant?)");
  if (!root.is_object()) throw InputError("scenario \"" + name + "\": expected a JSON object");
  // A predicate case file given where a scenario is meant said 'field "cases": unknown
  // field' (the fifth campaign): say what the file is.
  if (root.contains("cases") && !root.contains("scene"))
    throw InputError("scenario \"" + name +
                     "\": this is a predicate case file (it has \"cases\"), not a scenario; "
                     "open it in the Predicate Lab (stage predicate) or with vtp predicate");
  r.onlyKnown(root, "",
              {"description", "expect", "scene", "roadmap", "domain", "camera_radius", "focus",
               "start", "goal", "alpha", "strategy", "obstacles", "view", "bookmarks"});
  Scenario s;
  if (root.contains("description")) s.description = r.string(root["description"], "description");
  if (root.contains("expect")) {
    const json& e = root["expect"];
    r.object(e, "expect");
    for (const auto& [key, v] : e.items()) {
      const std::string field = "expect." + key;
      bool good = !key.empty();
      for (char c : key)
        good = good && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.');
      if (!good) r.fail(field, "expected a dotted field name of vtp plan's JSON output");
      ScenarioClaim c;
      c.field = key;
      if (v.is_string()) {
        c.isText = true;
        c.text = v.get<std::string>();
      } else if (v.is_boolean()) {
        c.isBool = true;
        c.number = v.get<bool>() ? 1.0 : 0.0;
      } else if (v.is_number()) {
        c.number = r.number(v, field);
      } else if (v.is_object() && v.size() == 1 &&
                 (v.contains("at_least") || v.contains("at_most"))) {
        c.kind =
            v.contains("at_least") ? ScenarioClaim::Kind::AtLeast : ScenarioClaim::Kind::AtMost;
        c.number = r.number(v.begin().value(), field + "." + v.begin().key());
      } else {
        r.fail(field,
               "expected a string, a number, true/false, {\"at_least\": x} or {\"at_most\": x}");
      }
      s.expect.push_back(std::move(c));
    }
  }
  s.scene = readScene(r, r.member(root, "scene", ""), baseDir);
  if (root.contains("roadmap")) {
    s.roadmap = readRoadmap(r, root["roadmap"], baseDir);
  } else {
    s.roadmap.build = ScenarioBuild{};
  }
  if (root.contains("domain")) {
    const json& d = root["domain"];
    r.object(d, "domain");
    r.onlyKnown(d, "domain", {"lo", "hi"});
    Aabb box;
    box.lo = r.vec3(r.member(d, "lo", "domain"), "domain.lo");
    box.hi = r.vec3(r.member(d, "hi", "domain"), "domain.hi");
    if (!(box.lo.x < box.hi.x && box.lo.y < box.hi.y && box.lo.z < box.hi.z)) {
      r.fail("domain", "expected lo < hi in every coordinate");
    }
    s.domain = box;
  }
  s.cameraRadius = r.nonNegative(r.member(root, "camera_radius", ""), "camera_radius");
  s.focus = r.vec3(r.member(root, "focus", ""), "focus");
  s.start = r.vec3(r.member(root, "start", ""), "start");
  s.goal = r.vec3(r.member(root, "goal", ""), "goal");
  // (Alpha's own limit first: 1.5e9 was told "beyond the limit of 1e9", the coordinates'.)
  if (root.contains("alpha") && root["alpha"].is_number() &&
      root["alpha"].get<double>() > kMaxAlpha)
    r.fail("alpha", "above the limit of 1e6 (README, \"Limits\")");
  if (root.contains("alpha")) s.alpha = r.nonNegative(root["alpha"], "alpha");
  if (root.contains("strategy")) {
    const std::string st = r.string(root["strategy"], "strategy");
    const auto parsed = strategyFromName(st);
    if (!parsed) {
      std::string list;
      for (const Strategy k : kAllStrategies)
        list += (list.empty() ? "" : ", ") + std::string(vtp::name(k));
      r.fail("strategy", "unknown strategy \"" + st + "\" (known: " + list + ")");
    }
    s.strategy = *parsed;
  }
  if (root.contains("obstacles")) {
    const json& obs = root["obstacles"];
    if (!obs.is_array()) r.fail("obstacles", "expected an array");
    for (std::size_t i = 0; i < obs.size(); ++i) {
      s.obstacles.push_back(readObstacle(r, obs[i], "obstacles[" + std::to_string(i) + "]"));
    }
  }
  if (root.contains("view")) {
    const json& v = root["view"];
    r.object(v, "view");
    r.onlyKnown(v, "view", {"position", "focal_point", "up"});
    ScenarioView view;
    view.position = r.vec3(r.member(v, "position", "view"), "view.position");
    view.focalPoint = r.vec3(r.member(v, "focal_point", "view"), "view.focal_point");
    if (v.contains("up")) view.up = r.vec3(v["up"], "view.up");
    if (!(length(view.up) > 0.0)) r.fail("view.up", "zero vector");
    const Vec3 look = view.focalPoint - view.position;
    if (!(length(look) > 0.0))
      r.fail("view.focal_point", "the same point as the position: no direction to look");
    s.view = view;
  }
  if (root.contains("bookmarks")) {
    const json& list = root["bookmarks"];
    if (!list.is_array()) r.fail("bookmarks", "expected an array");
    if (list.size() > kMaxBookmarks)
      r.fail("bookmarks", "at most " + std::to_string(kMaxBookmarks) + " bookmarks");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = "bookmarks[" + std::to_string(i) + "]";
      const json& b = list[i];
      r.object(b, path);
      r.onlyKnown(b, path, {"name", "position", "focal_point", "up"});
      ScenarioBookmark mark;
      const json& label = r.member(b, "name", path);
      if (!label.is_string()) r.fail(path + ".name", "expected a string");
      mark.name = label.get<std::string>();
      if (mark.name.empty() || utf8Characters(mark.name) > 80)
        r.fail(path + ".name", "expected 1 to 80 characters");
      for (const ScenarioBookmark& other : s.bookmarks)
        if (other.name == mark.name) r.fail(path + ".name", "\"" + mark.name + "\" is there twice");
      mark.view.position = r.vec3(r.member(b, "position", path), path + ".position");
      mark.view.focalPoint = r.vec3(r.member(b, "focal_point", path), path + ".focal_point");
      if (b.contains("up")) mark.view.up = r.vec3(b["up"], path + ".up");
      if (!(length(mark.view.up) > 0.0)) r.fail(path + ".up", "zero vector");
      if (!(distance(mark.view.position, mark.view.focalPoint) > 0.0))
        r.fail(path + ".focal_point", "the same point as the position: no direction to look");
      s.bookmarks.push_back(std::move(mark));
    }
  }
  return s;
}

Scenario readScenario(const std::string& path) {
  const std::string text = readInputFile(path, "scenario", kMaxJsonBytes);
  const fs::path p(path);
  return parseScenario(text, p.has_parent_path() ? p.parent_path().string() : "", path);
}

std::string toJson(const Scenario& s) {
  json root;
  if (!s.scene.generator.empty()) {
    root["scene"] = {{"generator", s.scene.generator}, {"seed", s.scene.seed}};
  } else {
    json sc = {{"file", s.scene.file}};
    if (s.scene.load.scale != 1.0) sc["scale"] = s.scene.load.scale;
    if (s.scene.load.up) sc["up"] = axisName(*s.scene.load.up);
    root["scene"] = sc;
  }
  if (s.roadmap.build) {
    const ScenarioBuild& b = *s.roadmap.build;
    json build = json::object();
    if (b.rMin) build["r_min"] = *b.rMin;
    if (b.rMax) build["r_max"] = *b.rMax;
    build["coverage"] = b.coverage;
    build["seed"] = b.seed;
    build["visibility_rays"] = b.visibilityRays;
    root["roadmap"] = {{"build", build}};
  } else {
    root["roadmap"] = {{"file", s.roadmap.file}};
  }
  if (s.domain) root["domain"] = {{"lo", toJson(s.domain->lo)}, {"hi", toJson(s.domain->hi)}};
  if (!s.description.empty()) root["description"] = s.description;
  if (!s.expect.empty()) {
    json e = json::object();
    for (const ScenarioClaim& c : s.expect) {
      if (c.isText)
        e[c.field] = c.text;
      else if (c.isBool)
        e[c.field] = c.number != 0.0;
      else if (c.kind == ScenarioClaim::Kind::AtLeast)
        e[c.field] = {{"at_least", c.number}};
      else if (c.kind == ScenarioClaim::Kind::AtMost)
        e[c.field] = {{"at_most", c.number}};
      else
        e[c.field] = c.number;
    }
    root["expect"] = e;
  }
  root["camera_radius"] = s.cameraRadius;
  root["focus"] = toJson(s.focus);
  root["start"] = toJson(s.start);
  root["goal"] = toJson(s.goal);
  root["alpha"] = s.alpha;
  root["strategy"] = std::string(name(s.strategy));
  root["obstacles"] = json::array();
  for (const ScenarioObstacle& o : s.obstacles) {
    json j = {{"center", toJson(o.center)}, {"radius", o.radius}};
    if (o.velocity != Vec3{}) j["velocity"] = toJson(o.velocity);
    if (!o.keyframes.empty()) {
      j["keyframes"] = json::array();
      for (const Keyframe& k : o.keyframes)
        j["keyframes"].push_back({{"t", k.t}, {"center", toJson(k.center)}});
    }
    root["obstacles"].push_back(std::move(j));
  }
  if (s.view) {
    root["view"] = {{"position", toJson(s.view->position)},
                    {"focal_point", toJson(s.view->focalPoint)},
                    {"up", toJson(s.view->up)}};
  }
  if (!s.bookmarks.empty()) {
    root["bookmarks"] = json::array();
    for (const ScenarioBookmark& b : s.bookmarks)
      root["bookmarks"].push_back({{"name", b.name},
                                   {"position", toJson(b.view.position)},
                                   {"focal_point", toJson(b.view.focalPoint)},
                                   {"up", toJson(b.view.up)}});
  }
  return root.dump(2) + "\n";
}

void writeScenario(const std::string& path, const Scenario& scenario) {
  Scenario out = scenario;
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  auto rebase = [&](std::string& file, const std::string& resolved) {
    if (file.empty() || fs::path(file).is_absolute()) return;
    const fs::path target = fs::absolute(resolved.empty() ? fs::path(file) : fs::path(resolved));
    const fs::path rel = target.lexically_normal().lexically_relative(dir);
    file = rel.empty() ? target.string() : rel.string();
  };
  rebase(out.scene.file, out.scene.resolvedFile);
  rebase(out.roadmap.file, out.roadmap.resolvedFile);
  writeFileAtomically(path, toJson(out));
}

TriangleMesh loadScenarioScene(const Scenario& s, LoadReport* report) {
  if (!s.scene.generator.empty()) {
    TriangleMesh mesh = makeProceduralScene(s.scene.generator, s.scene.seed);
    if (report != nullptr) {
      *report = {};
      report->triangles = mesh.triangles.size();
      report->meshes = 1;
      report->bounds = mesh.bounds();
    }
    return mesh;
  }
  return loadScene(s.scene.resolvedFile.empty() ? s.scene.file : s.scene.resolvedFile, s.scene.load,
                   report);
}

}  // namespace vtp
