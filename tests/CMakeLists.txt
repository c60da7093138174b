find_package(GTest REQUIRED)
include(GoogleTest)

# vtp_add_test(NAME SOURCES... LABELS l... LIBS t...): one GoogleTest executable whose
# tests are discovered and labelled.
function(vtp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main vtp_warnings)
  # A list inside PROPERTIES must keep its semicolons through gtest_discover_tests.
  string(REPLACE ";" "\\;" labels "${ARG_LABELS}")
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${labels}"
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
if(VTP_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
add_subdirectory(cli)
# The installed package; not in sanitizer builds (the consumer is built without them).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_subdirectory(package)
endif()
if(VTP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
