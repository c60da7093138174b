#include "vtp/scene/scene_loader.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <tuple>
#include <unordered_map>

#include "guarded_io.h"
#include "mesh_header_checks.h"
#include "mesh_tokens.h"
#include "named_files.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"
#include "vtp/support/sanitizers.h"

namespace vtp {

namespace {

// Rotation taking the file's up axis to +Y (proper rotations, so windings are kept).
Vec3 upToY(const Vec3& p, const std::optional<UpAxis>& up) {
  if (!up || *up == UpAxis::Y) return p;
  // (+ 0.0: a negated 0 is +0, not the -0 that messages printed as "(-0, 4, 4)".)
  if (*up == UpAxis::Z) return {p.x, p.z, -p.y + 0.0};  // about X by -90 degrees
  return {-p.y + 0.0, p.x, p.z};                        // X up: about Z by +90 degrees
}

Vec3 toVec3(const aiVector3D& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

// Zero-area (relative to the longest edge) or non-finite triangles.
// Removes every copy of a triangle after its first: the same three corner positions in the
// same turn (a rotation of the corners; the opposite turn is another face, kept). Hashes
// first, then compares the positions of equal hashes; keeps the order. Returns the count.
std::size_t dropDuplicateTriangles(TriangleMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  if (n < 2) return 0;
  using Key = std::array<std::uint64_t, 9>;
  auto keyOf = [&](std::size_t t) {
    const auto& tri = mesh.triangles[t];
    std::array<Vec3, 3> v = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    const auto less = [](const Vec3& a, const Vec3& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    // The rotation that puts the least corner first (the turn stays).
    const int first = less(v[1], v[0]) ? (less(v[2], v[1]) ? 2 : 1) : (less(v[2], v[0]) ? 2 : 0);
    std::rotate(v.begin(), v.begin() + first, v.end());
    Key k{};
    for (int i = 0; i < 3; ++i) {
      // +0.0 for -0.0: the same point.
      k[3 * i] = std::bit_cast<std::uint64_t>(v[i].x + 0.0);
      k[3 * i + 1] = std::bit_cast<std::uint64_t>(v[i].y + 0.0);
      k[3 * i + 2] = std::bit_cast<std::uint64_t>(v[i].z + 0.0);
    }
    return k;
  };
  auto hashOf = [](const Key& k) {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint64_t w : k) {
      h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 1099511628211ull;
    }
    return h;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> hashes(n);
  for (std::size_t t = 0; t < n; ++t)
    hashes[t] = {hashOf(keyOf(t)), static_cast<std::uint32_t>(t)};
  std::sort(hashes.begin(), hashes.end());
  std::vector<std::uint8_t> drop(n, 0);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && hashes[j].first == hashes[i].first)
      ++j;
    // Within a run of equal hashes (sorted by index): each triangle against the earlier
    // kept ones of the run.
    for (std::size_t a = i + 1; a < j; ++a) {
      const Key ka = keyOf(hashes[a].second);
      for (std::size_t b = i; b < a; ++b)
        if (drop[hashes[b].second] == 0 && keyOf(hashes[b].second) == ka) {
          drop[hashes[a].second] = 1;
          ++dropped;
          break;
        }
    }
    i = j;
  }
  if (dropped == 0) return 0;
  std::size_t out = 0;
  for (std::size_t t = 0; t < n; ++t)
    if (drop[t] == 0) mesh.triangles[out++] = mesh.triangles[t];
  mesh.triangles.resize(out);
  return dropped;
}

bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (!isFinite(a) || !isFinite(b) || !isFinite(c)) return true;
  const double longest =
      std::max({lengthSquared(b - a), lengthSquared(c - b), lengthSquared(a - c)});
  const double area2 = length(cross(b - a, c - a));
  return !(area2 > 1e-12 * longest);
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
        const Vec3 p = upToY(toVec3(w), options->up) * options->scale;
        mesh.vertices.push_back(p);
      }
      return it->second;
    };
    const std::string meshName =
        am.mName.length > 0 ? "mesh \"" + std::string(am.mName.C_Str()).substr(0, 60) + "\""
                            : "mesh " + std::to_string(report.meshes - 1);
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by Triangulate
      unsigned idx[3] = {face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      // A corrupt file, not a degenerate triangle: refused, never dropped in silence.
      for (const unsigned i : idx) {
        if (i >= am.mNumVertices)
          throw SceneError(meshName + ": face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(i) + ", but the mesh has " +
                           std::to_string(am.mNumVertices) + " vertices");
        const Vec3 raw = toVec3(am.mVertices[i]);
        const Vec3 p = upToY(toVec3(m * am.mVertices[i]), options->up) * options->scale;
        if (!isFinite(raw) || !isFinite(p) || std::abs(p.x) > kMaxCoordinate ||
            std::abs(p.y) > kMaxCoordinate || std::abs(p.z) > kMaxCoordinate) {
          std::ostringstream msg;
          msg.precision(6);
          if (!isFinite(raw)) {
            msg << meshName << ": vertex " << i << " is (" << raw.x << ", " << raw.y << ", "
                << raw.z << ") in the file, not a finite point";
          } else if (!isFinite(p)) {
            msg << meshName << ": vertex " << i << " (" << raw.x << ", " << raw.y << ", " << raw.z
                << ") in the file is not a finite point after the node transforms and the scale";
          } else {
            msg << meshName << ": vertex " << i << " is at (" << p.x << ", " << p.y << ", " << p.z
                << "), beyond the coordinate limit of 1e9 (README, \"Limits\")";
          }
          throw SceneError(msg.str());
        }
      }
      const aiVector3D w0 = m * am.mVertices[idx[0]];
      const aiVector3D w1 = m * am.mVertices[idx[1]];
      const aiVector3D w2 = m * am.mVertices[idx[2]];
      if (degenerate(toVec3(w0), toVec3(w1), toVec3(w2)) || idx[0] == idx[1] || idx[1] == idx[2] ||
          idx[0] == idx[2]) {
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

// The import itself (assimp, then the collector); runs in the child process when isolated.
TriangleMesh importScene(const std::string& path, const LoadOptions& options, LoadReport* report,
                         const std::string& where) {
  // One importer per call: no shared state between threads or calls.
  Assimp::Importer importer;
  std::error_code canonicalError;
  auto* io =
      new detail::GuardedIO(std::filesystem::weakly_canonical(path, canonicalError).string());
  importer.SetIOHandler(io);  // the importer owns it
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
    if (!io->refused().empty())
      throw SceneError(where + "a file the mesh refers to is refused: " + io->refused() +
                       " (assimp: " + error + ")");
    // SortByPType removed every mesh: the file has only points and lines.
    if (error.find("No meshes remaining") != std::string::npos) {
      throw SceneError(where + "no triangles (assimp: " + error + ")");
    }
    // assimp catches its own allocation failures and returns their text.
    if (error.find("bad_alloc") != std::string::npos) throw std::bad_alloc();
    // assimp's own check of what its reader produced (ValidateDataStructure).
    if (error.find("Validation failed") != std::string::npos)
      throw SceneError(where +
                       "broken file: it is truncated, or its counts or indices are wrong "
                       "(assimp: " +
                       error + ")");
    // A glTF file that says it is glTF 1.0 goes to assimp's 1.0 reader, which finds no
    // format it knows in a 2.0 layout: say what the file says (the hostile campaign).
    const std::string ext = detail::lowerExtension(path);
    if ((ext == ".gltf" || ext == ".glb") && error.find("No suitable reader") != std::string::npos)
      throw SceneError(where + "cannot read: " + error +
                       " (assimp's glTF 1.0 reader found no glTF 1.0 layout in it: a file that "
                       "says asset.version \"1.0\" or a GLB of version 1 is read as glTF 1.0; "
                       "a glTF 2.0 file must say \"2.0\")");
    throw SceneError(where + "cannot read: " + error);
  }
  // A refused file the reader could do without (an OBJ's mtllib naming /dev/zero, a folder
  // or a pipe) is refused all the same, as the user guide says: the file is not what it
  // claims to be (the import went on without a word: the seventh hostile campaign).
  if (!io->refused().empty())
    throw SceneError(where + "a file the mesh refers to is refused: " + io->refused());
  if (scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string error = importer.GetErrorString();
    // assimp marks a file whose scene graph holds no mesh incomplete, without a word.
    throw SceneError(where + (error.empty() ? std::string("no triangles (no mesh in its scene)")
                                            : "incomplete scene (assimp: " + error + ")"));
  }

  Collector c;
  c.scene = scene;
  c.options = &options;
  try {
    c.walk(*scene->mRootNode, aiMatrix4x4(), 0);
  } catch (const SceneError& e) {
    throw SceneError(where + e.what());
  }
  c.report.duplicateDropped = dropDuplicateTriangles(c.mesh);
  if (c.mesh.triangles.empty()) {
    throw SceneError(
        where + "no triangles" +
        (c.report.degenerateDropped > 0
             ? " (all " + std::to_string(c.report.degenerateDropped) + " were degenerate)"
             : std::string()));
  }
  if (c.mesh.triangles.size() > kMaxTriangles)
    throw SceneError(where + std::to_string(c.mesh.triangles.size()) +
                     " triangles, above the limit of 50 million");
  c.report.triangles = c.mesh.triangles.size();
  c.report.bounds = c.mesh.bounds();
  const Vec3 size = c.report.bounds.size();
  if (const double extent = std::max({size.x, size.y, size.z}); !(extent >= kMinSceneExtent)) {
    std::ostringstream msg;
    msg.precision(3);
    msg << where << "the scene is " << extent << " units across, below the smallest of "
        << kMinSceneExtent << " (user guide, \"Limits\"); scale it up (vtp build --scale, or "
        << "a scenario's \"scene\": {\"scale\": ...})";
    throw SceneError(msg.str());
  }
  if (report != nullptr) {
    *report = c.report;
    // Inputs an output must not replace: what assimp opened, what the file names (named
    // _files.h), and the texture files its materials name.
    report->filesRead = io->opened();
    std::vector<std::string> textures;
    for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
      const aiMaterial* material = scene->mMaterials[m];
      if (material == nullptr) continue;
      for (int type = aiTextureType_NONE; type <= AI_TEXTURE_TYPE_MAX; ++type) {
        const auto t = static_cast<aiTextureType>(type);
        for (unsigned k = 0; k < material->GetTextureCount(t); ++k) {
          aiString file;
          if (material->GetTexture(t, k, &file) == AI_SUCCESS && file.length > 0 &&
              file.data[0] != '*')  // "*N": a texture embedded in the file
            textures.emplace_back(file.C_Str());
        }
      }
    }
    const std::vector<std::string> named = detail::namedFiles(path, textures);
    const std::string self = std::filesystem::weakly_canonical(path, canonicalError).string();
    for (const std::string& f : named)
      if (f != self && std::find(report->filesRead.begin(), report->filesRead.end(), f) ==
                           report->filesRead.end())
        report->filesRead.push_back(f);
  }
  return std::move(c.mesh);
}

