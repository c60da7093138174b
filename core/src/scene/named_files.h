#pragma once
// The files a mesh file names besides itself (internal to the scene loader): an OBJ's
// material libraries and their texture maps, a glTF's buffers and images, a COLLADA file's
// images. assimp opens only some of them (an OBJ's first material library, the glTF buffers
// a mesh reads), and those it opens are inputs already; the others were not, so `vtp build
// scene.obj --out wall.jpg` replaced a texture of the scene with a roadmap (the seventh
// hostile campaign).

#include <string>
#include <vector>

namespace vtp::detail {

// The paths (resolved against the mesh's folder, made canonical) that the mesh file at
// `path` names, whether or not they exist, and those of `alsoNamed` (names as a file writes
// them, such as its materials' texture files, resolved the same way). Reads at most the
// first 256 MiB of the file and of each material library.
std::vector<std::string> namedFiles(const std::string& path,
                                    const std::vector<std::string>& alsoNamed = {});

}  // namespace vtp::detail
