#pragma once
// Checks of a PLY or OFF file's header against its data, before assimp reads it (internal to
// the scene loader). assimp 5.2 trusts the element counts of these headers: it loops forever
// on a PLY header without "end_header", reserves memory for every declared element (an OFF
// claiming 1.2e9 faces grew to gigabytes), reads the lines of one element as another's when
// a count is too big, and clamps an OFF face index beyond the vertices to the last vertex.

#include <cstdint>
#include <string>

namespace vtp::detail {

// Throws SceneError (message prefixed by `where`) when the file is PLY by content or OFF by
// extension and its header's counts do not fit its data, or an OFF face names a vertex the
// file does not have. Other files pass unread beyond their first 64 KiB.
void checkDeclaredCounts(const std::string& path, std::uint64_t fileSize, const std::string& where);

}  // namespace vtp::detail
