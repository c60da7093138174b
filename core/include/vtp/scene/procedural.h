#pragma once
// The project's built-in scenes (datasets/README.md): deterministic functions of a seed.
// Each is the boundary of a union of axis-aligned boxes, meshed as one closed, outward
// oriented surface with no internal or coincident faces, so RayScene::inside() is exact
// away from the surface. Units are metres, +Y is up, the floor's top is at y = 0.
// Pure functions: safe to call from any number of threads.

#include <cstdint>
#include <string>
#include <vector>

#include "vtp/scene/triangle_mesh.h"

namespace vtp {

// "city", "maze", "pillars", "rooms" (sorted).
std::vector<std::string> proceduralSceneNames();

// Throws SceneError for an unknown name (the message lists the known ones).
TriangleMesh makeProceduralScene(const std::string& name, std::uint64_t seed);

// A box of a procedural scene, as the generators produce it before meshing.
struct SolidBox {
  Vec3 lo;
  Vec3 hi;
};

// The generator's boxes (possibly overlapping) before meshing; for tests and the GUI.
std::vector<SolidBox> proceduralSceneBoxes(const std::string& name, std::uint64_t seed);

// The boundary of the union of boxes as a closed, outward-oriented triangle mesh. Box
// bounds are snapped to a 1 mm grid first; coplanar faces are merged into rectangles.
TriangleMesh meshBoxUnion(const std::vector<SolidBox>& boxes);

}  // namespace vtp
