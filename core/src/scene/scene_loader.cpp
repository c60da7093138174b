#include "vtp/scene/scene_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unordered_map>

namespace vtp {

namespace {

// Rotation taking the file's up axis to +Y (proper rotations, so windings are kept).
Vec3 upToY(const Vec3& p, const std::optional<UpAxis>& up) {
  if (!up || *up == UpAxis::Y) return p;
  if (*up == UpAxis::Z) return {p.x, p.z, -p.y};  // about X by -90 degrees
  return {-p.y, p.x, p.z};                        // X up: about Z by +90 degrees
}

// Zero-area (relative to the longest edge) or non-finite triangles.
bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (!isFinite(a) || !isFinite(b) || !isFinite(c)) return true;
  const double longest =
      std::max({lengthSquared(b - a), lengthSquared(c - b), lengthSquared(a - c)});
  const double area2 = length(cross(b - a, c - a));
  return !(area2 > 1e-12 * longest);
}

// assimp 5.2's PLY reader loops forever on a header without "end_header" (found by this
// project's tests): refuse such files before assimp sees them.
void checkPlyHeader(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) != 0) return;  // not PLY by content
  if (head.find("end_header") == std::string::npos) {
    throw SceneError(where + "broken PLY file: no \"end_header\" in the first 64 KiB");
  }
}

struct Collector {
  const aiScene* scene = nullptr;
  const LoadOptions* options = nullptr;
  TriangleMesh mesh;
  LoadReport report;

  // Emits every triangle of one mesh instance under the accumulated transform m.
  void addMesh(const aiMesh& am, const aiMatrix4x4& m) {
    ++report.meshes;
    if (!(am.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || am.mVertices == nullptr) return;
    // A mirroring transform reverses windings: swap two corners to keep the orientation.
    const double det = static_cast<double>(m.Determinant());
    const bool mirror = det < 0.0;
    std::unordered_map<unsigned, std::uint32_t> remap;
    auto vertex = [&](unsigned i) -> std::uint32_t {
      const auto [it, fresh] =
          remap.try_emplace(i, static_cast<std::uint32_t>(mesh.vertices.size()));
      if (fresh) {
        const aiVector3D w = m * am.mVertices[i];
        const Vec3 p = upToY({w.x, w.y, w.z}, options->up) * options->scale;
        mesh.vertices.push_back(p);
      }
      return it->second;
    };
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by Triangulate
      unsigned idx[3] = {face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      if (idx[0] >= am.mNumVertices || idx[1] >= am.mNumVertices || idx[2] >= am.mNumVertices) {
        ++report.degenerateDropped;
        continue;
      }
      const aiVector3D w0 = m * am.mVertices[idx[0]];
      const aiVector3D w1 = m * am.mVertices[idx[1]];
      const aiVector3D w2 = m * am.mVertices[idx[2]];
      if (degenerate({w0.x, w0.y, w0.z}, {w1.x, w1.y, w1.z}, {w2.x, w2.y, w2.z}) ||
          idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) {
        ++report.degenerateDropped;
        continue;
      }
      if (mirror) std::swap(idx[1], idx[2]);
      mesh.triangles.push_back({vertex(idx[0]), vertex(idx[1]), vertex(idx[2])});
    }
  }

  // Walks the node tree, multiplying transforms (a mesh referenced by several nodes is
  // instanced several times).
  void walk(const aiNode& node, const aiMatrix4x4& parent, int depth) {
    if (depth > 256) throw SceneError("node tree deeper than 256 levels");
    const aiMatrix4x4 m = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const unsigned mi = node.mMeshes[i];
      if (mi < scene->mNumMeshes && scene->mMeshes[mi] != nullptr) addMesh(*scene->mMeshes[mi], m);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) {
      if (node.mChildren[i] != nullptr) walk(*node.mChildren[i], m, depth + 1);
    }
  }
};

}  // namespace

TriangleMesh loadScene(const std::string& path, const LoadOptions& options, LoadReport* report) {
  namespace fs = std::filesystem;
  const std::string where = "scene \"" + path + "\": ";
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw SceneError(where + "scale must be a positive finite number");
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) throw SceneError(where + "file not found");
  if (fs::is_directory(path, ec)) throw SceneError(where + "is a directory, not a file");
  if (fs::file_size(path, ec) == 0 && !ec) throw SceneError(where + "empty file (0 bytes)");

  checkPlyHeader(path, where);

  // One importer per call: no shared state between threads or calls.
  Assimp::Importer importer;
  // Keep positions only, so JoinIdenticalVertices can share corners across flat faces.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyBool(AI_CONFIG_FBX_CONVERT_TO_M, true);  // FBX units (cm) to metres
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_RemoveComponent | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) {
    const std::string error = importer.GetErrorString();
    // SortByPType removed every mesh: the file has only points and lines.
    if (error.find("No meshes remaining") != std::string::npos) {
      throw SceneError(where + "no triangles (assimp: " + error + ")");
    }
    throw SceneError(where + "cannot read: " + error);
  }
  if (scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw SceneError(where + "incomplete scene (assimp: " + std::string(importer.GetErrorString()) +
                     ")");
  }

  Collector c;
  c.scene = scene;
  c.options = &options;
  try {
    c.walk(*scene->mRootNode, aiMatrix4x4(), 0);
  } catch (const SceneError& e) {
    throw SceneError(where + e.what());
  }
  if (c.mesh.triangles.empty()) {
    throw SceneError(
        where + "no triangles" +
        (c.report.degenerateDropped > 0
             ? " (all " + std::to_string(c.report.degenerateDropped) + " were degenerate)"
             : std::string()));
  }
  c.report.triangles = c.mesh.triangles.size();
  c.report.bounds = c.mesh.bounds();
  if (report != nullptr) *report = c.report;
  return std::move(c.mesh);
}

}  // namespace vtp
