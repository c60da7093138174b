#pragma once
// Camera controller (SPEC 5): a point moves along the path by arc length with an
// ease-in/ease-out profile over the transition time; the camera follows it with a
// critically damped spring and looks at the focus through a second damped spring.

#include <string>
#include <vector>

#include "vtp/geometry/vec3.h"

namespace vtp {

struct CameraParams {
  double duration = 5.0;        // transition time (s)
  double frameRate = 30.0;      // frames per second
  double positionHalfLife = 0.15;  // spring response (s) of the position
  double lookHalfLife = 0.25;      // spring response (s) of the look-at point
};

struct CameraFrame {
  double t = 0.0;
  Vec3 position;
  Vec3 lookAt;
};

std::vector<CameraFrame> followPath(const std::vector<Vec3>& path, const Vec3& focus,
                                    const CameraParams& params = {});

std::string trajectoryCsv(const std::vector<CameraFrame>& frames);
std::string trajectoryJson(const std::vector<CameraFrame>& frames);

}  // namespace vtp
