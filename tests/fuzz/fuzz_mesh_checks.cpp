// libFuzzer harness: the checks that run in vtp's own process before assimp reads a mesh
// (core/src/scene: mesh_header_checks.h with the glTF, PLY, OBJ, STL, OFF and COLLADA checks,
// and named_files.h), on arbitrary bytes written to a file whose extension the first byte
// picks. Unlike the import, which runs in a child process, these parse untrusted bytes in
// the caller: a crash, a hang or a sanitizer report here is vtp's own. A SceneError is the
// expected answer to a broken file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "scene/mesh_header_checks.h"
#include "scene/named_files.h"
#include "vtp/scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".obj", ".ply", ".stl", ".off", ".dae", ".gltf", ".glb"};
  const std::string path =
      "/tmp/vtp_fuzz_checks_" + std::to_string(::getpid()) + kExtensions[data[0] % 7];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    vtp::detail::checkDeclaredCounts(path, size - 1, "");
  } catch (const vtp::SceneError&) {
  }
  (void)vtp::detail::namedFiles(path);
  ::unlink(path.c_str());
  return 0;
}
