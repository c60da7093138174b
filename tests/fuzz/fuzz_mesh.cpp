// libFuzzer harness: mesh import (scene/scene_loader.h) on arbitrary bytes, written to a
// file whose extension the first byte picks (OBJ, PLY, STL, OFF, COLLADA). The import runs
// in a child process, as for users: assimp's own crashes end the child and come back as a
// SceneError; what must never happen is a crash or a sanitizer report in this process, or
// a mesh outside the documented limits.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "vtp/scene/scene_loader.h"
#include "vtp/support/input_limits.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".obj", ".ply", ".stl", ".off", ".dae"};
  const std::string path =
      "/tmp/vtp_fuzz_mesh_" + std::to_string(::getpid()) + kExtensions[data[0] % 5];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    vtp::LoadOptions options;
    options.timeoutS = 20.0;
    const vtp::TriangleMesh mesh = vtp::loadScene(path, options);
    if (mesh.triangles.empty()) std::abort();
    for (const auto& t : mesh.triangles)
      for (const std::uint32_t v : t)
        if (v >= mesh.vertices.size()) std::abort();
    for (const vtp::Vec3& v : mesh.vertices)
      if (!(std::abs(v.x) <= vtp::kMaxCoordinate && std::abs(v.y) <= vtp::kMaxCoordinate &&
            std::abs(v.z) <= vtp::kMaxCoordinate))
        std::abort();
  } catch (const vtp::SceneError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
