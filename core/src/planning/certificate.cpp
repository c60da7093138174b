#include "vtp/planning/certificate.h"

#include <limits>
#include <sstream>

#include "vtp/planning/metrics.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {
namespace {

std::string pointText(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return s.str();
}

}  // namespace

PathCertificate certifyPath(const MotionValidator& v, std::span<const Vec3> path,
                            const std::vector<Obstacle>& obstacles, std::span<const double> times,
                            double startTime, double lengthUnit) {
  PathCertificate c;
  const char* units = lengthUnitName(lengthUnit);
  const double rc = v.cameraRadius();
  c.clearanceStatic = v.cap();
  c.clearanceObstacles = std::numeric_limits<double>::infinity();
  if (path.empty()) return c;
  std::ostringstream m;
  m.precision(9);
  // Domain and static clearance, segment by segment (one point: the point).
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!v.domain().contains(path[i]) || !isFinite(path[i])) {
      c.verdict = PathCertificate::Verdict::Domain;
      c.segment = i;
      m << "path point " << i << ' ' << pointText(path[i]) << " is outside the domain "
        << pointText(v.domain().lo) << " to " << pointText(v.domain().hi);
      c.message = m.str();
      return c;
    }
  }
  const std::size_t segments = path.size() == 1 ? 1 : path.size() - 1;
  double failedAt = 0.0;  // the first failing segment's own clearance
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec3& a = path[i];
    const Vec3& b = path.size() == 1 ? path[0] : path[i + 1];
    const double d = v.segmentClearance(a, b);
    if (d < c.clearanceStatic) c.clearanceStatic = d;
    if (c.certified() && !v.keeps(d)) {
      c.verdict = PathCertificate::Verdict::Static;
      c.segment = i;
      failedAt = d;
    }
  }
  if (!c.certified()) {
    m << "segment " << c.segment << " of the path comes " << failedAt << ' ' << units
      << " from the geometry, closer than the camera radius " << rc << ' ' << units
      << " (the closest segment: " << c.clearanceStatic << ' ' << units << ')';
    c.message = m.str();
    return c;
  }
  // Obstacles: the camera's ball stays outside every obstacle's ball. A relative 1e-12 of
  // the domain absorbs the rounding between the planner's tests and this exact measure.
  c.clearanceObstacles = obstacleClearance(path, obstacles, times, startTime);
  const double slack = 1e-12 * length(v.domain().size());
  if (c.clearanceObstacles < rc - slack) {
    c.verdict = PathCertificate::Verdict::Obstacle;
    m << "the path comes " << c.clearanceObstacles << ' ' << units
      << " from an obstacle's surface, closer than the camera radius " << rc << ' ' << units;
    c.message = m.str();
  }
  return c;
}

PlanVerdict certifyPlan(const MotionValidator& validator, std::span<const PlanPart> parts,
                        const std::vector<Obstacle>& obstacles, bool conservative, bool flight,
                        const std::string& strategyName, double lengthUnit) {
  PlanVerdict v;
  v.clearanceStatic = std::numeric_limits<double>::infinity();
  v.clearanceObstacles = std::numeric_limits<double>::infinity();
  for (const PlanPart& part : parts) {
    const PathCertificate c =
        certifyPath(validator, part.path, obstacles, part.times, 0.0, lengthUnit);
    v.clearanceStatic = std::min(v.clearanceStatic, c.clearanceStatic);
    v.clearanceObstacles = std::min(v.clearanceObstacles, c.clearanceObstacles);
    if (c.certified() || v.status == PlanVerdict::Status::InternalError) continue;
    const bool obstacle = c.verdict == PathCertificate::Verdict::Obstacle;
    // A part without times was planned at one time (a flight's first coarse path too): there
    // a conservative strategy's path meeting an obstacle is a bug, whatever follows.
    const bool atOneTime = !flight || part.times.empty();
    if (!obstacle || (conservative && atOneTime)) {
      v.status = PlanVerdict::Status::InternalError;
      v.reason = std::string("internal error: the ") + part.what +
                 " failed its certification: " + c.message +
                 " (a bug: please report it with the scenario)";
    } else if (v.status == PlanVerdict::Status::Ok) {
      v.status = PlanVerdict::Status::ObstacleHit;
      v.reason = std::string("the ") + part.what + " meets an obstacle: " + c.message +
                 (!atOneTime ? " (an obstacle moved into the camera between replans)"
                             : " (strategy " + strategyName + " is not conservative; hull is)");
    }
  }
  return v;
}

}  // namespace vtp
