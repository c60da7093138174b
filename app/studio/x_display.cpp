#include "x_display.h"

#include <X11/Xlib.h>

#include <cstdlib>

namespace vtp::studio {

std::string xDisplayProblem() {
  const std::string fix =
      "run under xvfb-run -a -s \"-screen 0 1280x1024x24\" (Debian's VTK has no EGL or OSMesa)";
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    return "rendering needs an X server and DISPLAY is not set; " + fix;
  ::Display* d = XOpenDisplay(nullptr);
  if (d == nullptr)
    return "rendering needs an X server and none can be reached at DISPLAY=" +
           std::string(display) + " (none answers there, or it refuses this user); " + fix;
  XCloseDisplay(d);
  return {};
}

}  // namespace vtp::studio
