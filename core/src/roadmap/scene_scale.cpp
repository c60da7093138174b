#include "vtp/roadmap/scene_scale.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vtp/scene/ray_scene.h"
#include "vtp/support/splitmix.h"

namespace vtp {

SceneScale measureSceneScale(const RayScene& scene, const Aabb& domain, std::uint64_t seed,
                             int samples) {
  SceneScale out;
  if (domain.empty() || samples <= 0) return out;
  const double cap = length(domain.size());
  SplitMix64 rng(pairSeed(seed, 0x5ca1eu, 3));
  std::vector<double> clearance;
  clearance.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double x = rng.uniform(), y = rng.uniform(), z = rng.uniform();
    const Vec3 s = domain.size();
    const Vec3 p{domain.lo.x + x * s.x, domain.lo.y + y * s.y, domain.lo.z + z * s.z};
    if (scene.inside(p)) continue;
    clearance.push_back(scene.distanceToGeometry(p, cap));
  }
  out.freeSamples = static_cast<int>(clearance.size());
  if (clearance.empty()) return out;
  const auto mid = clearance.begin() + static_cast<std::ptrdiff_t>(clearance.size() / 2);
  std::nth_element(clearance.begin(), mid, clearance.end());
  out.medianClearance = *mid;
  if (out.medianClearance > 0.0 && std::isfinite(out.medianClearance)) {
    const double decades = std::round(std::log10(out.medianClearance / kReferenceClearance));
    out.unit = std::pow(10.0, std::clamp(decades, -300.0, 300.0));
  }
  return out;
}

const char* lengthUnitName(double unit) {
  return unit == 1.0 ? "m" : "units";
}

const char* perLengthUnitName(double unit) {
  return unit == 1.0 ? "m" : "unit";
}

int lengthDecimals(int digits, double unit) {
  return unit >= 1.0 || !(unit > 0.0) ? digits
                                      : digits + static_cast<int>(std::lround(-std::log10(unit)));
}

}  // namespace vtp
