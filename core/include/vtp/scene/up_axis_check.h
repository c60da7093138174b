#pragma once
// Whether a loaded mesh looks like a floor plan standing on its side (SPEC 1: world up is
// +Y): far thinner along x or z than along y and the other one, as when the file names the
// wrong up axis (hospital_floor1_walls.dae says Y_UP; its walls stand along Z). A tower, a
// single wall and a floor plan lying flat are not. The front ends say it in their words:
// `vtp build` with the scenario option that turns the mesh, vtp-studio with a button.
// Thread-safety: a pure function.

#include <optional>

#include "vtp/scene/aabb.h"
#include "vtp/scene/scene_loader.h"

namespace vtp {

struct SidewaysPlan {
  double height = 0.0;      // the extent along +Y, the world's up axis
  double thin = 0.0;        // the extent along `axis`: the plan's real height
  UpAxis axis = UpAxis::Z;  // X or Z: the axis that is likely up (LoadOptions::up)
};

// Empty for an empty box or a plausible scene.
std::optional<SidewaysPlan> sidewaysFloorPlan(const Aabb& bounds);

}  // namespace vtp
