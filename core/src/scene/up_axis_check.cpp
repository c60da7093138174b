// sidewaysFloorPlan (up_axis_check.h).

#include "vtp/scene/up_axis_check.h"

namespace vtp {

std::optional<SidewaysPlan> sidewaysFloorPlan(const Aabb& bounds) {
  if (bounds.empty()) return std::nullopt;
  const Vec3 e = bounds.size();
  // A floor plan on its side: its real height (the thinner of x and z) far below both its
  // real length and width (y and the other one); a tower or a single wall is not one.
  const bool zThin = e.z <= e.x;
  const double thin = zThin ? e.z : e.x, wide = zThin ? e.x : e.z;
  if (!(thin > 0.0) || !(e.y >= 8.0 * thin) || !(wide >= 3.0 * thin) || !(e.y >= 0.5 * wide))
    return std::nullopt;
  return SidewaysPlan{e.y, thin, zThin ? UpAxis::Z : UpAxis::X};
}

}  // namespace vtp
