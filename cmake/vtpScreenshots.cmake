# vtp_add_screenshot_suite(NAME MANIFEST file BASELINES dir [OUTPUT_DIR dir] [LABELS l...])
#
# Screenshot regression tests from a shot manifest (docs/testing.md, "Screenshot suites"),
# for this project and for yours (installed with the package: find_package(vtp) defines
# it). Adds to CTest:
#   NAME.render   vtp-studio --shots MANIFEST --out OUTPUT_DIR: every shot in one process
#                 (the fixture the others need; retried once when the X server refuses)
#   NAME.<shot>   vtp compare OUTPUT_DIR/<shot>.png BASELINES/<shot>.png with the shot's
#                 "bound": the pixels and the text sidecar; on failure the changed regions,
#                 the text differences and OUTPUT_DIR/<shot>.diff.png
#   NAME.report   vtp compare-dir BASELINES OUTPUT_DIR --report OUTPUT_DIR/report.html
# Needs an X server: run ctest under xvfb-run -a -s "-screen 0 1280x1024x24".
# Executables: VTP_STUDIO_EXECUTABLE and VTP_EXECUTABLE (set by find_package(vtp); inside
# the vtp build they default to its targets). After a reviewed change:
#   vtp compare-dir BASELINES OUTPUT_DIR --update

set(VTP_SHOTS_RUNNER "${CMAKE_CURRENT_LIST_DIR}/vtpRunShots.cmake")

function(vtp_add_screenshot_suite NAME)
  cmake_parse_arguments(ARG "" "MANIFEST;BASELINES;OUTPUT_DIR" "LABELS" ${ARGN})
  if(NOT ARG_MANIFEST OR NOT ARG_BASELINES)
    message(FATAL_ERROR "vtp_add_screenshot_suite(${NAME}): MANIFEST and BASELINES are required")
  endif()
  get_filename_component(manifest "${ARG_MANIFEST}" ABSOLUTE)
  get_filename_component(baselines "${ARG_BASELINES}" ABSOLUTE)
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${NAME}")
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS screenshot)
  endif()
  set(studio "${VTP_STUDIO_EXECUTABLE}")
  set(vtp "${VTP_EXECUTABLE}")
  if(NOT studio AND TARGET vtp-studio)
    set(studio "$<TARGET_FILE:vtp-studio>")
  endif()
  if(NOT vtp AND TARGET vtp)
    set(vtp "$<TARGET_FILE:vtp>")
  endif()
  if(NOT studio OR NOT vtp)
    message(FATAL_ERROR "vtp_add_screenshot_suite: set VTP_STUDIO_EXECUTABLE and VTP_EXECUTABLE "
                        "(find_package(vtp) does)")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${manifest}")
  file(READ "${manifest}" json)
  string(JSON count ERROR_VARIABLE error LENGTH "${json}" shots)
  if(error)
    message(FATAL_ERROR "${manifest}: ${error}")
  endif()

  add_test(NAME ${NAME}.render
    COMMAND ${CMAKE_COMMAND} "-DSTUDIO=${studio}" "-DMANIFEST=${manifest}"
            "-DOUTPUT_DIR=${ARG_OUTPUT_DIR}" -P "${VTP_SHOTS_RUNNER}")
  set_tests_properties(${NAME}.render PROPERTIES FIXTURES_SETUP ${NAME} LABELS "${ARG_LABELS}"
                                                 TIMEOUT 1200)
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON shot GET "${json}" shots ${i} name)
    string(JSON bound ERROR_VARIABLE no_bound GET "${json}" shots ${i} bound)
    if(no_bound)
      set(bound 0.5)
    endif()
    add_test(NAME ${NAME}.${shot}
      COMMAND "${vtp}" compare "${ARG_OUTPUT_DIR}/${shot}.png" "${baselines}/${shot}.png"
              --bound ${bound} --diff "${ARG_OUTPUT_DIR}/${shot}.diff.png")
    set_tests_properties(${NAME}.${shot} PROPERTIES FIXTURES_REQUIRED ${NAME}
                                                   LABELS "${ARG_LABELS}" TIMEOUT 120)
  endforeach()
  add_test(NAME ${NAME}.report
    COMMAND "${vtp}" compare-dir "${baselines}" "${ARG_OUTPUT_DIR}"
            --report "${ARG_OUTPUT_DIR}/report.html")
  set_tests_properties(${NAME}.report PROPERTIES FIXTURES_REQUIRED ${NAME}
                                                 LABELS "${ARG_LABELS}" TIMEOUT 300)
endfunction()
