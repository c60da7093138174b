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
#include "mesh_tokens.h"
#include "ply_checks.h"
#include "vtp/scene/scene_loader.h"

namespace vtp::detail {

namespace {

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
    if (line.size() >= 1 && line[0] == 'f' &&
        (line.size() == 1 || line[1] == ' ' || line[1] == '\t')) {
      const std::size_t corners = words(line).size() - 1;
      if (corners < 3)
        throw SceneError(where + "broken OBJ file: line " + std::to_string(number) +
                         ": a face of " + std::to_string(corners) +
                         (corners == 1 ? " vertex" : " vertices") +
                         "; a face needs at least 3 (a line is an \"l\" record)");
      continue;
    }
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
  // "solid" after spaces and tabs, as assimp's reader looks for it; a line end before it
  // makes the file binary to that reader (the regression hunt after the seventh campaign:
  // an ASCII STL with leading spaces was called a binary one of 1.7e9 triangles).
  const std::size_t lead = std::min(head.find_first_not_of(" \t"), head.size());
  const bool solid = head.compare(lead, 5, "solid") == 0;
  if (in.gcount() == 84) {
    if (binaryStlOfItsSize(head, fileSize)) return;  // binary, whatever its first bytes say
    const std::uint64_t n =
        littleEndian32(reinterpret_cast<const unsigned char*>(head.data()) + 80);
    const std::size_t blank = std::min(head.find_first_not_of(" \t\r\n"), head.size());
    if (!solid && head.compare(blank, 5, "solid") == 0)
      throw SceneError(
          where +
          "broken ASCII STL file: a line end before its first word \"solid\" (the STL "
          "reader takes such a file for a binary one); remove the blank lines before it");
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
    const bool binary = !solid || start.find('\0') != std::string::npos;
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
  if (fileSize < 84 && !solid)
    throw SceneError(where + "broken binary STL file: " + std::to_string(fileSize) +
                     " bytes, shorter than its 84-byte header (80 bytes and a triangle count)");
  if (!solid) return;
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
  std::string head(84, '\0');
  in.read(head.data(), 84);
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string ext = lowerExtension(path);
  // A file that is something else by its first bytes, named like a mesh (a PNG, a zip or a
  // gzip named .obj said "broken file: it is truncated, or its counts or indices are
  // wrong": the seventh hostile campaign).
  static const std::pair<std::string, const char*> kKinds[] = {
      {std::string("\x89PNG\r\n\x1a\n", 8), "a PNG image"},
      {std::string("\xff\xd8\xff", 3), "a JPEG image"},
      {std::string("PK\x03\x04", 4), "a zip archive (unpack it first)"},
      {std::string("\x1f\x8b", 2), "gzip-compressed (unpack it first)"},
      {std::string("%PDF", 4), "a PDF document"},
      {std::string("\x7f"
                   "ELF",
                   4),
       "a program"},
      {std::string("VTPROADM", 8), "a vtp roadmap"}};
  // (A binary STL's 80-byte header is free text: one of its exact size is an STL.)
  const bool binaryStl = ext == ".stl" && binaryStlOfItsSize(head, fileSize);
  // Only for formats that are never such containers (a .zae or .3mf is a zip by definition).
  const bool plain = ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off" ||
                     ext == ".dae" || ext == ".gltf" || ext == ".glb";
  for (const auto& [bytes, kind] : kKinds)
    if (plain && !binaryStl && head.rfind(bytes, 0) == 0)
      throw SceneError(where + "the file is " + kind + ", not a mesh");
  // No reader takes .json (a scenario named as a scene's file said "broken file: it is
  // truncated ...": the eighth hostile campaign); say what the JSON is.
  if (ext == ".json") {  // its first 4 KB: the 84 bytes read, and the rest
    std::string start = head;
    start.resize(4096);
    in.read(start.data() + head.size(), static_cast<std::streamsize>(4096 - head.size()));
    start.resize(head.size() + static_cast<std::size_t>(in.gcount()));
    const char* kind = start.find("\"asset\"") != std::string::npos
                           ? "a glTF file named .json; name it .gltf (the reader is chosen by "
                             "the name)"
                       : start.find("\"cases\"") != std::string::npos
                           ? "a vtp case file, not a mesh"
                       : start.find("\"start\"") != std::string::npos ||
                               start.find("\"scene\"") != std::string::npos
                           ? "a vtp scenario, not a mesh (open it as a scenario: vtp plan FILE)"
                           : "JSON, not a mesh";
    throw SceneError(where + "the file is " + kind);
  }
  if (plain && head.rfind("glTF", 0) == 0 && ext != ".glb")
    throw SceneError(where + "the file is a binary glTF (GLB) named " + ext +
                     "; name it .glb (the reader is chosen by the name)");
  if (head.size() >= 3 && head.rfind("ply", 0) == 0) {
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
