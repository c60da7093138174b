#include "gltf_checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/json_message.h"
#include "gltf_values.h"
#include "mesh_tokens.h"

#include "vtp/scene/scene_loader.h"
#include "vtp/support/json_error_text.h"

namespace vtp::detail {

namespace {

using gltf::componentName;
using gltf::components;
using gltf::componentSize;
using gltf::shown;
using gltf::wholeNumber;
using nlohmann::json;

class GltfChecker {
 public:
  // The GLB's BIN chunk, where the file has one: its place in the file.
  struct BinChunk {
    std::string file;
    std::uint64_t offset = 0, length = 0;
  };
  GltfChecker(const json& doc, std::string where, std::optional<BinChunk> binChunk,
              std::filesystem::path folder)
      : doc_(doc),
        where_(std::move(where)),
        binChunk_(std::move(binChunk)),
        folder_(std::move(folder)) {}

  void run() {
    if (!doc_.is_object()) fail("its JSON is not an object");
    checkAssetAndExtensions();
    checkNodes();
    const json* meshes = member(doc_, "meshes");
    if (meshes == nullptr) return;
    if (!meshes->is_array()) fail("\"meshes\" is not an array");
    for (std::size_t m = 0; m < meshes->size(); ++m) {
      const json& mesh = (*meshes)[m];
      const json* primitives = mesh.is_object() ? member(mesh, "primitives") : nullptr;
      if (primitives == nullptr || !primitives->is_array())
        fail("mesh " + std::to_string(m) + " has no \"primitives\" array");
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const json& primitive = (*primitives)[p];
        const std::string of = "of mesh " + std::to_string(m) + ", primitive " + std::to_string(p);
        if (!primitive.is_object())
          fail("primitive " + std::to_string(p) + " of mesh " + std::to_string(m) +
               " is not an object");
        if (const json* attributes = member(primitive, "attributes")) {
          if (!attributes->is_object()) fail("the attributes " + of + " are not an object");
          for (const auto& [name, index] : attributes->items())
            checkAccessor(index, name + " " + of, name == "POSITION" ? Use::Position : Use::Other);
        }
        if (const json* indices = member(primitive, "indices"))
          checkAccessor(*indices, "indices " + of, Use::Indices);
        checkIndexData(primitive, of);
      }
    }
  }

