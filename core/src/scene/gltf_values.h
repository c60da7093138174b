#pragma once
// glTF's component and element types, and the JSON values its rules read (internal to the
// glTF checks, gltf_checks.cpp).

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace vtp::detail::gltf {

using nlohmann::json;

// The glTF specification's component types and element types.
inline int componentSize(std::int64_t componentType) {
  switch (componentType) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      return 0;
  }
}

inline const char* componentName(std::int64_t componentType) {
  switch (componentType) {
    case 5120:
      return "bytes";
    case 5121:
      return "unsigned bytes";
    case 5122:
      return "shorts";
    case 5123:
      return "unsigned shorts";
    case 5125:
      return "unsigned ints";
    default:
      return "floats";
  }
}

inline int components(const std::string& type) {
  static const std::map<std::string, int> kCount = {
      {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};
  const auto it = kCount.find(type);
  return it == kCount.end() ? 0 : it->second;
}

// A quoted JSON value as a message shows it: at most 24 characters.
inline std::string shown(const json& v) {
  std::string t = v.dump();
  if (t.size() > 24) t = t.substr(0, 24) + "...";
  return t;
}

// A whole number from 0, also written as a float ("indices": 0.0 is valid JSON Schema
// "integer"; the Khronos validator takes it).
inline bool wholeNumber(const json& v) {
  if (v.is_number_unsigned()) return true;
  if (!v.is_number_float()) return false;
  const double d = v.get<double>();
  return d >= 0.0 && d < 9007199254740992.0 && d == std::floor(d);
}

}  // namespace vtp::detail::gltf
