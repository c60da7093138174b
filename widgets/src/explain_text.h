#pragma once
// The Explain texts' number and name formats, shared by explain.cpp (the roadmap stages and
// the panel's HTML) and explain_plan.cpp (the plan stages). Private to widgets/.

#include <cstdint>
#include <string>

#include "view_text.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/widgets/plan_view.h"

namespace vtp::explain_text {

// 3 decimals, as the views print lengths.
inline std::string num(double v, int digits = 3) {
  return view_text::fixed(v, digits);
}

// Lengths and points in the scene's unit: lengthShift more decimals where the unit is below
// 1 (lengthDecimals), set for the explanation being written (LengthShift).
inline int lengthShift = 0;

struct LengthShift {
  explicit LengthShift(double unit) { lengthShift = lengthDecimals(0, unit); }
  ~LengthShift() { lengthShift = 0; }
};

inline std::string len(double v, int digits = 3) {
  return view_text::fixed(v, digits + lengthShift);
}

inline std::string point(const Vec3& p) {
  return view_text::vec(p, 2 + lengthShift);
}

inline std::string nodeName(const PlanRecords& plan, std::uint32_t v) {
  if (v == plan.search.startNode) return "the start";
  if (v == plan.search.goalNode) return "the goal";
  return "portal " + std::to_string(v);
}

inline std::string html(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '&')
      out += "&amp;";
    else
      out += ch;
  }
  return out;
}

}  // namespace vtp::explain_text
