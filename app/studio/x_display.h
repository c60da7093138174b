#pragma once
// Whether an X server answers at $DISPLAY. Debian's VTK renders through X only, and an
// unreachable one (DISPLAY=:99 with no server) aborted vtp-studio with SIGABRT inside VTK
// or Qt (the ninth hostile campaign). Its own translation unit: Xlib's macros (None,
// Status, Bool) stay out of the rest.

#include <string>

namespace vtp::studio {

// Empty when XOpenDisplay connects to $DISPLAY, else why not (DISPLAY unset or empty, or
// naming a server that does not answer), with the way out.
std::string xDisplayProblem();

}  // namespace vtp::studio
