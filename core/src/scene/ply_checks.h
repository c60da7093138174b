#pragma once
// Checks of a PLY file's header against its data, before assimp reads it (internal to the
// scene loader; see mesh_header_checks.h). assimp 5.2 trusts a PLY header's element counts:
// it loops forever without "end_header", reserves memory for every declared element, and
// reads the lines of one element as another's when a count is too big.

#include <cstdint>
#include <string>

namespace vtp::detail {

// Throws SceneError (message prefixed by `where`) when the header is malformed or its
// counts do not fit the data: ASCII line by line, binary element by element (every face of
// at least 3 vertices within the vertex count, no bytes after the declared elements).
void checkPly(const std::string& path, std::uint64_t fileSize, const std::string& where);

}  // namespace vtp::detail