 private:
  enum class Use { Position, Indices, Other };

  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(where_ + "broken glTF file: " + what);
  }
  // A file that may well be valid, but not one this reader can build faithfully.
  [[noreturn]] void unsupported(const std::string& what) const {
    throw SceneError(where_ + "a glTF file vtp cannot read as written: " + what);
  }
  static const json* member(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  // Element `index` of the top-level array `array` ("accessors", ...), as `who` names it.
  const json& element(const char* array, const json& index, const std::string& who) const {
    const json* list = member(doc_, array);
    const std::string name = std::string(array).substr(0, std::strlen(array) - 1);
    if (!wholeNumber(index))
      fail(who + " names " + name + " " + shown(index) +
           ", which is not an index (a whole number from 0)");
    const std::uint64_t i = index.get<std::uint64_t>();
    if (list == nullptr || !list->is_array() || i >= list->size())
      fail(who + " names " + name + " " + std::to_string(i) + ", but the file has " +
           std::to_string(list != nullptr && list->is_array() ? list->size() : 0) + " " + array);
    const json& e = (*list)[i];
    if (!e.is_object()) fail(name + " " + std::to_string(i) + " is not an object");
    return e;
  }
  // A whole number >= 0 (`minimum` and up) at key, or `fallback` when absent.
  std::uint64_t whole(const json& object, const char* key, std::uint64_t fallback,
                      const std::string& who, std::uint64_t minimum = 0) const {
    const json* v = member(object, key);
    if (v == nullptr) return fallback;
    if (!wholeNumber(*v) || v->get<std::uint64_t>() < minimum)
      fail(who + "'s " + key + " " + shown(*v) + " is not a whole number from " +
           std::to_string(minimum));
    return v->get<std::uint64_t>();
  }

  // Where a buffer's bytes are: the GLB's BIN chunk (buffer 0 without a uri), a base64 data
  // URI (its text after the comma), or a file beside the scene; nowhere this check can read
  // (a remote or percent-encoded uri, a missing file: assimp's to report).
  struct BufferSource {
    enum class Kind { None, Chunk, Base64, File } kind = Kind::None;
    std::string base64;
    std::filesystem::path file;
  };
  BufferSource sourceOf(const json& buffer, std::uint64_t index) const {
    BufferSource out;
    const json* uri = buffer.is_object() ? member(buffer, "uri") : nullptr;
    if (uri == nullptr) {
      if (index == 0 && binChunk_) out.kind = BufferSource::Kind::Chunk;
      return out;
    }
    if (!uri->is_string()) return out;
    const std::string u = uri->get<std::string>();
    if (u.rfind("data:", 0) == 0) {
      const std::size_t comma = u.find(',');
      if (comma != std::string::npos && u.find(";base64", 0) < comma) {
        out.kind = BufferSource::Kind::Base64;
        out.base64 = u.substr(comma + 1);
      }
    } else if (u.find("://") == std::string::npos && u.find('%') == std::string::npos) {
      out.kind = BufferSource::Kind::File;
      out.file = folder_ / u;
    }
    return out;
  }

  // The bytes buffer `index` really holds, without reading them (nothing where this check
  // cannot tell).
  std::optional<std::uint64_t> bufferBytes(const json& buffer, std::uint64_t index) const {
    const BufferSource source = sourceOf(buffer, index);
    switch (source.kind) {
      case BufferSource::Kind::Chunk:
        return binChunk_->length;
      case BufferSource::Kind::Base64: {
        const std::string& t = source.base64;
        std::size_t pad = 0;
        while (pad < 2 && pad < t.size() && t[t.size() - 1 - pad] == '=')
          ++pad;
        return t.size() / 4 * 3 - pad;
      }
      case BufferSource::Kind::File: {
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(source.file, ec);
        return ec ? std::nullopt : std::optional<std::uint64_t>(size);
      }
      case BufferSource::Kind::None:
        break;
    }
    return std::nullopt;
  }

  // BufferView `index` holds `bytes` bytes from `offset`, for `who`; returns the view.
  const json& checkView(const json& index, std::uint64_t offset, std::uint64_t bytes,
                        const std::string& who) {
    const json& view = element("bufferViews", index, who);
    const std::string name = "bufferView " + std::to_string(index.get<std::uint64_t>());
    const std::uint64_t length = whole(view, "byteLength", 0, name, 1);
    if (member(view, "byteLength") == nullptr) fail(name + " has no byteLength");
    if (offset + bytes > length)
      fail(who + " needs " + std::to_string(offset + bytes) + " bytes of " + name + ", which has " +
           std::to_string(length));
    const std::uint64_t viewOffset = whole(view, "byteOffset", 0, name);
    const json* bufferIndex = member(view, "buffer");
    if (bufferIndex == nullptr) fail(name + " names no buffer");
    const json& buffer = element("buffers", *bufferIndex, name);
    const std::string bufferName = "buffer " + std::to_string(bufferIndex->get<std::uint64_t>());
    const std::uint64_t declared = whole(buffer, "byteLength", 0, bufferName, 1);
    if (viewOffset + length > declared)
      fail(name + " spans bytes " + std::to_string(viewOffset) + " to " +
           std::to_string(viewOffset + length) + " of " + bufferName + ", which has " +
           std::to_string(declared));
    const std::optional<std::uint64_t> held =
        bufferBytes(buffer, bufferIndex->get<std::uint64_t>());
    if (held && *held < declared)
      fail(bufferName + " declares " + std::to_string(declared) + " bytes, but its data hold " +
           std::to_string(*held) + " (truncated?)");
    return view;
  }

  void checkAccessor(const json& index, const std::string& who, Use use) {
    const json& accessor = element("accessors", index, who);
    const std::string name =
        "accessor " + std::to_string(index.get<std::uint64_t>()) + " (" + who + ")";
    const json* componentType = member(accessor, "componentType");
    const std::int64_t ct = componentType != nullptr && componentType->is_number_integer()
                                ? componentType->get<std::int64_t>()
                                : 0;
    const int size = componentSize(ct);
    if (size == 0)
      fail(name + " has componentType " + (componentType ? shown(*componentType) : "(none)") +
           ", which is none of 5120, 5121, 5122, 5123, 5125, 5126");
    const json* type = member(accessor, "type");
    const int n = type != nullptr && type->is_string() ? components(type->get<std::string>()) : 0;
    if (n == 0)
      fail(name + " has type " + (type ? shown(*type) : "(none)") +
           ", which is none of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4");
    const std::string typeName = type->get<std::string>();
    if (use == Use::Position && (typeName != "VEC3" || ct != 5126))
      fail(name + " is " + typeName + " of " + componentName(ct) +
           "; positions are VEC3 of floats (5126)");
    if (use == Use::Indices && (typeName != "SCALAR" || (ct != 5121 && ct != 5123 && ct != 5125)))
      fail(name + " is " + typeName + " of " + componentName(ct) +
           "; indices are SCALAR unsigned bytes, shorts or ints (5121, 5123, 5125)");
    const std::uint64_t count = whole(accessor, "count", 0, name, 1);
    if (member(accessor, "count") == nullptr) fail(name + " has no count");
    const std::uint64_t offset = whole(accessor, "byteOffset", 0, name);
    if (offset % static_cast<std::uint64_t>(size) != 0)
      fail(name + "'s byteOffset " + std::to_string(offset) + " is not a multiple of its " +
           std::to_string(size) + "-byte components");
    const std::uint64_t elementBytes =
        static_cast<std::uint64_t>(size) * static_cast<std::uint64_t>(n);
    if (count > (std::uint64_t{1} << 40))
      fail(name + "'s count " + std::to_string(count) + " is beyond any buffer");
    if (const json* view = member(accessor, "bufferView")) {
      std::uint64_t stride = elementBytes;
      const json& v = element("bufferViews", *view, name);
      const std::string viewName = "bufferView " + std::to_string(view->get<std::uint64_t>());
      if (const json* s = member(v, "byteStride")) {
        stride = whole(v, "byteStride", 0, viewName);
        if (stride < 4 || stride > 252 || stride % 4 != 0)
          fail(viewName + "'s byteStride " + std::to_string(stride) +
               " is not a multiple of 4 from 4 to 252");
        if (use == Use::Indices)
          fail(name + " reads " + viewName +
               ", which has a byteStride; index data are tightly packed");
        if (stride < elementBytes)
          fail(name + " reads " + viewName + " with byteStride " + std::to_string(stride) +
               ", less than its " + std::to_string(elementBytes) + "-byte elements (" + typeName +
               " of " + componentName(ct) + "): the elements would overlap");
        (void)s;
      }
      checkView(*view, offset, stride * (count - 1) + elementBytes, name);
    }
    if (const json* sparse = member(accessor, "sparse")) {
      if (!sparse->is_object()) fail(name + "'s sparse is not an object");
      const std::string sparseName = name + "'s sparse";
      const std::uint64_t k = whole(*sparse, "count", 0, sparseName, 1);
      if (k > count)
        fail(sparseName + " count " + std::to_string(k) + " exceeds the accessor's count " +
             std::to_string(count));
      const json* indices = member(*sparse, "indices");
      const json* values = member(*sparse, "values");
      if (indices == nullptr || !indices->is_object() || values == nullptr || !values->is_object())
        fail(sparseName + " needs \"indices\" and \"values\" objects");
      const json* ict = member(*indices, "componentType");
      const std::int64_t ic =
          ict != nullptr && ict->is_number_integer() ? ict->get<std::int64_t>() : 0;
      if (ic != 5121 && ic != 5123 && ic != 5125)
        fail(sparseName + " indices have componentType " + (ict ? shown(*ict) : "(none)") +
             ", which is none of 5121, 5123, 5125");
      const json* iv = member(*indices, "bufferView");
      const json* vv = member(*values, "bufferView");
      if (iv == nullptr || vv == nullptr)
        fail(sparseName + " indices and values each need a bufferView");
      checkView(*iv, whole(*indices, "byteOffset", 0, sparseName + " indices"),
                k * static_cast<std::uint64_t>(componentSize(ic)), sparseName + " indices");
      checkView(*vv, whole(*values, "byteOffset", 0, sparseName + " values"), k * elementBytes,
                sparseName + " values");
    }
  }

  // asset.version 2.x, and no required extension this reader cannot honour. assimp 5.2
  // ignores extensionsRequired: a file requiring an unknown extension built as if it were
  // plain, and EXT_mesh_gpu_instancing's instances were dropped (one of three built: the
  // seventh hostile campaign).
  void checkAssetAndExtensions() const {
    const json* asset = member(doc_, "asset");
    const json* version =
        asset != nullptr && asset->is_object() ? member(*asset, "version") : nullptr;
    if (version == nullptr || !version->is_string())
      fail("it has no \"asset\": {\"version\": \"2.0\"} (vtp reads glTF 2.0 and 1.0)");
    const std::string v = version->get<std::string>();
    if (v.rfind("2.", 0) != 0)
      unsupported("its asset.version is \"" + v.substr(0, 16) + "\"; vtp reads glTF 2.0 and 1.0");
    // Extensions that leave the geometry as a plain reader sees it (materials, textures,
    // lights), and Draco, which the reader decodes.
    const auto harmless = [](const std::string& e) {
      return e == "KHR_draco_mesh_compression" || e == "KHR_lights_punctual" ||
             e == "KHR_xmp_json_ld" || e == "KHR_techniques_webgl" || e == "KHR_technique_webgl" ||
             e.rfind("KHR_materials_", 0) == 0 || e.rfind("KHR_texture_", 0) == 0 ||
             e.rfind("EXT_texture_", 0) == 0;
    };
    if (const json* required = member(doc_, "extensionsRequired")) {
      if (!required->is_array()) fail("\"extensionsRequired\" is not an array");
      for (const json& e : *required) {
        if (!e.is_string()) fail("\"extensionsRequired\" holds " + shown(e) + ", not a name");
        if (!harmless(e.get<std::string>()))
          unsupported(
              "it requires extension \"" + e.get<std::string>().substr(0, 60) +
              "\", which vtp's glTF reader does not support (it reads Draco compression, and "
              "ignores material, texture, light and metadata extensions)");
      }
    }
    if (const json* nodes = member(doc_, "nodes"); nodes != nullptr && nodes->is_array())
      for (std::size_t n = 0; n < nodes->size(); ++n) {
        const json& node = (*nodes)[n];
        const json* ext = node.is_object() ? member(node, "extensions") : nullptr;
        if (ext != nullptr && ext->is_object() && ext->contains("EXT_mesh_gpu_instancing"))
          unsupported(
              "node " + std::to_string(n) +
              " uses EXT_mesh_gpu_instancing, whose instances vtp's glTF reader would drop (it "
              "would build the node's mesh once); expand the instances into nodes");
      }
  }

  // Each node's transform as the specification has it: a matrix of 16 finite numbers whose
  // last row is 0 0 0 1 (an affine map), or translation (3), rotation (4, a unit quaternion)
  // and scale (3), not both. assimp read a 15-number matrix, a zero quaternion and a
  // projective last row in silence (the seventh hostile campaign).
  void checkNodes() const {
    const json* nodes = member(doc_, "nodes");
    if (nodes == nullptr) return;
    if (!nodes->is_array()) fail("\"nodes\" is not an array");
    for (std::size_t n = 0; n < nodes->size(); ++n) {
      const json& node = (*nodes)[n];
      const std::string name = "node " + std::to_string(n);
      if (!node.is_object()) fail(name + " is not an object");
      const auto numbers = [&](const char* key, std::size_t count) -> std::vector<double> {
        const json* v = member(node, key);
        if (v == nullptr) return {};
        bool ok = v->is_array() && v->size() == count;
        std::vector<double> out;
        for (std::size_t k = 0; ok && k < count; ++k) {
          ok = (*v)[k].is_number() && std::isfinite((*v)[k].get<double>());
          if (ok) out.push_back((*v)[k].get<double>());
        }
        if (!ok) fail(name + "'s " + key + " is not " + std::to_string(count) + " finite numbers");
        return out;
      };
      const std::vector<double> matrix = numbers("matrix", 16);
      const std::vector<double> t = numbers("translation", 3), r = numbers("rotation", 4),
                                sc = numbers("scale", 3);
      if (!matrix.empty() && !(t.empty() && r.empty() && sc.empty()))
        fail(name + " has both a matrix and translation, rotation or scale");
      // Column-major: elements 3, 7, 11 and 15 form the last row.
      if (!matrix.empty() &&
          (matrix[3] != 0.0 || matrix[7] != 0.0 || matrix[11] != 0.0 || matrix[15] != 1.0))
        fail(name + "'s matrix has the last row (" + shown(matrix[3]) + ", " + shown(matrix[7]) +
             ", " + shown(matrix[11]) + ", " + shown(matrix[15]) +
             "), not (0, 0, 0, 1): it is not an affine transform");
      if (!r.empty()) {
        const double norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        if (!(std::abs(norm - 1.0) <= 1e-3))
          fail(name + "'s rotation quaternion has length " + shown(norm) +
               "; a rotation is a unit quaternion");
      }
    }
  }

  // Bytes [offset, offset + length) of buffer `index`: read from the GLB's BIN chunk or the
  // buffer's file (only these bytes), or cut from its data URI (decoded once); nothing where
  // they cannot be read here or the buffer is shorter.
  std::optional<std::string> bufferRange(std::uint64_t index, std::uint64_t offset,
                                         std::uint64_t length) {
    const json* list = member(doc_, "buffers");
    if (list == nullptr || !list->is_array() || index >= list->size()) return std::nullopt;
    const BufferSource source = sourceOf((*list)[index], index);
    const auto fromFile = [&](const std::filesystem::path& file, std::uint64_t start,
                              std::uint64_t end) -> std::optional<std::string> {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec) || start + length > end) return std::nullopt;
      std::ifstream in(file, std::ios::binary);
      std::string bytes(length, '\0');
      in.seekg(static_cast<std::streamoff>(start));
      in.read(bytes.data(), static_cast<std::streamsize>(length));
      if (static_cast<std::uint64_t>(in.gcount()) != length) return std::nullopt;
      return bytes;
    };
    switch (source.kind) {
      case BufferSource::Kind::Chunk:
        return fromFile(binChunk_->file, binChunk_->offset + offset,
                        binChunk_->offset + binChunk_->length);
      case BufferSource::Kind::File: {
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(source.file, ec);
        return ec ? std::nullopt : fromFile(source.file, offset, size);
      }
      case BufferSource::Kind::Base64: {
        const auto known = decoded_.find(index);
        const std::optional<std::string>& data =
            known != decoded_.end()
                ? known->second
                : decoded_.emplace(index, base64Decode(source.base64)).first->second;
        if (!data || offset + length > data->size()) return std::nullopt;
        return data->substr(offset, length);
      }
      case BufferSource::Kind::None:
        break;
    }
    return std::nullopt;
  }
  static std::optional<std::string> base64Decode(const std::string& text) {
    std::string out;
    std::uint32_t bits = 0;
    int count = 0;
    for (const char ch : text) {
      int v = -1;
      if (ch >= 'A' && ch <= 'Z')
        v = ch - 'A';
      else if (ch >= 'a' && ch <= 'z')
        v = ch - 'a' + 26;
      else if (ch >= '0' && ch <= '9')
        v = ch - '0' + 52;
      else if (ch == '+')
        v = 62;
      else if (ch == '/')
        v = 63;
      else if (ch == '=')
        break;
      else
        return std::nullopt;
      bits = bits << 6 | static_cast<std::uint32_t>(v);
      if ((count += 6) >= 8) {
        count -= 8;
        out.push_back(static_cast<char>((bits >> count) & 0xff));
      }
    }
    return out;
  }

  // A triangle primitive's vertex indices within its POSITION accessor, and (mode 4) a
  // whole number of triangles. assimp dropped the triangles of an index beyond the vertices
  // in silence (3 of 36 triangles were left of a GLB with one byte inserted; the seventh
  // hostile campaign). Draco primitives and sparse index accessors are the decoder's.
  void checkIndexData(const json& primitive, const std::string& of) {
    const json* attributes = member(primitive, "attributes");
    const json* position = attributes != nullptr && attributes->is_object()
                               ? member(*attributes, "POSITION")
                               : nullptr;
    if (position == nullptr) return;
    if (const json* ext = member(primitive, "extensions");
        ext != nullptr && ext->is_object() && ext->contains("KHR_draco_mesh_compression"))
      return;
    const json* modeValue = member(primitive, "mode");
    const std::int64_t mode = modeValue == nullptr             ? 4
                              : modeValue->is_number_integer() ? modeValue->get<std::int64_t>()
                                                               : -1;
    if (mode < 4 || mode > 6) return;  // points and lines: no triangles, which is said later
    const json& positions = element("accessors", *position, "POSITION " + of);
    const std::uint64_t vertices = whole(positions, "count", 0, "POSITION " + of);
    const json* indices = member(primitive, "indices");
    if (indices == nullptr) {
      if (mode == 4 && vertices % 3 != 0)
        fail("POSITION " + of + " has " + std::to_string(vertices) +
             " vertices and no indices: not a whole number of triangles (a multiple of 3)");
      return;
    }
    const json& accessor = element("accessors", *indices, "indices " + of);
    const std::string name =
        "accessor " + std::to_string(indices->get<std::uint64_t>()) + " (indices " + of + ")";
    const std::uint64_t count = whole(accessor, "count", 0, name);
    if (mode == 4 && count % 3 != 0)
      fail(name + " has " + std::to_string(count) +
           " indices: not a whole number of triangles (a multiple of 3)");
    const json* view = member(accessor, "bufferView");
    if (view == nullptr || accessor.contains("sparse")) return;
    const json& v = element("bufferViews", *view, name);
    const std::uint64_t bufferIndex = v.at("buffer").get<std::uint64_t>();
    const std::uint64_t at =
        whole(v, "byteOffset", 0, "bufferView") + whole(accessor, "byteOffset", 0, name);
    const int size = componentSize(accessor.at("componentType").get<std::int64_t>());
    const std::optional<std::string> data =
        bufferRange(bufferIndex, at, count * static_cast<std::uint64_t>(size));
    if (!data) return;  // unreadable here, or short (said above)
    const auto* bytes = reinterpret_cast<const unsigned char*>(data->data());
    for (std::uint64_t i = 0; i < count; ++i) {
      std::uint64_t value = 0;
      for (int k = size - 1; k >= 0; --k)
        value = value << 8 |
                bytes[i * static_cast<std::uint64_t>(size) + static_cast<std::uint64_t>(k)];
      if (value >= vertices)
        fail("index " + std::to_string(i) + " of " + name + " is " + std::to_string(value) +
             ", but POSITION (accessor " + std::to_string(position->get<std::uint64_t>()) +
             ") has " + std::to_string(vertices) + " vertices");
    }
  }

  const json& doc_;
  std::string where_;
  std::optional<BinChunk> binChunk_;
  std::filesystem::path folder_;
  std::map<std::uint64_t, std::optional<std::string>> decoded_;  // data URIs, per buffer
};

}  // namespace

