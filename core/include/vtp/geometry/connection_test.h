#pragma once
// ConnectionTest: does an obstacle ball meet an edge's connection volume? The five
// strategies of SPEC 3.2 behind one small interface. Stateless and thread-safe: every
// function here is a pure function of its arguments.

#include <optional>
#include <string_view>
#include <variant>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/ccc.h"
#include "vtp/geometry/disk.h"
#include "vtp/geometry/oblique_cone.h"
#include "vtp/geometry/segment.h"

namespace vtp {

enum class Strategy { Thesis, Regions13, Hull, Sphere, Segment };
inline constexpr Strategy kAllStrategies[] = {Strategy::Thesis, Strategy::Regions13, Strategy::Hull,
                                              Strategy::Sphere, Strategy::Segment};

std::string_view name(Strategy s);
std::optional<Strategy> strategyFromName(std::string_view name);

// The three connection kinds (thesis 3.1).
struct PointPoint {
  Vec3 a;
  Vec3 b;
};
struct PointCircle {
  Vec3 a;
  Disk b;
};
struct CircleCircle {
  Disk a;
  Disk b;
};
using Connection = std::variant<PointPoint, PointCircle, CircleCircle>;

std::string_view kindName(const Connection& c);
// The node-to-node segment: the points and the disks' centers.
Segment nodeSegment(const Connection& c);
// A ball containing the whole connection volume.
Ball boundingBall(const Connection& c);

struct TestResult {
  bool intersects = false;
  int step = 0;      // thesis only: the deciding step
  int region = 0;    // thesis only: region found at step 8 (0 when not reached)
  double gap = 0.0;  // hull only, when asked: ball surface to volume, 0 when they meet
};

// Tests the ball (already inflated by the camera radius) against the connection's volume
// under strategy s. `parent` is the edge's parent sphere, needed by Strategy::Sphere
// (which answers false without one). Every strategy first rejects by bounding balls.
TestResult test(Strategy s, const Connection& c, const Ball& ball,
                const std::optional<Ball>& parent = std::nullopt, bool wantGap = false,
                ThesisTrace* trace = nullptr);

}  // namespace vtp
