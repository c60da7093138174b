#include "vtp/io/predicate_json.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../support/json_message.h"
#include "vtp/support/input_limits.h"

namespace vtp {

using nlohmann::json;

namespace {

// Reads fields of one case, naming the case and the dotted field path in every error.
class CaseReader {
 public:
  explicit CaseReader(std::string caseName) : caseName_(std::move(caseName)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError("case " + caseName_ + ": field \"" + field + "\": " + what);
  }

  // A field the reader does not know is refused, with the known ones: a typo "parnet"
  // took the sphere strategy's parent ball away in silence (the eighth hostile campaign).
  void onlyKnown(const json& obj, const std::string& path,
                 std::initializer_list<const char*> known) const {
    if (!obj.is_object()) fail(path, "expected an object");
    for (const auto& item : obj.items())
      if (!detail::isKnownKey(item.key(), known))
        fail(path.empty() ? item.key() : path + "." + item.key(),
             detail::unknownFieldMessage(known));
  }

  const json& member(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing");
    return *it;
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "not a finite number");
    if (v != 0.0 && std::abs(v) < kMinNormalNumber)
      fail(path, "a subnormal number (magnitude below 2.2e-308); write 0");
    return v;
  }

  // A coordinate or a radius: within the documented limit.
  double coordinate(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (std::abs(v) > kMaxCoordinate) fail(path, "beyond the limit of 1e9 (README, \"Limits\")");
    return v;
  }

  Vec3 vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
    return {coordinate(j[0], path + "[0]"), coordinate(j[1], path + "[1]"),
            coordinate(j[2], path + "[2]")};
  }

  // A direction: any finite magnitude (scaled before normalising).
  Vec3 direction(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }

  double radius(const json& obj, const std::string& path) const {
    const double r = coordinate(member(obj, "radius", path), path + ".radius");
    if (r < 0.0) fail(path + ".radius", "expected a non-negative number");
    return r;
  }

  Disk disk(const json& obj, const std::string& path) const {
    Disk d;
    d.center = vec3(member(obj, "center", path), path + ".center");
    const Vec3 n = direction(member(obj, "normal", path), path + ".normal");
    const double big = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (!(big > 0.0)) fail(path + ".normal", "zero vector");
    // |n|² of a tiny or huge n under- or overflows: then scale by the largest component.
    const double l = length(n);
    d.normal = l > 1e-150 && l < 1e150 ? normalized(n) : normalized(n / big);
    d.radius = radius(obj, path);
    onlyKnown(obj, path, {"center", "normal", "radius"});  // (a missing one named first)
    return d;
  }

  Ball ball(const json& obj, const std::string& path) const {
    const Ball b{vec3(member(obj, "center", path), path + ".center"), radius(obj, path)};
    onlyKnown(obj, path, {"center", "radius"});
    return b;
  }

  Vec3 point(const json& obj, const std::string& path) const {
    const Vec3 p = vec3(member(obj, "point", path), path + ".point");
    onlyKnown(obj, path, {"point"});
    return p;
  }

