#include "ply_checks.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "mesh_tokens.h"
#include "vtp/scene/scene_loader.h"

namespace vtp::detail {

namespace {

struct PlyProperty {
  std::string name;
  bool list = false;
  std::uint64_t size = 0;      // binary: the scalar's or the list count's bytes
  std::uint64_t itemSize = 0;  // binary: a list item's bytes
  bool floating = false;       // the scalar's (or the list items') type
  bool signedItems = false;    // the list items' (or the scalar's) type is signed
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// Binary data element by element, the lists read: every face at least 3 vertices within
// the vertex count, and no bytes after the declared elements. assimp dropped a 2-vertex
// face and ignored a 36th face behind a header declaring 35 (exit 0), and a list count of
// 0 tripped its TriangulateProcess assertion (the seventh hostile campaign).
void checkBinaryPlyData(std::istream& in, const std::vector<PlyElement>& elements, bool bigEndian,
                        std::uint64_t vertices, std::uint64_t dataBytes, const std::string& counts,
                        const std::string& where) {
  std::vector<unsigned char> buffer(1 << 16);
  std::size_t at = 0, held = 0;
  std::uint64_t consumed = 0;
  // The next `size` bytes as an unsigned number in the file's byte order (false at the end).
  const auto next = [&](std::uint64_t size, std::uint64_t& value) {
    unsigned char b[8] = {};
    for (std::uint64_t k = 0; k < size; ++k) {
      if (at == held) {
        in.read(reinterpret_cast<char*>(buffer.data()),
                static_cast<std::streamsize>(buffer.size()));
        held = static_cast<std::size_t>(in.gcount());
        at = 0;
        if (held == 0) return false;
      }
      b[k] = buffer[at++];
    }
    consumed += size;
    value = 0;
    for (std::uint64_t k = 0; k < size; ++k)
      value = value << 8 | b[bigEndian ? k : size - 1 - k];
    return true;
  };
  const auto shortOf = [&](const std::string& what) {
    return SceneError(where + "broken PLY file: the data end inside " + what +
                      " (the header declares " + counts + "; the file has " +
                      std::to_string(dataBytes) + " bytes after its header)");
  };
  for (const PlyElement& e : elements) {
    const bool face = e.name == "face";
    for (std::uint64_t k = 0; k < e.count; ++k) {
      const std::string at_ = "PLY " + e.name.substr(0, 24) + " " + std::to_string(k);
      for (const PlyProperty& p : e.properties) {
        std::uint64_t v = 0;
        if (!p.list) {
          if (!next(p.size, v)) throw shortOf(at_);
          continue;
        }
        std::uint64_t n = 0;
        if (!next(p.size, n)) throw shortOf(at_);
        const bool indices =
            face && !p.floating && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (indices && n < 3)
          throw SceneError(where + "broken PLY file: face " + std::to_string(k) + " has " +
                           std::to_string(n) + (n == 1 ? " vertex" : " vertices") +
                           "; a face needs at least 3");
        if (n * p.itemSize > dataBytes - std::min(dataBytes, consumed)) throw shortOf(at_);
        for (std::uint64_t i = 0; i < n; ++i) {
          if (!next(p.itemSize, v)) throw shortOf(at_);
          if (!indices) continue;
          const bool negative = p.signedItems && (v >> (8 * p.itemSize - 1)) != 0;
          if (negative || v >= vertices)
            throw SceneError(where + "broken PLY file: face " + std::to_string(k) +
                             " refers to vertex " +
                             (negative ? std::string("below 0") : std::to_string(v)) +
                             ", but the file has " + std::to_string(vertices) + " vertices");
        }
      }
    }
  }
  // Trailing white space (an exporter's closing line end) is no data.
  const std::uint64_t after = dataBytes - std::min(dataBytes, consumed);
  bool blank = true;
  for (std::uint64_t k = 0; blank && k < after; ++k) {
    std::uint64_t v = 0;
    blank = next(1, v) && (v == '\n' || v == '\r' || v == ' ' || v == '\t');
  }
  if (!blank)
    throw SceneError(where + "broken PLY file: " + std::to_string(after) +
                     " bytes after the elements its header declares (" + counts +
                     "): a count is short, or the file is not what its header says");
}

}  // namespace

void checkPly(const std::string& path, std::uint64_t fileSize, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);  // "ply"
  // Header lines ended by a carriage return alone (Rhinoceros 6 writes them): the whole
  // header reads as one line here and in assimp, which was "no end_header line".
  if (line.size() > 4 && line.find('\r') != std::string::npos && line.find('\r') + 1 < line.size())
    throw SceneError(where +
                     "the PLY header's lines end in a carriage return alone (old Mac line ends); "
                     "the PLY reader needs \\n or \\r\\n line ends: convert them");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  bool isSigned = false;
  const auto typeOf = [&](const std::string& t, bool& floating) -> std::uint64_t {
    floating = t == "float" || t == "float32" || t == "double" || t == "float64";
    isSigned =
        t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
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
        p.itemSize = typeOf(w[3], p.floating);
        p.signedItems = isSigned;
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
  // A vertex element without x, y and z: assimp puts every vertex at the origin ("no
  // triangles (all degenerate)" named the wrong cause; a binary one said "flat in z").
  for (const PlyElement& e : elements) {
    if (e.name != "vertex") continue;
    for (const char* axis : {"x", "y", "z"})
      if (std::none_of(e.properties.begin(), e.properties.end(),
                       [&](const PlyProperty& p) { return p.name == axis; }))
        throw SceneError(where + "broken PLY header: the vertex element has no property \"" + axis +
                         "\" (positions are x, y, z)");
  }
  std::uint64_t vertices = 0;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertices = e.count;
  if (format != "ascii") {
    if (declaredBytes > static_cast<long double>(dataBytes))
      throw SceneError(
          where + "broken PLY file: the header declares " + counts + ", at least " +
          std::to_string(static_cast<std::uint64_t>(std::min<long double>(declaredBytes, 1e19L))) +
          " bytes, but the file has " + std::to_string(dataBytes) + " bytes after its header");
    checkBinaryPlyData(in, elements, format == "binary_big_endian", vertices, dataBytes, counts,
                       where);
    return;
  }
  // ASCII: a line per element, each property a number of the whole token, list counts and
  // indices whole numbers, vertex coordinates finite, face indices within the vertices.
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
          // Positions must be finite; another property (a normal, a colour, a confidence)
          // only a number, nan and inf included (a scanner's nan normals are not wrong
          // geometry; the regression hunt after the seventh campaign).
          const bool position =
              e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z");
          char* end = nullptr;
          const bool number = !w[t].empty() && (std::strtod(w[t].c_str(), &end), *end == 0);
          if (position ? !coordinate(w[t]) : !number)
            throw SceneError(where + "broken PLY file: " + at + ": " + p.name.substr(0, 24) + " " +
                             shownToken(w[t]) +
                             (position
                                  ? " is not a finite number within float range (at most 3.4e38)"
                                  : " is not a number"));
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

}  // namespace vtp::detail
