#pragma once
// Checks of a glTF 2.0 file's JSON (a .gltf, or a .glb's JSON chunk) against the layout rules
// of the glTF specification, before assimp reads it (internal to the scene loader). assimp
// 5.2 reads a vertex accessor through any bufferView byteStride: a stride of 4 for float
// positions (12-byte elements) read overlapping bytes as vertices and built a roadmap of
// garbage that exited 0 (the sixth hostile campaign).

#include <cstdint>
#include <string>

namespace vtp::detail {

// Throws SceneError (message prefixed by `where`) when the file is glTF (by extension, or
// by the .glb magic "glTF") and one of its mesh primitives' accessors breaks a rule the
// Khronos validator reports as an error: a bufferView byteStride outside 4 to 252, not a
// multiple of 4, or smaller than the accessor's element; an accessor that does not fit its
// bufferView, or a bufferView its buffer; an unknown componentType or type; POSITION not
// VEC3; indices not unsigned SCALAR or read through a byteStride; a reference to an
// accessor, bufferView or buffer the file does not have. Other files pass unread.
void checkGltf(const std::string& path, std::uint64_t fileSize, const std::string& where);

}  // namespace vtp::detail
