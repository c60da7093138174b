# add_screenshot_test(NAME SCENARIO STAGE STEP [BOUND percent] [SIZE WxH] [CASE id]
#                     [COMPARE strategy:alpha])
#
# Renders SCENARIO (a predicate cases file or a scenario) headless with
#   vtp-studio --scenario SCENARIO --stage STAGE --step STEP --screenshot OUT --size WxH
# to ${CMAKE_BINARY_DIR}/Testing/Temporary/<NAME>.png (and its text sidecar
# <NAME>.text.json) and compares both with tests/baselines/ by `vtp compare`: the pixels by
# the windowed score (vtp/io/image_compare.h; passes at or below BOUND, default 0.5 %),
# every text exactly. A missing baseline or sidecar fails and says how to add it; a failure
# prints the changed regions and text differences and writes <NAME>.diff.png. COMPARE
# renders a plan stage in compare mode (vtp-studio --compare: plan B with that strategy and
# alpha). Labelled `screenshot`; needs an X server (run ctest under xvfb-run).
# Every BOUND above the default carries a comment at the call saying why.

set(VTP_SCREENSHOT_RUNNER "${CMAKE_CURRENT_LIST_DIR}/RunScreenshotTest.cmake")
set(VTP_BASELINE_DIR "${PROJECT_SOURCE_DIR}/tests/baselines")

function(add_screenshot_test NAME SCENARIO STAGE STEP)
  cmake_parse_arguments(ARG "" "BOUND;SIZE;CASE;COMPARE" "" ${ARGN})
  if(NOT ARG_BOUND)
    set(ARG_BOUND 0.5)
  endif()
  if(NOT ARG_SIZE)
    set(ARG_SIZE 800x600)
  endif()
  set(out_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
  add_test(NAME screenshot.${NAME}
    COMMAND ${CMAKE_COMMAND}
      -DSTUDIO=$<TARGET_FILE:vtp-studio>
      -DCOMPARE=$<TARGET_FILE:vtp>
      -DSCENARIO=${SCENARIO}
      -DSTAGE=${STAGE}
      -DSTEP=${STEP}
      -DCASE=${ARG_CASE}
      -DPLAN_B=${ARG_COMPARE}
      -DSIZE=${ARG_SIZE}
      -DBOUND=${ARG_BOUND}
      -DOUTPUT=${out_dir}/${NAME}.png
      -DDIFF=${out_dir}/${NAME}.diff.png
      -DBASELINE=${VTP_BASELINE_DIR}/${NAME}.png
      -P ${VTP_SCREENSHOT_RUNNER})
  set_tests_properties(screenshot.${NAME} PROPERTIES LABELS screenshot TIMEOUT 120)
endfunction()
