#include "mesh_header_checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "gltf_checks.h"
#include "vtp/scene/scene_loader.h"

namespace vtp::detail {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// A token as a message quotes it: at most 24 characters, control characters as '?'.
std::string shownToken(const std::string& token) {
  std::string t = token.substr(0, 24);
  for (char& ch : t)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  return "\"" + t + (token.size() > 24 ? "...\"" : "\"");
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

std::uint64_t parseCount(const std::string& token, const std::string& where,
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
bool coordinate(const std::string& token) {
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
bool integer(const std::string& token, long long& v) {
  if (token.empty() || token.size() > 18) return false;
  char* end = nullptr;
  v = std::strtoll(token.c_str(), &end, 10);
  return *end == 0;
}

// The next line that holds data: '#' comments (when `hash`) and blank lines skipped.
bool nextDataLine(std::istream& in, std::string& line, bool hash) {
  while (std::getline(in, line)) {
    if (hash) {
      const std::size_t at = line.find('#');
      if (at != std::string::npos) line.erase(at);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

// --- PLY ------------------------------------------------------------------------------

struct PlyProperty {
  std::string name;
  bool list = false;
  std::uint64_t size = 0;  // binary: the scalar's or the list count's bytes
  bool floating = false;   // the scalar's (or the list items') type
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

void checkPly(const std::string& path, std::uint64_t fileSize, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);  // "ply"
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  const auto typeOf = [&](const std::string& t, bool& floating) -> std::uint64_t {
    floating = t == "float" || t == "float32" || t == "double" || t == "float64";
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
      return 4;
    if (t == "double" || t == "float64") return 8;
    throw SceneError(where + "broken PLY header: unknown property type " + shownToken(t));
  };
  // The header: every line up to one that is exactly "end_header" (assimp 5.2 loops
  // forever without it, and takes "end_headerX" or "comment end_header" for it).
  std::uint64_t headerBytes = line.size() + 1;
  while (std::getline(in, line)) {
    headerBytes += line.size() + 1;
    if (headerBytes > (std::uint64_t{1} << 20))
      throw SceneError(where + "broken PLY file: no \"end_header\" line in the first MiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    if (w.size() == 1 && w[0] == "end_header" && line.find_first_not_of(' ') == 0) {
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (!format.empty()) throw SceneError(where + "broken PLY header: a second format line");
      if (w.size() < 2 ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        throw SceneError(where + "broken PLY header: unknown format " +
                         shownToken(w.size() < 2 ? std::string() : w[1]) +
                         " (ascii, binary_little_endian, binary_big_endian)");
      format = w[1];
    } else if (w[0] == "element") {
      PlyElement e;
      if (w.size() < 3) throw SceneError(where + "broken PLY header: an element without a count");
      e.name = w[1];
      e.count = parseCount(w[2], where, "PLY element " + shownToken(e.name) + " count");
      elements.push_back(e);
    } else if (w[0] == "property") {
      if (elements.empty())
        throw SceneError(where + "broken PLY header: a property before any element");
      PlyProperty p;
      if (w.size() >= 5 && w[1] == "list") {
        bool countFloating = false;
        p.list = true;
        p.size = typeOf(w[2], countFloating);
        typeOf(w[3], p.floating);
        p.name = w[4];
      } else if (w.size() >= 3) {
        p.size = typeOf(w[1], p.floating);
        p.name = w[2];
      } else {
        throw SceneError(where + "broken PLY header: a property without a type and a name");
      }
      elements.back().properties.push_back(p);
    }
  }
  if (!ended) throw SceneError(where + "broken PLY file: no \"end_header\" line");
  if (format.empty()) throw SceneError(where + "broken PLY header: no format line");
  std::string counts;
  std::uint64_t declared = 0;
  long double declaredBytes = 0;
  for (const PlyElement& e : elements) {
    declared += e.count;
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : e.properties)
      bytes += p.size;
    declaredBytes += static_cast<long double>(e.count) * static_cast<long double>(bytes);
    counts += (counts.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name.substr(0, 24);
  }
  const std::uint64_t dataBytes = fileSize - std::min(fileSize, headerBytes);
  if (format != "ascii") {
    if (declaredBytes > static_cast<long double>(dataBytes))
      throw SceneError(
          where + "broken PLY file: the header declares " + counts + ", at least " +
          std::to_string(static_cast<std::uint64_t>(std::min<long double>(declaredBytes, 1e19L))) +
          " bytes, but the file has " + std::to_string(dataBytes) + " bytes after its header");
    return;
  }
  // A vertex element without x, y and z: assimp puts every vertex at the origin ("no
  // triangles (all degenerate)" named the wrong cause).
  for (const PlyElement& e : elements) {
    if (e.name != "vertex") continue;
    for (const char* axis : {"x", "y", "z"})
      if (std::none_of(e.properties.begin(), e.properties.end(),
                       [&](const PlyProperty& p) { return p.name == axis; }))
        throw SceneError(where + "broken PLY header: the vertex element has no property \"" + axis +
                         "\" (positions are x, y, z)");
  }
  // ASCII: a line per element, each property a number of the whole token, list counts and
  // indices whole numbers, vertex coordinates finite, face indices within the vertices.
  std::uint64_t vertices = 0;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertices = e.count;
  std::uint64_t lines = 0;
  for (const PlyElement& e : elements) {
    for (std::uint64_t k = 0; k < e.count; ++k) {
      if (!nextDataLine(in, line, false))
        throw SceneError(where + "broken PLY file: the header declares " + counts + " (" +
                         std::to_string(declared) + " lines), but the data has " +
                         std::to_string(lines) + " lines");
      ++lines;
      const std::vector<std::string> w = words(line);
      const std::string at = "PLY " + e.name.substr(0, 24) + " " + std::to_string(k);
      std::size_t t = 0;
      for (const PlyProperty& p : e.properties) {
        if (t >= w.size())
          throw SceneError(where + "broken PLY file: " + at + " has " + std::to_string(w.size()) +
                           " values, fewer than its properties need");
        if (!p.list) {
          if (!coordinate(w[t]))
            throw SceneError(where + "broken PLY file: " + at + ": " + p.name.substr(0, 24) + " " +
                             shownToken(w[t]) +
                             " is not a finite number within float range (at most 3.4e38)");
          ++t;
          continue;
        }
        long long n = 0;
        if (!integer(w[t], n) || n < 0)
          throw SceneError(where + "broken PLY file: " + at + ": the list count " +
                           shownToken(w[t]) + " is not a whole number");
        if (static_cast<std::uint64_t>(n) > w.size() - t - 1)
          throw SceneError(where + "broken PLY file: " + at + ": the list count " +
                           shownToken(w[t]) + " does not match the " +
                           std::to_string(w.size() - t - 1) + " values after it");
        ++t;
        for (long long i = 0; i < n; ++i, ++t) {
          long long index = 0;
          if (p.floating ? !coordinate(w[t]) : !integer(w[t], index))
            throw SceneError(where + "broken PLY file: " + at + ": " + shownToken(w[t]) + " in " +
                             p.name.substr(0, 24) + " is not a " +
                             (p.floating ? "finite number" : "whole number"));
          if (e.name == "face" && !p.floating &&
              (index < 0 || static_cast<std::uint64_t>(index) >= vertices))
            throw SceneError(where + "broken PLY file: face " + std::to_string(k) +
                             " refers to vertex " + std::to_string(index) + ", but the file has " +
                             std::to_string(vertices) + " vertices");
        }
      }
    }
  }
}

// --- OFF ------------------------------------------------------------------------------

// Header: [ST][C][N][4][n]OFF (nOFF: then the dimension), then "vertices faces [edges]" on
// the same line or the next data line. Binary OFF is left to assimp.
void checkOff(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!nextDataLine(in, line, true)) return;
  std::vector<std::string> tokens = words(line);
  const std::string keyword = tokens.front();
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0) return;
  tokens.erase(tokens.begin());
  if (!tokens.empty() && tokens.front() == "BINARY") return;
  std::uint64_t dimension = keyword.find('4') != std::string::npos ? 4 : 3;
  const bool nOff = keyword.find('n') != std::string::npos;
  if (nOff && tokens.empty()) {
    if (!nextDataLine(in, line, true))
      throw SceneError(where + "broken OFF file: nOFF without its dimension");
    tokens = words(line);
  }
  if (nOff) {
    dimension = parseCount(tokens.front(), where, "nOFF dimension");
    tokens.erase(tokens.begin());
  }
  if (tokens.empty()) {
    if (!nextDataLine(in, line, true))
      throw SceneError(where + "broken OFF file: no \"vertices faces edges\" counts in its header");
    tokens = words(line);
  }
  if (tokens.size() < 2)
    throw SceneError(where + "broken OFF file: no \"vertices faces edges\" counts in its header");
  const std::uint64_t nv = parseCount(tokens[0], where, "OFF vertex count");
  const std::uint64_t nf = parseCount(tokens[1], where, "OFF face count");
  // A line per vertex (its first `dimension` values finite numbers), then a line per face
  // ("n i1 ... in", then colours): assimp read "nan" as a number and dropped faces with a
  // word for a count in silence, and clamps an index beyond the vertices to the last one.
  std::uint64_t vertices = 0, faces = 0;
  while (vertices < nv && nextDataLine(in, line, true)) {
    const std::vector<std::string> w = words(line);
    for (std::uint64_t k = 0; k < dimension; ++k)
      if (k >= w.size() || !coordinate(w[k]))
        throw SceneError(
            where + "broken OFF file: vertex " + std::to_string(vertices) +
            (k >= w.size()
                 ? " has fewer than " + std::to_string(dimension) + " coordinates"
                 : ": " + shownToken(w[k]) + " is not a finite number within float range"));
    ++vertices;
  }
  while (vertices == nv && faces < nf && nextDataLine(in, line, true)) {
    const std::vector<std::string> w = words(line);
    long long n = 0;
    if (!integer(w[0], n))
      throw SceneError(where + "broken OFF file: face " + std::to_string(faces) +
                       ": the corner count " + shownToken(w[0]) + " is not a whole number");
    if (n < 1 || static_cast<std::uint64_t>(n) > w.size() - 1)
      throw SceneError(where + "broken OFF file: face " + std::to_string(faces) +
                       ": the corner count " + shownToken(w[0]) + " does not match the " +
                       std::to_string(w.size() - 1) + " values after it");
    for (long long k = 1; k <= n; ++k) {
      long long index = 0;
      if (!integer(w[static_cast<std::size_t>(k)], index))
        throw SceneError(where + "broken OFF file: face " + std::to_string(faces) + ": " +
                         shownToken(w[static_cast<std::size_t>(k)]) + " is not a vertex index");
      if (index < 0 || static_cast<std::uint64_t>(index) >= nv)
        throw SceneError(where + "broken OFF file: face " + std::to_string(faces) +
                         " refers to vertex " + std::to_string(index) + ", but the file has " +
                         std::to_string(nv) + " vertices");
    }
    ++faces;
  }
  if (vertices + faces < nv + nf)
    throw SceneError(where + "broken OFF file: the header declares " + std::to_string(nv) +
                     " vertices and " + std::to_string(nf) + " faces (" + std::to_string(nv + nf) +
                     " lines), but the data has " + std::to_string(vertices + faces) + " lines");
}

// --- OBJ and ASCII STL --------------------------------------------------------------------

// OBJ vertex lines ("v x y z"): 3, 4, 6 or 7 finite numbers within float range, and no
// byte order mark before the first line.
void checkObj(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uint64_t number = 0, vertex = 0;
  while (std::getline(in, line)) {
    ++number;
    // assimp's reader takes a byte order mark for part of the first line: its vertex was
    // lost, and the faces were blamed ("vertex index out of range"; the seventh campaign).
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
      throw SceneError(where +
                       "the OBJ file starts with a UTF-8 byte order mark, which the OBJ reader "
                       "takes for part of its first line; save it without one");
    if (line.empty() || line[0] != 'v' ||
        (line.size() > 1 && line[1] != ' ' && line[1] != '\t' && line[1] != '\r'))
      continue;  // not a "v" line (vn, vt and vp are other records)
    const std::vector<std::string> w = words(line);
    // x y z, with w, or with a colour r g b (a common extension): 3, 4, 6 or 7 numbers.
    // One, two or five were read as a vertex short of its coordinates and reported as
    // "vertex index out of range" at the faces (the seventh hostile campaign).
    const std::size_t n = w.size() - 1;
    if (n != 3 && n != 4 && n != 6 && n != 7)
      throw SceneError(where + "broken OBJ file: line " + std::to_string(number) + ", vertex " +
                       std::to_string(vertex + 1) + ": " + std::to_string(n) +
                       (n == 1 ? " number" : " numbers") +
                       "; a vertex is x y z (3 numbers), optionally with w (4) or a colour r g b "
                       "(6 or 7)");
    for (std::size_t k = 1; k < std::min<std::size_t>(w.size(), 4); ++k)
      if (!coordinate(w[k]))
        throw SceneError(where + "broken OBJ file: line " + std::to_string(number) + ", vertex " +
                         std::to_string(vertex + 1) + ": " + shownToken(w[k]) +
                         " is not a finite number within float range (at most 3.4e38; decimal, "
                         "at most 19 digits before the point)");
    ++vertex;
  }
}

// An ASCII STL ("solid ..." and not the size of a binary one) must end with "endsolid".
void checkStl(const std::string& path, std::uint64_t fileSize, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(84, '\0');
  in.read(head.data(), 84);
  if (in.gcount() == 84) {
    const auto* p = reinterpret_cast<const unsigned char*>(head.data() + 80);
    const std::uint64_t n = std::uint64_t{p[0]} | std::uint64_t{p[1]} << 8 |
                            std::uint64_t{p[2]} << 16 | std::uint64_t{p[3]} << 24;
    if (84 + 50 * n == fileSize) return;  // binary, whatever its first bytes say
    // Binary: no "solid" word, or a NUL byte in its first 4 KiB (an ASCII STL has none; some
    // exporters begin a binary header with "solid", and it was blamed for a missing
    // "endsolid": the seventh hostile campaign). Its size must be its count's: assimp said
    // "Failed to determine STL storage representation" for a header of 4e9 triangles in 584
    // bytes (the fourth hostile campaign), for 35 triangles declared of 36 and for half a
    // triangle at the end.
    std::string start(4096, '\0');
    in.seekg(0);
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<std::size_t>(in.gcount()));
    const bool binary = head.rfind("solid", 0) != 0 || start.find('\0') != std::string::npos;
    if (binary) {
      const std::uint64_t need = 84 + 50 * n;
      const std::string sizes = " triangles (" + std::to_string(need) +
                                " bytes), but the file has " + std::to_string(fileSize) + " bytes";
      if (need > fileSize)
        throw SceneError(where + "broken binary STL file: its header declares " +
                         std::to_string(n) + sizes + " (truncated?)");
      throw SceneError(where + "broken binary STL file: its header declares " + std::to_string(n) +
                       sizes + ": " + std::to_string(fileSize - need) +
                       " bytes more than its triangles (" +
                       ((fileSize - 84) % 50 == 0
                            ? "the data hold " + std::to_string((fileSize - 84) / 50) + " triangles"
                            : std::string("not a whole number of 50-byte triangles")) +
                       ")");
    }
  }
  in.clear();
  if (fileSize < 84 && head.rfind("solid", 0) != 0)
    throw SceneError(where + "broken binary STL file: " + std::to_string(fileSize) +
                     " bytes, shorter than its 84-byte header (80 bytes and a triangle count)");
  if (head.rfind("solid", 0) != 0) return;
  const std::uint64_t tail = std::min<std::uint64_t>(fileSize, 4096);
  std::string end(tail, '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(fileSize - tail));
  in.read(end.data(), static_cast<std::streamsize>(tail));
  if (end.find("endsolid") == std::string::npos)
    throw SceneError(where + "broken ASCII STL file: no \"endsolid\" at its end (truncated?)");
  // Its "vertex x y z" lines: decimal numbers, as for OBJ (assimp read "1_0" as 1 and
  // "1,5" as 1 in silence).
  in.clear();
  in.seekg(0);
  std::string line;
  std::uint64_t number = 0, vertex = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0] != "vertex") continue;
    if (w.size() != 4)
      throw SceneError(where + "broken ASCII STL file: line " + std::to_string(number) +
                       ": a vertex needs three numbers, the line has " +
                       std::to_string(w.size() - 1));
    for (std::size_t k = 1; k < 4; ++k)
      if (!coordinate(w[k]))
        throw SceneError(where + "broken ASCII STL file: line " + std::to_string(number) +
                         ", vertex " + std::to_string(vertex + 1) + ": " + shownToken(w[k]) +
                         " is not a finite number within float range (at most 3.4e38; decimal, "
                         "at most 19 digits before the point)");
    ++vertex;
  }
}

// A COLLADA file's <asset>: <unit meter="..."> must be a length assimp can scale by, and
// <up_axis> one of X_UP, Y_UP, Z_UP. assimp ignored "abc", "-1" and "W_UP" in silence, and
// meter="0" or "1e-300" collapsed every vertex: "no triangles (all 36 were degenerate)"
// named no unit (the fifth hostile campaign). Read from the file's first 64 KiB (the asset
// comes first).
void checkColladaAsset(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t assetEnd = head.find("</asset>");
  const std::string asset = head.substr(0, assetEnd);
  // Every one of them: assimp keeps the last, and a second <unit meter="-1"/> mirrored the
  // scene in silence when only the first was checked (the sixth hostile campaign).
  for (std::size_t unit = asset.find("<unit"); unit != std::string::npos;
       unit = asset.find("<unit", unit + 5)) {
    const std::size_t close = asset.find('>', unit);
    const std::string tag = asset.substr(unit, close == std::string::npos ? 200 : close - unit);
    const std::size_t m = tag.find("meter=");
    if (m != std::string::npos && m + 7 <= tag.size()) {
      const char quote = tag[m + 6];
      const std::size_t end = tag.find(quote, m + 7);
      const std::string value =
          tag.substr(m + 7, end == std::string::npos ? std::string::npos : end - m - 7);
      char* stop = nullptr;
      const double meter = std::strtod(value.c_str(), &stop);
      const bool number = !value.empty() && stop == value.c_str() + value.size();
      if (!number || !(meter >= 1e-6 && meter <= 1e6))
        throw SceneError(where + "COLLADA <unit meter=" + shownToken(value) +
                         ">: not a length from 1e-6 to 1e6 metres; fix the unit in the file "
                         "(a scale of the scene can then be given with --scale)");
    }
  }
  for (std::size_t up = asset.find("<up_axis>"); up != std::string::npos;
       up = asset.find("<up_axis>", up + 9)) {
    const std::size_t end = asset.find("</up_axis>", up);
    std::string axis = asset.substr(up + 9, end == std::string::npos ? 20 : end - up - 9);
    axis.erase(0, axis.find_first_not_of(" \t\r\n"));
    axis.erase(axis.find_last_not_of(" \t\r\n") + 1);
    if (axis != "X_UP" && axis != "Y_UP" && axis != "Z_UP")
      throw SceneError(where + "COLLADA <up_axis>: " + shownToken(axis) +
                       " is not X_UP, Y_UP or Z_UP (a scenario can give the up "
                       "axis: \"scene\": {\"up\": \"z\"})");
  }
}

// A COLLADA face list (<p>) holds vertex indices: whole numbers from 0. assimp read
// 4294967300 as 4 (a triangle the file does not have) and dropped faces with -1, -20,
// 2147483648 or 1e23 in silence (the fifth hostile campaign); an index beyond the vertices
// but within range its own validation refuses. Streamed: the lists may be hundreds of MB.
void checkColladaIndices(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string carry;  // an unfinished tag or number from the last chunk
  std::vector<char> chunk(1 << 20);
  // The list being read: none, a face list <p>, or a polygon's corner counts <vcount>
  // (assimp read a count of 4294967299 as 3, as it read such an index; the sixth campaign).
  enum class List { None, Faces, Counts } inList = List::None;
  std::uint64_t faceLists = 0, countLists = 0, list = 0;  // seen; the one being read
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    std::string text = carry + std::string(chunk.data(), got);
    carry.clear();
    const bool last = !in;
    std::size_t i = 0;
    while (i < text.size()) {
      if (inList == List::None) {
        const std::size_t faces = text.find("<p>", i), counts = text.find("<vcount>", i);
        if (faces == std::string::npos && counts == std::string::npos) {
          // Keep the last bytes: "<vcount>" may straddle the chunks.
          if (!last && text.size() >= 7) carry = text.substr(text.size() - 7);
          break;
        }
        inList = counts < faces ? List::Counts : List::Faces;
        list = inList == List::Counts ? ++countLists : ++faceLists;
        i = inList == List::Counts ? counts + 8 : faces + 3;
        continue;
      }
      const char* close = inList == List::Counts ? "</vcount>" : "</p>";
      const char* name = inList == List::Counts ? "corner counts (<vcount>)" : "(<p>)";
      const char c = text[i];
      if (c == '<') {
        const std::size_t n = std::strlen(close);
        if (text.compare(i, n, close) == 0) {
          inList = List::None;
          i += n;
          continue;
        }
        if (!last && text.size() - i < n) {
          carry = text.substr(i);
          break;
        }
        throw SceneError(where + "broken COLLADA file: " +
                         (inList == List::Counts ? std::string("list ") : "face list ") +
                         std::to_string(list) + " " + name + " holds markup");
      }
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
             text[end] != '<')
        ++end;
      if (end == text.size() && !last) {
        carry = text.substr(i);
        break;
      }
      const std::string token = text.substr(i, end - i);
      bool whole = token.size() <= 10;
      for (const char d : token)
        whole = whole && d >= '0' && d <= '9';
      if (!whole || std::stoull(token) > 2147483647ull)
        throw SceneError(
            where + "broken COLLADA file: " +
            (inList == List::Counts ? std::string("list ") : "face list ") + std::to_string(list) +
            " " + name + " holds " + shownToken(token) +
            (inList == List::Counts
                 ? ", which is not a polygon's corner count (a whole number from 0 to 2147483647)"
                 : ", which is not a vertex index (a whole number from 0 to 2147483647)"));
      i = end;
    }
  }
}

}  // namespace

void checkDeclaredCounts(const std::string& path, std::uint64_t fileSize,
                         const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  const std::string ext = lowerExtension(path);
  if (in.gcount() >= 3 && std::string(magic, 3) == "ply") {
    checkPly(path, fileSize, where);
  } else if (ext == ".off") {
    checkOff(path, where);
  } else if (ext == ".obj") {
    checkObj(path, where);
  } else if (ext == ".stl") {
    checkStl(path, fileSize, where);
  } else if (ext == ".dae") {
    checkColladaAsset(path, where);
    checkColladaIndices(path, where);
  } else {
    checkGltf(path, fileSize, where);  // .gltf, or a .glb by its magic
  }
}

}  // namespace vtp::detail