// --- Isolation: the import runs in a child process, so a crash, an abort or a stack
// overflow inside assimp (COLLADA with stride 4294967295, 100,000 nested nodes, a PLY whose
// face count trips TriangulateProcess's assert) ends the child, not the caller. The child
// sends the mesh and the report through a pipe, or an error message.

enum class Reply : std::uint8_t { Mesh = 1, Error = 2 };

// The importer's address-space budget (LoadOptions::memoryLimitBytes).
std::uint64_t importBudget(const LoadOptions& options, std::uint64_t fileSize) {
  if (options.memoryLimitBytes > 0) return options.memoryLimitBytes;
  const std::uint64_t budget = (std::uint64_t{2} << 30) + 32 * fileSize;
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return budget;
  const std::uint64_t physical =
      static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
  return std::max<std::uint64_t>(std::uint64_t{1} << 30, std::min(budget, physical / 4 * 3));
}

// The caller's mapped address space (the child inherits it): /proc/self/statm, in bytes.
std::uint64_t mappedBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  return pageSize > 0 ? pages * static_cast<std::uint64_t>(pageSize) : 0;
}

std::string gibibytes(std::uint64_t bytes) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(bytes) / static_cast<double>(std::uint64_t{1} << 30) << " GiB";
  return s.str();
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
bool get(const std::string& in, std::size_t& at, T& v) {
  if (in.size() - at < sizeof v) return false;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return true;
}