  // "expect": the claims of an example (vtp/geometry/case_claims.h).
  CaseClaims claims(const json& obj) const {
    if (!obj.is_object()) fail("expect", "expected an object of claims");
    CaseClaims c;
    auto boolean = [&](const json& v, const std::string& key) {
      if (!v.is_boolean()) fail("expect." + key, "expected true or false");
      return v.get<bool>();
    };
    auto integer = [&](const json& v, const std::string& key, int lo, int hi) {
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        fail("expect." + key,
             "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
      return v.get<int>();
    };
    for (const auto& [key, v] : obj.items()) {
      if (key == "overlapping")
        c.overlapping = boolean(v, key);
      else if (key == "point_region")
        c.pointRegion = integer(v, key, 0, 4);
      else if (key == "thesis")
        c.thesis = boolean(v, key);
      else if (key == "thesis_step")
        c.thesisStep = integer(v, key, 1, 8);
      else if (key == "thesis_region")
        c.thesisRegion = integer(v, key, 0, 4);
      else if (key == "regions13")
        c.regions13 = boolean(v, key);
      else if (key == "hull")
        c.hull = boolean(v, key);
      else if (key == "segment")
        c.segment = boolean(v, key);
      else if (key == "sphere")
        c.sphere = boolean(v, key);
      else if (key == "covered") {
        const double f = number(v, "expect.covered");
        if (f < 0.0 || f > 1.0) fail("expect.covered", "expected a fraction from 0 to 1");
        c.covered = f;
      } else {
        fail("expect." + key,
             "unknown claim (overlapping, point_region, thesis, thesis_step, thesis_region, "
             "regions13, hull, segment, sphere, covered)");
      }
    }
    return c;
  }

 private:
  std::string caseName_;
};

json toJson(const Vec3& v) {
  return json::array({v.x, v.y, v.z});
}
json toJson(const Ball& b) {
  return {{"center", toJson(b.center)}, {"radius", b.radius}};
}
json toJson(const Disk& d) {
  return {{"center", toJson(d.center)}, {"normal", toJson(d.normal)}, {"radius", d.radius}};
}
json pointJson(const Vec3& p) {
  return {{"point", toJson(p)}};
}
json claimsJson(const CaseClaims& c) {
  json j = json::object();
  auto put = [&](const char* key, const auto& v) {
    if (v) j[key] = *v;
  };
  put("overlapping", c.overlapping);
  put("point_region", c.pointRegion);
  put("thesis", c.thesis);
  put("thesis_step", c.thesisStep);
  put("thesis_region", c.thesisRegion);
  put("regions13", c.regions13);
  put("hull", c.hull);
  put("segment", c.segment);
  put("sphere", c.sphere);
  put("covered", c.covered);
  return j;
}

}  // namespace

std::vector<PredicateCase> parsePredicateCases(const std::string& text) {
  json root;
  if (const auto u = jsonNumberOutOfRange(text)) throw InputError(*u);
  if (const auto d = jsonNestedTooDeep(text)) throw InputError("malformed JSON: " + *d);
  std::string duplicate;
  try {
    root = detail::parseJsonOnce(text, duplicate);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e309
    throw InputError("malformed JSON: " + detail::jsonMessage(e));
  }
  if (!duplicate.empty()) throw InputError(duplicate + " (which one is meant?)");
  if (!root.is_object() || !root.contains("cases") || !root["cases"].is_array()) {
    // A scenario given where cases are meant (vtp-studio SCENARIO --stage predicate): say
    // what the file is, as a scenario's reader does of a case file.
    if (root.is_object() && root.contains("scene") && !root.contains("cases"))
      throw InputError(
          "this is a scenario (it has \"scene\"), not a file of predicate cases (as in "
          "datasets/predicate/); a scenario is for vtp plan, vtp build and the roadmap and "
          "plan stages");
    throw InputError("expected an object with an array \"cases\"");
  }
  for (const auto& item : root.items())
    if (item.key() != "cases")
      throw InputError("field \"" + item.key() + "\": unknown (a case file holds \"cases\" only)");
  std::vector<PredicateCase> out;
  std::set<std::string> ids;
  int index = 0;
  for (const json& j : root["cases"]) {
    PredicateCase c;
    c.id = j.is_object() && j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>()
                                                                    : std::to_string(index);
    const CaseReader r("\"" + c.id + "\" (#" + std::to_string(index) + ")");
    // An id names a case (the Lab's list, --case, a screenshot's shot): a number or null
    // was replaced by the index in silence, and two cases could share one.
    if (j.is_object() && j.contains("id") && !j["id"].is_string())
      r.fail("id", "expected a string");
    if (!ids.insert(c.id).second)
      r.fail("id", "another case before it has the id \"" + c.id + "\" (ids name one case each)");
    const json& kindJson = r.member(j, "kind", "");
    if (!kindJson.is_string()) r.fail("kind", "expected a string");
    const auto kind = caseKindFromName(kindJson.get<std::string>());
    if (!kind) {
      r.fail("kind", "unknown kind \"" + kindJson.get<std::string>() +
                         "\" (point-point, point-circle, circle-circle, segment-frustum)");
    }
    c.kind = *kind;
    if (c.kind == CaseKind::SegmentFrustum)
      r.onlyKnown(j, "", {"id", "kind", "description", "expect", "a", "b", "focus", "balls"});
    else
      r.onlyKnown(j, "",
                  {"id", "kind", "description", "expect", "a", "b", "ball", "parent", "focus"});
    if (j.contains("description")) {
      if (!j["description"].is_string()) r.fail("description", "expected a string");
      c.description = j["description"].get<std::string>();
    }
    if (j.contains("expect")) c.expect = r.claims(j["expect"]);
    const json& a = r.member(j, "a", "");
    const json& b = r.member(j, "b", "");
    switch (c.kind) {
      case CaseKind::CircleCircle:
        c.diskA = r.disk(a, "a");
        c.diskB = r.disk(b, "b");
        break;
      case CaseKind::PointCircle:
        c.pointA = r.point(a, "a");
        c.diskB = r.disk(b, "b");
        break;
      case CaseKind::PointPoint:
      case CaseKind::SegmentFrustum:
        c.pointA = r.point(a, "a");
        c.pointB = r.point(b, "b");
        break;
    }
    if (c.kind == CaseKind::SegmentFrustum) {
      c.focus = r.vec3(r.member(j, "focus", ""), "focus");
      const json& balls = r.member(j, "balls", "");
      if (!balls.is_array()) r.fail("balls", "expected an array of balls");
      for (std::size_t i = 0; i < balls.size(); ++i) {
        c.balls.push_back(r.ball(balls[i], "balls[" + std::to_string(i) + "]"));
      }
    } else {
      c.ball = r.ball(r.member(j, "ball", ""), "ball");
      if (j.contains("parent")) c.parent = r.ball(j["parent"], "parent");
      if (j.contains("focus")) c.focus = r.vec3(j["focus"], "focus");
    }
    out.push_back(std::move(c));
    ++index;
  }
  return out;
}

