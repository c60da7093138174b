# cmake -P runner of one screenshot test (see ScreenshotTest.cmake for the arguments).

get_filename_component(out_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
string(REGEX REPLACE "\\.png$" ".text.json" OUTPUT_TEXT "${OUTPUT}")
string(REGEX REPLACE "\\.png$" ".text.json" BASELINE_TEXT "${BASELINE}")
file(REMOVE "${OUTPUT}" "${OUTPUT_TEXT}" "${DIFF}")

# Render.
set(case_args)
if(CASE)
  set(case_args --case "${CASE}")
endif()
if(PLAN_B)
  list(APPEND case_args --compare "${PLAN_B}")
endif()
# A render that fails before drawing (the X server refusing a connection under load, say)
# is retried once; its output is printed either way. A picture that differs is not retried.
foreach(attempt 1 2)
  execute_process(
    COMMAND "${STUDIO}" --scenario "${SCENARIO}" --stage "${STAGE}" --step "${STEP}"
            ${case_args} --screenshot "${OUTPUT}" --size "${SIZE}"
    RESULT_VARIABLE render_rc
    OUTPUT_VARIABLE render_out
    ERROR_VARIABLE render_err)
  if(render_rc EQUAL 0 AND EXISTS "${OUTPUT}")
    break()
  endif()
  message(STATUS "render attempt ${attempt} failed (exit ${render_rc}):\n${render_out}${render_err}")
endforeach()
if(NOT render_rc EQUAL 0 OR NOT EXISTS "${OUTPUT}")
  message(FATAL_ERROR "vtp-studio failed to render ${SCENARIO} (exit ${render_rc}):\n"
                      "${render_out}${render_err}")
endif()

# A missing baseline: keep the output for a person to look at and commit.
if(NOT EXISTS "${BASELINE}" OR NOT EXISTS "${BASELINE_TEXT}")
  message(FATAL_ERROR "No baseline ${BASELINE} or no ${BASELINE_TEXT}.\n"
                      "The output is ${OUTPUT} with ${OUTPUT_TEXT}; look at both, then copy "
                      "them there and commit them (docs/testing.md, \"Updating baselines\").")
endif()

# Compare: exit 0 when pixels and text match, 1 when not, anything else an error.
execute_process(
  COMMAND "${COMPARE}" compare "${OUTPUT}" "${BASELINE}" --bound "${BOUND}"
          --diff "${DIFF}"
  RESULT_VARIABLE compare_rc
  OUTPUT_VARIABLE compare_out
  ERROR_VARIABLE compare_err)
if(compare_rc EQUAL 0)
  message(STATUS "${compare_out}")
  file(REMOVE "${DIFF}")
elseif(compare_rc EQUAL 1)
  message(FATAL_ERROR "Screenshot differs from ${BASELINE}: ${compare_out}"
                      "Output: ${OUTPUT}\nDifference image: ${DIFF}")
else()
  message(FATAL_ERROR "vtp compare failed (exit ${compare_rc}): ${compare_out}${compare_err}")
endif()
