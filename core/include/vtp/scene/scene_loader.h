#pragma once
// Loading static geometry with assimp (every format it reads: OBJ, PLY, STL, OFF,
// glTF/GLB, COLLADA, FBX, ...) into one triangle soup (SPEC 1).
// - Node transforms are multiplied down the node tree, so instanced meshes appear once per
//   instance; a mirroring transform (negative determinant) has its windings swapped so
//   outward faces stay outward.
// - The file's unit and up axis as assimp applies them: COLLADA <unit> and <up_axis>
//   (Gazebo's Z-up files come out Y-up), FBX converted to metres. World up is +Y.
// - Then the user's up axis (rotated to +Y), then the user's scale.
// - Points and lines are ignored; degenerate triangles (repeated corners, or area <= 1e-12
//   x the longest edge squared) are dropped and counted. A corrupt face is refused, not
//   dropped: a corner index beyond the mesh's vertices, or a corner that is not finite or
//   lies beyond the coordinate limit (1e9) after the transforms and the scale.
// - Only the vertices of kept triangles are kept (bounds are the triangles' bounds).
// - Untrusted files: assimp is not hardened against hostile input, so the import runs in a
//   child process (LoadOptions::isolate). A crash, abort or stack overflow inside assimp
//   ends the child and is reported as a SceneError naming the file and the signal; an
//   import longer than LoadOptions::timeoutS is stopped, and one that needs more address
//   space than LoadOptions::memoryLimitBytes is stopped by the kernel (RLIMIT_AS).
// - PLY and OFF headers are checked against the data before assimp reads them (assimp
//   reserves memory for every declared element): an ASCII file must have a line per
//   declared element, a binary PLY the bytes its declared elements need at least.
// Thread-safety: loadScene may run on several threads at once (one assimp importer per call).

#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtp/scene/triangle_mesh.h"

namespace vtp {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class UpAxis { X, Y, Z };
// "x", "y" or "z".
const char* axisName(UpAxis axis);

struct LoadOptions {
  double scale = 1.0;  // applied after the file's own unit
  // The axis that is up in the geometry as assimp delivers it, when the file's own up axis
  // is wrong or missing (e.g. hospital_floor1_walls.dae needs Z); rotated to +Y. Unset: +Y.
  std::optional<UpAxis> up;
  bool isolate = true;                        // import in a child process (false: in this process)
  double timeoutS = 600.0;                    // of the isolated import
  const std::atomic<bool>* cancel = nullptr;  // polled once a second by an isolated import
  // Address space the isolated importer may add to the caller's; 0: 2 GiB + 32 x the
  // file's size, at most three quarters of the machine's memory. Not applied in builds
  // with a sanitizer (their shadow memory needs terabytes of address space).
  std::uint64_t memoryLimitBytes = 0;
};

struct LoadReport {
  std::size_t triangles = 0;          // kept
  std::size_t degenerateDropped = 0;  // zero-area or non-finite triangles
  // Copies of a kept triangle (the same three corners in the same turn, e.g. an instanced
  // node placed twice at one spot): a coincident copy adds nothing a ray or a distance can
  // tell, and 100,000 of them made every ray test them all (a build that never ended).
  std::size_t duplicateDropped = 0;
  std::size_t meshes = 0;  // mesh instances visited (after instancing)
  Aabb bounds;             // of the kept triangles, in world units
  // The other files the import read (a glTF's buffers, an OBJ's mtllib), canonical: inputs
  // too, which no output may replace.
  std::vector<std::string> filesRead;
};

// Throws SceneError naming the file and what is wrong: not found, a folder, pipe or device,
// empty (0 bytes), unreadable or broken (assimp's message included), a header whose counts
// the data cannot hold, a corrupt face, the importer crashed, ran out of its memory limit
// or timed out, no triangles. A PLY file without "end_header" is refused before assimp
// reads it (assimp 5.2 loops forever on it).
TriangleMesh loadScene(const std::string& path, const LoadOptions& options = {},
                       LoadReport* report = nullptr);

}  // namespace vtp
