#pragma once
// Roadmap: the precomputed structure of SPEC 2 — spheres of free space, the portals where
// they meet, the graph over the portals and the sphere-to-sphere visibility table.

#include <cstdint>
#include <optional>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/disk.h"
#include "vtp/scene/aabb.h"
#include "vtp/visibility/visibility_table.h"

namespace vtp {

// The sampler's default sphere limit (SamplerParams::maxSpheres).
inline constexpr std::uint32_t kDefaultMaxSpheres = 100'000;

struct SamplerParams {
  // Defaults sized for building-scale scenes in metres (scene_scale.h derives them for
  // other units): on willowgarage_office (58 x 49 m) they give about 19k spheres.
  double rMin = 0.25;  // usable balls of smaller radius are rejected
  // When the rejection budget stops the sampler below the coverage target (free space
  // narrower than r_min), it may halve r_min this many times and go on, keeping its balls:
  // the narrow parts get smaller balls. The CLI allows 3 when r_min is a default.
  int rMinHalvings = 0;
  // buildRoadmap throws CoverageShortError when the sampler stops below the target;
  // refuseAtSphereLimit only when it stopped there at its sphere limit (maxSpheres: the
  // visibility table of that many spheres would take minutes).
  bool requireCoverage = false;
  bool refuseAtSphereLimit = false;
  double rMax = 2.0;      // radius cap of the usable balls
  double coverage = 0.9;  // target fraction of the free configuration space (SPEC 2.0)
  std::uint64_t seed = 1;
  int rejectionBudget = 20000;  // stop after this many consecutive rejections
  // A guard against runaway sampling (a scene in other units, a needle-thin domain): the
  // sampler stops here, and a build short of its coverage says to raise r_min or this. Not
  // the table's limit, which is bytes (kDefaultTableBytes); `vtp build --max-spheres`.
  std::uint32_t maxSpheres = kDefaultMaxSpheres;
  // The camera radius rc_b of the configuration space: a sphere whose centre is d from the
  // geometry is used through its usable ball of radius d - rc_b (SPEC 2.0). buildRoadmap
  // sets it from its cameraRadius argument.
  double cameraRadius = 0.0;
  // Margins relative to the domain's diagonal L: radius <= distance to the nearest center
  // - centerEpsilon L, and <= distance to geometry - rc_b - clearanceEpsilon L (so that
  // double rounding of portal centres never brings a path below rc_b).
  double centerEpsilon = 1e-8;
  double clearanceEpsilon = 1e-7;
  std::optional<Aabb> domain;   // default: the scene bounds
  int coverageSamples = 20000;  // Monte Carlo points of the coverage estimate
};

// One step of the `spheres` stage (SPEC 7): the sampler accepted candidate `candidate`
// as sphere `Roadmap::spheres[k]` for the k-th record. Add-only, in insertion order.
struct SphereInsertion {
  std::uint64_t candidate = 0;       // index in the low-discrepancy candidate sequence
  std::uint32_t rejectedBefore = 0;  // candidates rejected since the previous insertion
  float coverageEstimate = 0.0f;     // the stopping estimate after this insertion
};

// Why candidates were rejected, over the whole run.
struct SamplerCounts {
  std::uint64_t candidates = 0;
  std::uint64_t insideSphere = 0;    // inside an existing sphere
  std::uint64_t insideGeometry = 0;  // RayScene::inside
  std::uint64_t tooSmall = 0;        // radius below r_min
  enum class StopReason : std::uint8_t {
    Coverage,
    RejectionBudget,
    MaxSpheres
  } stop = StopReason::Coverage;
};

struct Portal {
  Disk disk;                  // normal points from sphereA to sphereB
  std::uint32_t sphereA = 0;  // the two parent spheres, sphereA < sphereB
  std::uint32_t sphereB = 0;
};

struct GraphEdge {
  std::uint32_t portalA = 0;  // portalA < portalB
  std::uint32_t portalB = 0;
  std::uint32_t sphere = 0;  // the parent sphere both portals share
  double length = 0.0;       // distance between the portal centers
};

// The roadmap lives in the configuration space of a ball of radius cameraRadius (rc_b,
// SPEC 2.0): `spheres` are the usable balls (centre, distance to geometry - rc_b, capped by
// r_max and the nearest centre), so every point in them is at least rc_b from every
// triangle. They are clipped to the domain: a path lives in ball ∩ domain, convex like the
// ball; every centre lies in the domain, so do the portal centres (on the segment of two
// centres) and the coarse path; smoothing moves and attachments are validated against the
// domain (MotionValidator). The free ball around a usable ball, the space the camera's body
// sweeps, is freeBall() below.
struct Roadmap {
  SamplerParams params;
  double cameraRadius = 0.1;  // rc_b: serves every query with rc <= rc_b
  std::uint64_t sceneHash = 0;
  Aabb domain;
  std::vector<Ball> spheres;                // in insertion order
  std::vector<SphereInsertion> insertions;  // one per sphere, same order
  SamplerCounts counts;
  std::vector<Portal> portals;           // sorted by (sphereA, sphereB)
  std::vector<GraphEdge> edges;          // sorted by (sphere, portalA, portalB)
  std::vector<std::uint32_t> component;  // per portal: connected component id (0-based)
  std::uint32_t componentCount = 0;
  double coverage = 0.0;          // independent Monte Carlo estimate
  double stoppingCoverage = 0.0;  // the sampler's own estimate when it stopped
  int visibilityRays = 0;         // K of the table (0: no table)
  int earlyStopRays = 0;          // k0 of the early-stopping rule (0: never)
  VisibilityTable visibility;
};

// The ball the camera's body sweeps while its centre stays in usable ball `usable`: free of
// geometry (the GUI draws it fainter, behind the usable balls).
inline Ball freeBall(const Ball& usable, double cameraRadius) {
  return {usable.center, usable.radius + cameraRadius};
}

}  // namespace vtp
