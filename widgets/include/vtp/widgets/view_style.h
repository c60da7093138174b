#pragma once
// The views' style, one for the whole process: a text scale and a high-contrast background
// for a projector (the GUI's View > Presentation mode). Every view reads it when it lays
// out its texts and when it renders; use from the GUI thread.

namespace vtp {

struct ViewStyle {
  double textScale = 1.0;     // times the size the texts have for the window's size
  bool highContrast = false;  // a black background instead of the dark gradient
};

void setViewStyle(const ViewStyle& style);
const ViewStyle& viewStyle();

}  // namespace vtp
