#pragma once
// What refused a whole smoothing move (SmoothingRecord::Step::refused), in words: in full for
// Explain, or briefly for the smoothing stage's step line. One switch, so the two cannot
// name different rules.

#include <string>

#include "vtp/smoothing/smoother.h"

namespace vtp {

inline std::string refusalText(SmoothingRecord::Step::Refusal r, bool brief = false) {
  using R = SmoothingRecord::Step::Refusal;
  switch (r) {
    case R::Texel:
      return brief ? "its texel does not see the focus"
                   : "the new point's texel of the occlusion map does not see the focus";
    case R::Obstacle:
      return brief ? "deeper into an obstacle"
                   : "a new segment would go deeper into an obstacle inflated by rc";
    case R::Shadow:
      return brief ? "more length in the shadows"
                   : "the new segments would spend more length in the shadow frusta";
    case R::Clearance:
      return brief ? "closer than rc to a wall, or out of the domain"
                   : "a new segment would come closer than rc to a wall, or leave the domain";
    case R::None:
      break;
  }
  return brief ? "" : "no rule (the record says nothing refused it)";
}

}  // namespace vtp
