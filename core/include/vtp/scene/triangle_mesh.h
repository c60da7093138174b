#pragma once
// TriangleMesh: the static geometry as one triangle soup in world units (SPEC 1).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vtp/scene/aabb.h"

namespace vtp {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  Aabb bounds() const;
  // Appends another mesh (vertex indices shifted).
  void append(const TriangleMesh& other);
  // FNV-1a 64-bit hash of the vertex coordinates and indices: the roadmap file's scene hash.
  std::uint64_t hash() const;
};

}  // namespace vtp