std::string encodeReply(const TriangleMesh& mesh, const LoadReport& r) {
  std::string out;
  put(out, Reply::Mesh);
  put(out, static_cast<std::uint64_t>(mesh.vertices.size()));
  put(out, static_cast<std::uint64_t>(mesh.triangles.size()));
  out.append(reinterpret_cast<const char*>(mesh.vertices.data()),
             mesh.vertices.size() * sizeof(Vec3));
  out.append(reinterpret_cast<const char*>(mesh.triangles.data()),
             mesh.triangles.size() * sizeof(mesh.triangles[0]));
  put(out, static_cast<std::uint64_t>(r.triangles));
  put(out, static_cast<std::uint64_t>(r.degenerateDropped));
  put(out, static_cast<std::uint64_t>(r.meshes));
  put(out, static_cast<std::uint64_t>(r.duplicateDropped));
  put(out, static_cast<std::uint64_t>(r.filesRead.size()));
  for (const std::string& f : r.filesRead) {
    put(out, static_cast<std::uint64_t>(f.size()));
    out += f;
  }
  return out;
}

void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void runChild(int fd, const std::string& path, const LoadOptions& options,
                           const std::string& where, std::uint64_t budget) {
  std::string reply;
  int code = 0;
  try {
    LoadReport r;
    const TriangleMesh mesh = importScene(path, options, &r, where);
    reply = encodeReply(mesh, r);
  } catch (const std::bad_alloc&) {
    reply.clear();
    put(reply, Reply::Error);
    reply += where + "the mesh importer (assimp) needed more than its memory limit of " +
             gibibytes(budget) + "; the file's counts are broken (or the mesh is too large)";
    code = 1;
  } catch (const std::exception& e) {
    reply.clear();
    put(reply, Reply::Error);
    reply += e.what();
    code = 1;
  }
  writeAll(fd, reply);
  ::close(fd);
  ::_exit(code);  // no atexit handlers or static destructors of the parent's libraries
}

