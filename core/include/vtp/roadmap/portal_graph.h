#pragma once
// Portals (SPEC 2.2), the portal graph (2.3) and its connected components.
// Robustness: naive floating point.

#include <cstdint>
#include <optional>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/roadmap/roadmap.h"

namespace vtp {

// The circle where the spheres' surfaces meet: center on the line of centers, normal
// from a to b, radius by Pythagoras. Empty when the balls do not overlap, are concentric,
// or one lies inside the other (the surfaces do not meet).
std::optional<Disk> intersectionCircle(const Ball& a, const Ball& b);

// Every portal of radius >= minPortalRadius, sorted by (sphereA, sphereB) (buildRoadmap: 0, every
// meeting of two usable balls). Neighbours are
// found with one grid per radius level (powers of two), so the cost is about linear in
// the number of overlapping pairs even when radii span orders of magnitude.
std::vector<Portal> computePortals(const std::vector<Ball>& spheres, double minPortalRadius);

// Edges between portals that share a parent sphere, sorted by (sphere, portalA, portalB).
std::vector<GraphEdge> computeEdges(const std::vector<Ball>& spheres,
                                    const std::vector<Portal>& portals);

// Union-find over the edges; ids are 0-based, numbered by their smallest portal index.
// Returns the number of components; component[p] is portal p's id.
std::uint32_t connectedComponents(std::size_t portalCount, const std::vector<GraphEdge>& edges,
                                  std::vector<std::uint32_t>& component);

}  // namespace vtp
