#include "vtp/scene/triangle_mesh.h"

#include <bit>

namespace vtp {

namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void fnv(std::uint64_t& h, std::uint64_t word) {
  // Little-endian byte order whatever the host, so the hash is portable.
  for (int i = 0; i < 8; ++i) {
    h ^= (word >> (8 * i)) & 0xffu;
    h *= kFnvPrime;
  }
}

}  // namespace

Aabb TriangleMesh::bounds() const {
  Aabb box;
  for (const Vec3& v : vertices)
    box.extend(v);
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

std::uint64_t TriangleMesh::hash() const {
  std::uint64_t h = kFnvOffset;
  fnv(h, vertices.size());
  for (const Vec3& v : vertices) {
    // +0.0 and -0.0 hash alike.
    fnv(h, std::bit_cast<std::uint64_t>(v.x + 0.0));
    fnv(h, std::bit_cast<std::uint64_t>(v.y + 0.0));
    fnv(h, std::bit_cast<std::uint64_t>(v.z + 0.0));
  }
  fnv(h, triangles.size());
  for (const auto& t : triangles) {
    fnv(h, t[0]);
    fnv(h, t[1]);
    fnv(h, t[2]);
  }
  return h;
}

}  // namespace vtp
