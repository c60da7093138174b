#pragma once
// Recording helper for the thesis procedures: a no-op when no trace is wanted, so the
// instrumented code path costs one branch per step in the fast case.

#include <cstdio>
#include <string>

#include "vtp/geometry/oblique_cone.h"

namespace vtp::detail {

class TraceRecorder {
 public:
  explicit TraceRecorder(ThesisTrace* trace) : trace_(trace) {}

  bool active() const { return trace_ != nullptr; }

  // Starts step `number`; later calls add to it.
  void begin(int number, const char* title) {
    if (trace_) trace_->push_back(ThesisStep{number, title, false, false, {}, {}, {}, {}, {}, {}});
  }
  void point(const Vec3& p, const char* name) {
    if (!trace_) return;
    trace_->back().points.push_back(p);
    trace_->back().pointNames.emplace_back(name);
  }
  void ball(const Ball& b) {
    if (trace_) trace_->back().balls.push_back(b);
  }
  void disk(const Disk& d) {
    if (trace_) trace_->back().disks.push_back(d);
  }
  void segment(const Vec3& a, const Vec3& b) {
    if (trace_) {
      trace_->back().segmentEnds.push_back(a);
      trace_->back().segmentEnds.push_back(b);
    }
  }
  // The step's numbers in words; `text` is called only when a trace is recorded.
  template <class F>
  void why(F&& text) {
    if (trace_) trace_->back().why = text();
  }
  // Marks the current step as the deciding one and returns the verdict.
  ThesisVerdict decide(int step, bool result, int region = 0) {
    if (trace_) {
      trace_->back().decided = true;
      trace_->back().result = result;
    }
    return {result, step, region};
  }

 private:
  ThesisTrace* trace_;
};

// A number for a trace's words: 4 significant digits.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// "a <= b" or "a > b" with both numbers, for a comparison that decided something.
inline std::string compared(double a, const char* aName, double b, const char* bName) {
  return std::string(aName) + " = " + num(a) + (a <= b ? " <= " : " > ") + bName + " = " + num(b);
}

// Plane cut of a ball by a disk's plane as a disk (radius 0 when the plane misses).
inline Disk planeCut(const Disk& plane, const Ball& b) {
  const double h = planeOffset(plane, b.center);
  const double r2 = b.radius * b.radius - h * h;
  return {b.center - plane.normal * h, plane.normal, r2 > 0.0 ? std::sqrt(r2) : 0.0};
}

}  // namespace vtp::detail
