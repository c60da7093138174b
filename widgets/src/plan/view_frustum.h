#pragma once
// The camera stage's view frustum: the pyramid a perspective camera sees, as VTK's
// vtkCamera frames it (vertical view angle, up +y, the viewport's aspect).

#include <array>
#include <optional>

#include "vtp/geometry/vec3.h"

namespace vtp {

struct ViewFrustum {
  Vec3 eye;
  // The far rectangle `depth` along the view: bottom left, bottom right, top right, top
  // left as the camera sees them.
  std::array<Vec3, 4> corners;
};

// The frustum of a camera at `eye` looking at `at` with view up +y, a vertical view angle
// in degrees and a width / height aspect, cut `depth` along the view. None where VTK's
// camera has no frame: eye at `at`, a view straight up or down, depth or aspect not > 0.
std::optional<ViewFrustum> viewFrustum(const Vec3& eye, const Vec3& at, double depth,
                                       double viewAngleDegrees, double aspect);

}  // namespace vtp
