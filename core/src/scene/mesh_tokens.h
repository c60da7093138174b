#pragma once
// Tokens of text mesh files, and the few binary fields, as the header checks read them
// (internal to the scene loader: mesh_header_checks.cpp, ply_checks.cpp, gltf_checks.cpp,
// named_files.cpp).

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "vtp/scene/scene_loader.h"

namespace vtp::detail {

inline std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// A token as a message quotes it: at most 24 characters, control characters and bytes
// beyond ASCII as '?' (binary data read as text printed raw bytes: the seventh campaign).
inline std::string shownToken(const std::string& token) {
  std::string t = token.substr(0, 24);
  for (char& ch : t)
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) ch = '?';
  return "\"" + t + (token.size() > 24 ? "...\"" : "\"");
}

inline std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

inline std::uint64_t parseCount(const std::string& token, const std::string& where,
                                const std::string& what) {
  std::uint64_t v = 0;
  bool ok = !token.empty() && token.size() <= 12;
  for (const char ch : token)
    ok = ok && ch >= '0' && ch <= '9';
  if (ok) v = std::stoull(token);
  if (!ok || v > 0xffffffffu)
    throw SceneError(where + what + " " + shownToken(token) +
                     " is not a count from 0 to 4294967295");
  return v;
}

// A coordinate as assimp reads it (a float): a finite number of the whole token, within
// float range ("nan" and 300 nines were read as something else without a word).
// Decimal only, and at most 19 digits before the point: assimp's reader takes "0x10",
// "0x1p3" and a 20-digit whole part (beyond 2^64) as 0 where strtod reads 16, 8 and 1e20
// (the sixth hostile campaign: such a scene loaded with every one of them at 0).
inline bool coordinate(const std::string& token) {
  if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return false;
  const std::size_t from = token[0] == '+' || token[0] == '-' ? 1 : 0;
  const std::size_t whole = token.find_first_not_of("0123456789", from);
  if ((whole == std::string::npos ? token.size() : whole) - from > 19) return false;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == 0 && std::isfinite(v) &&
         std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}

// A whole number of the whole token (an index or a list count).
inline bool integer(const std::string& token, long long& v) {
  if (token.empty() || token.size() > 18) return false;
  char* end = nullptr;
  v = std::strtoll(token.c_str(), &end, 10);
  return *end == 0;
}

// The next line that holds data: '#' comments (when `hash`) and blank lines skipped.
inline bool nextDataLine(std::istream& in, std::string& line, bool hash) {
  while (std::getline(in, line)) {
    if (hash) {
      const std::size_t at = line.find('#');
      if (at != std::string::npos) line.erase(at);
    }
    // White space as words() splits on it (a line of vertical tabs was "data" of no word:
    // the fuzzing of the in-process checks).
    if (line.find_first_not_of(" \t\r\n\v\f") != std::string::npos) return true;
  }
  return false;
}

// Four bytes as an unsigned little-endian number (binary STL and GLB headers).
inline std::uint32_t littleEndian32(const unsigned char* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

// Whether a file of `fileSize` bytes whose first 84 bytes are `head` is a binary STL of
// exactly its header's triangle count (80 free bytes, the count, 50 bytes a triangle):
// then it is binary whatever those free bytes say.
inline bool binaryStlOfItsSize(const std::string& head, std::uint64_t fileSize) {
  return head.size() >= 84 &&
         84 + 50 * std::uint64_t{littleEndian32(
                       reinterpret_cast<const unsigned char*>(head.data()) + 80)} ==
             fileSize;
}

}  // namespace vtp::detail