std::vector<PredicateCase> readPredicateCases(const std::string& path) {
  const std::string text = readInputFile(path, "case file", kMaxJsonBytes);
  try {
    return parsePredicateCases(text);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

std::string toJson(const std::vector<PredicateCase>& cases) {
  json arr = json::array();
  for (const PredicateCase& c : cases) {
    json j = {{"id", c.id}, {"kind", std::string(kindName(c.kind))}};
    if (!c.description.empty()) j["description"] = c.description;
    if (!c.expect.empty()) j["expect"] = claimsJson(c.expect);
    switch (c.kind) {
      case CaseKind::CircleCircle:
        j["a"] = toJson(c.diskA);
        j["b"] = toJson(c.diskB);
        break;
      case CaseKind::PointCircle:
        j["a"] = pointJson(c.pointA);
        j["b"] = toJson(c.diskB);
        break;
      default:
        j["a"] = pointJson(c.pointA);
        j["b"] = pointJson(c.pointB);
        break;
    }
    if (c.kind == CaseKind::SegmentFrustum) {
      j["focus"] = toJson(*c.focus);
      j["balls"] = json::array();
      for (const Ball& b : c.balls)
        j["balls"].push_back(toJson(b));
    } else {
      j["ball"] = toJson(c.ball);
      if (c.parent) j["parent"] = toJson(*c.parent);
      if (c.focus) j["focus"] = toJson(*c.focus);
    }
    arr.push_back(std::move(j));
  }
  return json{{"cases", arr}}.dump(2) + "\n";
}

std::string toJson(const std::vector<PredicateResult>& results) {
  json arr = json::array();
  for (const PredicateResult& r : results) {
    json j = {{"id", r.id}, {"kind", std::string(kindName(r.kind))}};
    if (r.kind == CaseKind::SegmentFrustum) {
      j["fraction"] = r.covered.fraction;
      j["intervals"] = json::array();
      for (const ConeInterval& i : r.covered.intervals) {
        j["intervals"].push_back(json::array({i.t0, i.t1}));
      }
    } else {
      j["overlapping"] = r.overlapping;
      j["point_region"] = r.pointRegion;
      j["thesis"] = {{"intersects", r.thesis.intersects},
                     {"step", r.thesis.step},
                     {"region", r.thesis.region}};
      j["regions13"] = {{"intersects", r.regions13}};
      j["hull"] = {{"intersects", r.hull}, {"gap", r.gap}};
      j["segment"] = {{"intersects", r.segment}};
      if (r.sphere) j["sphere"] = {{"intersects", *r.sphere}};
    }
    arr.push_back(std::move(j));
  }
  return json{{"results", arr}}.dump(2) + "\n";
}

}  // namespace vtp
