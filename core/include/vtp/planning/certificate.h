#pragma once
// Certification of a path before it is reported (SPEC 2.0's contract): every point of the
// polyline in the domain and at least rc from every triangle (exact, MotionValidator), and
// at least rc from every obstacle's surface at its time (exact, metrics.h).
// A static failure is a bug of the planner, smoother or camera (the CLI's exit 4); an
// obstacle failure is a bug for the conservative `hull` strategy on a plan at one time, and
// otherwise the known risk of a cheaper strategy or of obstacles that move between replans.
// Thread-safety: a pure function of its arguments.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "vtp/planning/path.h"
#include "vtp/scene/motion_validator.h"

namespace vtp {

struct PathCertificate {
  enum class Verdict { Certified, Static, Domain, Obstacle };
  Verdict verdict = Verdict::Certified;
  double clearanceStatic = 0.0;     // exact smallest distance to the geometry, capped at 2 rc
  double clearanceObstacles = 0.0;  // smallest distance to an obstacle surface; +inf: none
  std::size_t segment = 0;          // the first segment (or point) that failed
  std::string message;              // what failed, with the numbers; empty when certified
  bool certified() const { return verdict == Verdict::Certified; }
};

// times: per vertex (linear in between) or empty (every point at startTime). lengthUnit:
// the scene's (Planner::lengthUnit), for the message's word for lengths (lengthUnitName).
PathCertificate certifyPath(const MotionValidator& validator, std::span<const Vec3> path,
                            const std::vector<Obstacle>& obstacles, std::span<const double> times,
                            double startTime = 0.0, double lengthUnit = 1.0);

// One polyline of a plan to certify: "coarse path", "smoothed path", "camera frames" or
// "flight" (times: per vertex, or empty).
struct PlanPart {
  const char* what = "";
  std::span<const Vec3> path;
  std::span<const double> times;
};

// The verdict on everything a plan reports, as the CLI and the GUI give it.
struct PlanVerdict {
  enum class Status { Ok, ObstacleHit, InternalError };
  Status status = Status::Ok;
  std::string reason;               // empty when Ok: what failed, with the numbers
  double clearanceStatic = 0.0;     // smallest over the parts
  double clearanceObstacles = 0.0;  // +inf without obstacles
};

// Certifies every part. A static or domain failure is InternalError (a bug); an obstacle
// failure is InternalError for a conservative plan at one time (hull; in a flight, the parts
// without times, planned at time 0) and ObstacleHit otherwise (the reason says why: a
// cheaper strategy or an obstacle that moved between replans).
PlanVerdict certifyPlan(const MotionValidator& validator, std::span<const PlanPart> parts,
                        const std::vector<Obstacle>& obstacles, bool conservative, bool flight,
                        const std::string& strategyName, double lengthUnit = 1.0);

}  // namespace vtp
