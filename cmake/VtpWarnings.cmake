# One INTERFACE target carries the warning flags; every project target links it.
# -Wnull-dereference is left out: GCC 12 at -O2/-O3 reports it inside libstdc++'s
# streambuf for ordinary stream code (false positives with -Werror).
add_library(vtp_warnings INTERFACE)
target_compile_options(vtp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  -Wimplicit-fallthrough)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O2 (GCC bug
# 105329, a false positive); keep it a warning there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(vtp_warnings INTERFACE -Wno-error=restrict)
endif()
if(VTP_WARNINGS_AS_ERRORS)
  target_compile_options(vtp_warnings INTERFACE -Werror)
endif()
