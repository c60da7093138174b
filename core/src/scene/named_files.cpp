#include "named_files.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh_tokens.h"

namespace vtp::detail {

namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMaxRead = std::uint64_t{256} << 20;

// The first kMaxRead bytes of a regular file; empty when it is not one.
std::string readHead(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return {};
  std::ifstream in(file, std::ios::binary);
  std::string text;
  text.resize(static_cast<std::size_t>(std::min<std::uint64_t>(fs::file_size(file, ec), kMaxRead)));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

class Names {
 public:
  explicit Names(const fs::path& folder) : folder_(folder) {}
  void add(std::string name) {
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
      name.pop_back();
    if (name.empty() || name.size() > 4095 || name.find('\0') != std::string::npos) return;
    if (name.rfind("file://", 0) == 0) name.erase(0, 7);
    if (name.find("://") != std::string::npos || name.rfind("data:", 0) == 0) return;
    std::replace(name.begin(), name.end(), '\\', '/');
    const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : folder_ / name;
    std::error_code ec;
    const std::string real = fs::weakly_canonical(p, ec).string();
    if (!ec && std::find(out_.begin(), out_.end(), real) == out_.end()) out_.push_back(real);
  }
  const fs::path& folder() const { return folder_; }
  std::vector<std::string> take() { return std::move(out_); }

 private:
  fs::path folder_;
  std::vector<std::string> out_;
};

// "mtllib a.mtl b.mtl" names every library; each library's map_*, bump, disp, decal, refl
// and norm lines name a texture (their last word: options such as -s 1 1 1 come first).
void objNames(const std::string& text, Names& names) {
  std::istringstream in(text);
  std::vector<fs::path> libraries;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (w.size() < 2 || w[0] != "mtllib") continue;
    for (std::size_t k = 1; k < w.size(); ++k) {
      names.add(w[k]);
      libraries.push_back(names.folder() / w[k]);
    }
  }
  for (const fs::path& library : libraries) {
    std::istringstream mtl(readHead(library));
    for (std::string line; std::getline(mtl, line);) {
      const std::vector<std::string> w = words(line);
      if (w.size() < 2) continue;
      std::string key = w[0];
      for (char& ch : key)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (key.rfind("map_", 0) == 0 || key == "bump" || key == "disp" || key == "decal" ||
          key == "refl" || key == "norm")
        names.add((library.parent_path() / w.back()).string());
    }
  }
}

// buffers[].uri and images[].uri that are not data URIs.
void gltfNames(const std::string& text, Names& names) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object()) return;
  for (const char* list : {"buffers", "images"}) {
    const auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) continue;
    for (const nlohmann::json& item : *it) {
      if (!item.is_object()) continue;
      const auto uri = item.find("uri");
      if (uri != item.end() && uri->is_string()) names.add(uri->get<std::string>());
    }
  }
}

// <init_from>file</init_from> (COLLADA 1.4 images) and <ref>file</ref> (1.5).
void colladaNames(const std::string& text, Names& names) {
  for (const auto& [open, close] :
       {std::pair<std::string, std::string>{"<init_from>", "</init_from>"},
        std::pair<std::string, std::string>{"<ref>", "</ref>"}})
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const std::size_t begin = at + open.size(), end = text.find(close, begin);
      if (end == std::string::npos || end - begin > 4095) continue;
      const std::string name = text.substr(begin, end - begin);
      if (name.find('<') == std::string::npos && name.find('.') != std::string::npos)
        names.add(name);
    }
}

}  // namespace

std::vector<std::string> namedFiles(const std::string& path,
                                    const std::vector<std::string>& alsoNamed) {
  std::error_code ec;
  Names names(fs::absolute(path, ec).parent_path());
  for (const std::string& name : alsoNamed)
    names.add(name);
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".gltf" && ext != ".glb" && ext != ".dae") return names.take();
  const std::string text = readHead(path);
  if (ext == ".obj") {
    objNames(text, names);
  } else if (ext == ".gltf") {
    gltfNames(text, names);
  } else if (ext == ".glb") {
    // The JSON chunk: 12-byte header, then its length and type.
    if (text.size() >= 20 && std::memcmp(text.data(), "glTF", 4) == 0) {
      const std::uint64_t length =
          littleEndian32(reinterpret_cast<const unsigned char*>(text.data()) + 12);
      if (20 + length <= text.size()) gltfNames(text.substr(20, length), names);
    }
  } else {
    colladaNames(text, names);
  }
  return names.take();
}

}  // namespace vtp::detail