std::string signalText(int sig) {
  const char* name = ::strsignal(sig);
  return "signal " + std::to_string(sig) + (name != nullptr ? std::string(", ") + name : "");
}

TriangleMesh importIsolated(const std::string& path, const LoadOptions& options, LoadReport* report,
                            const std::string& where, std::uint64_t fileSize) {
  const std::uint64_t budget = importBudget(options, fileSize);
  const std::uint64_t limit = mappedBytes() + budget;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return importScene(path, options, report, where);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return importScene(path, options, report, where);
  }
  if (pid == 0) {
    ::close(fds[0]);
    // A crash in the importer kills the child plainly: the parent's own crash handlers
    // (Qt Test's, a GUI's reporter) must not run in it and print or act as if the parent
    // had crashed.
    for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
      ::signal(sig, SIG_DFL);
    // The child dies with its parent: a `vtp build` killed by its pid left the importer
    // running on its own, without the parent's time limit (the fourth hostile campaign).
    // (The parent may have died before this line: then the child ends now.)
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    if (!kSanitizedBuild) {
      const rlimit lim{limit, limit};
      ::setrlimit(RLIMIT_AS, &lim);
    }
    runChild(fds[1], path, options, where, budget);
  }
  ::close(fds[1]);
  std::string reply;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeoutS);
  bool timedOut = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      if (options.cancel != nullptr && options.cancel->load()) {
        timedOut = true;
        break;
      }
      continue;
    }
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut) {
    if (options.cancel != nullptr && options.cancel->load()) throw SceneError(where + "cancelled");
    throw SceneError(where + "import took longer than " + std::to_string(options.timeoutS) +
                     " s and was stopped");
  }
  if (WIFSIGNALED(status)) {
    throw SceneError(where + "the mesh importer (assimp) crashed on this file (" +
                     signalText(WTERMSIG(status)) + "); the file is broken or not a mesh");
  }
  std::size_t at = 0;
  Reply kind{};
  if (!get(reply, at, kind)) {
    // No result: the child died inside the importer (a sanitizer's handler turns the signal
    // into exit code 1).
    throw SceneError(where + "the mesh importer (assimp) crashed on this file (exit code " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                     " without a result); the file is broken or not a mesh");
  }
  if (kind == Reply::Error) throw SceneError(reply.substr(at));
  std::uint64_t nv = 0, nt = 0;
  TriangleMesh mesh;
  LoadReport r;
  bool ok = kind == Reply::Mesh && get(reply, at, nv) && get(reply, at, nt) &&
            nv <= (reply.size() - at) / sizeof(Vec3) &&
            nt <= (reply.size() - at - nv * sizeof(Vec3)) / sizeof(mesh.triangles[0]);
  if (ok) {
    mesh.vertices.resize(nv);
    mesh.triangles.resize(nt);
    std::memcpy(mesh.vertices.data(), reply.data() + at, nv * sizeof(Vec3));
    at += nv * sizeof(Vec3);
    std::memcpy(mesh.triangles.data(), reply.data() + at, nt * sizeof(mesh.triangles[0]));
    at += nt * sizeof(mesh.triangles[0]);
    std::uint64_t a = 0, b = 0, c = 0, d = 0;
    ok = get(reply, at, a) && get(reply, at, b) && get(reply, at, c) && get(reply, at, d);
    r.triangles = a;
    r.degenerateDropped = b;
    r.meshes = c;
    r.duplicateDropped = d;
    std::uint64_t files = 0;
    ok = ok && get(reply, at, files) && files <= 100000;
    for (std::uint64_t k = 0; ok && k < files; ++k) {
      std::uint64_t size = 0;
      ok = get(reply, at, size) && size <= reply.size() - at;
      if (ok) {
        r.filesRead.push_back(reply.substr(at, size));
        at += size;
      }
    }
  }
  if (!ok) throw SceneError(where + "the mesh importer (assimp) sent a truncated result");
  r.bounds = mesh.bounds();
  if (report != nullptr) *report = r;
  return mesh;
}

}  // namespace

TriangleMesh loadScene(const std::string& path, const LoadOptions& options, LoadReport* report) {
  const std::string where = "scene \"" + path + "\": ";
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw SceneError(where + "scale must be a positive finite number");
  }
  try {
    requireInputFile(path, "scene");
  } catch (const InputError& e) {
    throw SceneError(e.what());
  }
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (size == 0 && !ec) throw SceneError(where + "empty file (0 bytes)");
  if (!ec) detail::checkDeclaredCounts(path, size, where);
  if (options.isolate) return importIsolated(path, options, report, where, ec ? 0 : size);
  try {
    return importScene(path, options, report, where);
  } catch (const std::bad_alloc&) {
    throw SceneError(where +
                     "out of memory while importing; the file's counts are broken (or "
                     "the mesh is too large)");
  }
}

const char* axisName(UpAxis axis) {
  return axis == UpAxis::X ? "x" : (axis == UpAxis::Y ? "y" : "z");
}

}  // namespace vtp
