#include "vtp/widgets/view_style.h"

namespace vtp {
namespace {

ViewStyle& current() {
  static ViewStyle style;
  return style;
}

}  // namespace

void setViewStyle(const ViewStyle& style) {
  current() = style;
}

const ViewStyle& viewStyle() {
  return current();
}

}  // namespace vtp
