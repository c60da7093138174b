#include "mesh_header_checks.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "vtp/scene/scene_loader.h"

namespace vtp::detail {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// Streams the file from byte `from` and counts its non-empty lines that do not start
// with `comment` (0: none).
std::uint64_t countDataLines(const std::string& path, std::uint64_t from, char comment) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(from));
  std::vector<char> buffer(1 << 20);
  std::uint64_t lines = 0;
  bool atStart = true, content = false, skipped = false;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      const char ch = buffer[static_cast<std::size_t>(i)];
      if (ch == '\n') {
        if (content && !skipped) ++lines;
        atStart = true;
        content = skipped = false;
      } else if (ch != ' ' && ch != '\t' && ch != '\r') {
        if (atStart && comment != 0 && ch == comment) skipped = true;
        atStart = false;
        content = true;
      }
    }
  }
  if (content && !skipped) ++lines;
  return lines;
}

std::uint64_t parseCount(const std::string& token, const std::string& where,
                         const std::string& what) {
  std::uint64_t v = 0;
  bool ok = !token.empty() && token.size() <= 12;
  for (const char ch : token)
    ok = ok && ch >= '0' && ch <= '9';
  if (ok) v = std::stoull(token);
  if (!ok || v > 0xffffffffu)
    throw SceneError(where + what + " \"" + token.substr(0, 24) +
                     "\" is not a count from 0 to 4294967295");
  return v;
}

// assimp 5.2 trusts the element counts of PLY and OFF headers: it loops forever on a PLY
// header without "end_header", reserves memory for every declared element (an OFF claiming
// 1.2e9 faces grew to gigabytes), and reads the lines of one element as another's when a
// count is too big. The header's counts are checked against the data before assimp runs.
void checkPlyCounts(const std::string& path, const std::string& head, std::uint64_t fileSize,
                    const std::string& where) {
  const std::size_t endHeader = head.find("end_header");
  if (endHeader == std::string::npos)
    throw SceneError(where + "broken PLY file: no \"end_header\" in the first 64 KiB");
  const std::size_t dataStart = head.find('\n', endHeader);
  if (dataStart == std::string::npos)
    throw SceneError(where + "broken PLY file: nothing after end_header");
  std::istringstream lines(head.substr(0, endHeader));
  std::string line, format;
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t minBytes = 0;  // binary: scalars plus list counts
  };
  std::vector<Element> elements;
  const auto typeSize = [&](const std::string& t) -> std::uint64_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
      return 4;
    if (t == "double" || t == "float64") return 8;
    throw SceneError(where + "broken PLY header: unknown property type \"" + t.substr(0, 24) +
                     "\"");
  };
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      e.count = parseCount(count, where, "PLY element \"" + e.name.substr(0, 24) + "\" count");
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType;
        words >> countType;
        elements.back().minBytes += typeSize(countType);
      } else {
        elements.back().minBytes += typeSize(type);
      }
    }
  }
  std::uint64_t declared = 0;
  long double declaredBytes = 0;
  std::string counts;
  for (const Element& e : elements) {
    declared += e.count;
    declaredBytes += static_cast<long double>(e.count) * static_cast<long double>(e.minBytes);
    counts += (counts.empty() ? "" : ", ") + std::to_string(e.count) + " " + e.name.substr(0, 24);
  }
  const std::uint64_t dataBytes = fileSize - std::min<std::uint64_t>(fileSize, dataStart + 1);
  if (format == "ascii") {
    const std::uint64_t dataLines = countDataLines(path, dataStart + 1, 0);
    if (declared > dataLines)
      throw SceneError(where + "broken PLY file: the header declares " + counts + " (" +
                       std::to_string(declared) + " lines), but the data has " +
                       std::to_string(dataLines) + " lines");
  } else if (declaredBytes > static_cast<long double>(dataBytes)) {
    throw SceneError(
        where + "broken PLY file: the header declares " + counts + ", at least " +
        std::to_string(static_cast<std::uint64_t>(std::min<long double>(declaredBytes, 1e19L))) +
        " bytes, but the file has " + std::to_string(dataBytes) + " bytes after its header");
  }
}

void checkOffCounts(const std::string& path, const std::string& head, const std::string& where) {
  // Header: [ST][C][N][4][n]OFF, then "vertices faces edges" (on the same line or the next
  // non-comment line). Binary OFF is left to assimp.
  std::istringstream in(head);
  std::string line;
  std::vector<std::string> tokens;
  std::uint64_t consumed = 0;
  bool sawKeyword = false;
  while (tokens.size() < 3 && std::getline(in, line)) {
    consumed += line.size() + 1;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      if (!sawKeyword) {
        sawKeyword = true;
        if (w.size() >= 3 && w.compare(w.size() - 3, 3, "OFF") == 0) {
          std::string rest;
          if (words >> rest && rest == "BINARY") return;
          if (!rest.empty()) tokens.push_back(rest);
          continue;
        }
        return;  // no keyword: not an OFF file by content, assimp decides
      }
      tokens.push_back(w);
    }
  }
  if (tokens.size() < 3)
    throw SceneError(where + "broken OFF file: no \"vertices faces edges\" counts in its header");
  const std::uint64_t nv = parseCount(tokens[0], where, "OFF vertex count");
  const std::uint64_t nf = parseCount(tokens[1], where, "OFF face count");
  // The data, a line per vertex then a line per face ("n i1 ... in"). assimp clamps a face
  // index beyond the vertices to the last vertex, so indices are checked here.
  std::ifstream data(path, std::ios::binary);
  data.seekg(static_cast<std::streamoff>(consumed));
  std::uint64_t vertices = 0, faces = 0;
  while (faces < nf && std::getline(data, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (vertices < nv) {
      ++vertices;
      continue;
    }
    std::istringstream words(line);
    long long n = 0;
    if (!(words >> n) || n < 0) continue;  // assimp's own message for a broken face
    for (long long k = 0; k < n; ++k) {
      long long index = 0;
      if (!(words >> index)) break;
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

}  // namespace

void checkDeclaredCounts(const std::string& path, std::uint64_t fileSize,
                         const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) == 0) {
    checkPlyCounts(path, head, fileSize, where);
  } else if (lowerExtension(path) == ".off") {
    checkOffCounts(path, head, where);
  }
}

}  // namespace vtp::detail
