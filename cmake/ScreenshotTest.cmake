# add_screenshot_test(NAME SCENARIO STAGE STEP [THRESHOLD t] [SIZE WxH] [CASE id]
#                     [COMPARE strategy:alpha])
#
# Renders SCENARIO (a predicate cases file) headless with
#   vtp-studio --scenario SCENARIO --stage STAGE --step STEP --screenshot OUT --size WxH
# to ${CMAKE_BINARY_DIR}/Testing/Temporary/<NAME>.png and compares it with
# tests/baselines/<NAME>.png by `vtp compare` (vtkImageDifference, Threshold 0,
# ThresholdedError <= THRESHOLD). A missing baseline writes the output and fails; a
# failure prints the score and writes the output and <NAME>.diff.png. COMPARE renders a plan
# stage in compare mode (vtp-studio --compare: plan B with that strategy and alpha). Labelled
# `screenshot`; needs an X server (run ctest under xvfb-run).
# Every THRESHOLD above the default carries a comment at the call saying why.

set(VTP_SCREENSHOT_RUNNER "${CMAKE_CURRENT_LIST_DIR}/RunScreenshotTest.cmake")
set(VTP_BASELINE_DIR "${PROJECT_SOURCE_DIR}/tests/baselines")

function(add_screenshot_test NAME SCENARIO STAGE STEP)
  cmake_parse_arguments(ARG "" "THRESHOLD;SIZE;CASE;COMPARE" "" ${ARGN})
  if(NOT ARG_THRESHOLD)
    set(ARG_THRESHOLD 50)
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
      -DTHRESHOLD=${ARG_THRESHOLD}
      -DOUTPUT=${out_dir}/${NAME}.png
      -DDIFF=${out_dir}/${NAME}.diff.png
      -DBASELINE=${VTP_BASELINE_DIR}/${NAME}.png
      -P ${VTP_SCREENSHOT_RUNNER})
  set_tests_properties(screenshot.${NAME} PROPERTIES LABELS screenshot TIMEOUT 120)
endfunction()
