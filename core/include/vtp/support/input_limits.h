#pragma once
// The documented limits of every input (README, "Limits"), checked where the input is read,
// so a value beyond them is refused with the file and the field named instead of reaching
// arithmetic that cannot answer (Embree's float rays assert beyond about 1.8e18; double
// predicates lose every digit of a gap at 1e155 from the origin).

#include <cfloat>
#include <cstdint>

namespace vtp {

// Any coordinate of a point, centre or vertex, and any radius or length, in scene units.
inline constexpr double kMaxCoordinate = 1e9;
// A non-zero number of smaller magnitude is subnormal: refused (write 0).
inline constexpr double kMinNormalNumber = DBL_MIN;
// The weight alpha of SPEC 3 (above it, cost sums overflow to infinity).
inline constexpr double kMaxAlpha = 1e6;
// Seconds of `vtp plan --time` and `--duration` (one hour).
inline constexpr double kMaxPlayTime = 3600.0;
// The smallest scene, by the longest side of its bounding box: below about 1e-13 the
// inside test of the sampler failed (a closed box scaled by 1e-14 got spheres inside its
// solid; the fourth hostile campaign). A millionth keeps seven orders of magnitude clear.
inline constexpr double kMinSceneExtent = 1e-6;
// Triangles of a mesh (about 3 GiB of mesh and BVH).
inline constexpr std::uint64_t kMaxTriangles = 50'000'000;
// Pixels of a PNG image (8K UHD is 33.2 million) and pixels per side.
inline constexpr std::uint64_t kMaxImagePixels = 40'000'000;
inline constexpr std::uint32_t kMaxImageSide = 16384;

}  // namespace vtp
