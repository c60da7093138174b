cmake_minimum_required(VERSION 3.24)
# C is required: Debian's VTK 9.1 config needs MPI::MPI_C.
project(vtp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VTP_BUILD_TESTS "Build the test suite" ON)
option(VTP_BUILD_GUI "Build widgets/ and the vtp-studio GUI" ON)
option(VTP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VTP_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(VTP_FUZZ "Build the libFuzzer harnesses (clang; the asan preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VtpWarnings)

find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
if(VTP_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(VTP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VTP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