void checkGltf(const std::string& path, std::uint64_t fileSize, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[20] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  const bool glb = got >= 4 && std::memcmp(head, "glTF", 4) == 0;
  const std::string ext = lowerExtension(path);
  if (!glb && ext != ".gltf") return;
  const std::string broken = where + (glb ? "broken GLB file: " : "broken glTF file: ");
  std::string text;
  std::optional<GltfChecker::BinChunk> binChunk;
  if (glb) {
    // 12-byte header (magic, version, length), then chunks of (length, type, data): the
    // first JSON, an optional second BIN.
    if (got < 20)
      throw SceneError(broken + "shorter than its 12-byte header and first chunk header");
    const std::uint32_t version = littleEndian32(head + 4), length = littleEndian32(head + 8);
    // glTF 1.0 (KHR_binary_glTF) is assimp's own older reader's, unchecked here.
    if (version == 1) return;
    if (version != 2)
      throw SceneError(where + "a glTF file vtp cannot read as written: its GLB version is " +
                       std::to_string(version) + "; vtp reads glTF 2.0 (and 1.0)");
    if (length != fileSize)
      throw SceneError(broken + "its header says " + std::to_string(length) +
                       " bytes, but the file has " + std::to_string(fileSize) +
                       (length > fileSize ? std::string(" (truncated?)")
                                          : " (" + std::to_string(fileSize - length) +
                                                " bytes after what its header declares)"));
    const std::uint32_t jsonLength = littleEndian32(head + 12);
    if (littleEndian32(head + 16) != 0x4E4F534Au)
      throw SceneError(broken + "its first chunk is not JSON");
    if (20 + std::uint64_t{jsonLength} > fileSize)
      throw SceneError(broken + "its JSON chunk of " + std::to_string(jsonLength) +
                       " bytes runs past the end of the file");
    text.resize(jsonLength);
    in.read(text.data(), jsonLength);
    // The chunk is padded to 4 bytes with spaces; some exporters pad with NUL bytes, which
    // assimp reads and the NUL check of the JSON parse would refuse: only trailing ones go.
    while (!text.empty() && text.back() == '\0')
      text.pop_back();
    const std::uint64_t binAt = 20 + std::uint64_t{jsonLength};
    if (binAt + 8 <= fileSize) {
      unsigned char chunk[8] = {};
      in.read(reinterpret_cast<char*>(chunk), 8);
      if (littleEndian32(chunk + 4) == 0x004E4942u) {
        const std::uint32_t binLength = littleEndian32(chunk);
        if (binAt + 8 + binLength > fileSize)
          throw SceneError(broken + "its BIN chunk of " + std::to_string(binLength) +
                           " bytes runs past the end of the file (truncated?)");
        binChunk = GltfChecker::BinChunk{path, binAt + 8, binLength};
      }
    }
  } else {
    text.assign(fileSize, '\0');
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(fileSize));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (const std::optional<std::string> deep = jsonNestedTooDeep(text))
    throw SceneError(broken + "its JSON is " + *deep);
  // 1e-400 read as 0 (a translation vanished in silence: the seventh hostile campaign).
  if (const std::optional<std::string> range = jsonNumberOutOfRange(text))
    throw SceneError(broken + *range);
  json doc;
  std::string duplicate;
  try {
    doc = parseJsonOnce(text, duplicate);
  } catch (const json::exception& e) {
    throw SceneError(broken + "its JSON does not parse: " + jsonErrorText(e.what()));
  }
  // JSON keys are unique in glTF: this check reads the last of two, assimp's reader the first,
  // so a file could pass here with one byteStride and be read with another.
  if (!duplicate.empty()) throw SceneError(broken + "its JSON has " + duplicate);
  // glTF 1.0 (asset.version "1.x", or the number 1 of early exporters) is assimp's older
  // reader's: its layout rules differ, and it is read as before, unchecked.
  if (doc.is_object() && doc.contains("asset") && doc["asset"].is_object()) {
    const json& v = doc["asset"].value("version", json());
    if ((v.is_number() && v.get<double>() >= 1.0 && v.get<double>() < 2.0) ||
        (v.is_string() && v.get<std::string>().rfind("1", 0) == 0))
      return;
  }
  try {
    GltfChecker(doc, where, binChunk, std::filesystem::path(path).parent_path()).run();
  } catch (const json::exception& e) {  // a value of another type than the rules read
    throw SceneError(broken + jsonErrorText(e.what()));
  }
}

}  // namespace vtp::detail
