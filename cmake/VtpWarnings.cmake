# One INTERFACE target carries the warning flags; every project target links it.
add_library(vtp_warnings INTERFACE)
target_compile_options(vtp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wimplicit-fallthrough)
if(VTP_WARNINGS_AS_ERRORS)
  target_compile_options(vtp_warnings INTERFACE -Werror)
endif()
