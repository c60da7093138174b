# cmake -DSTUDIO=... -DMANIFEST=... -DOUTPUT_DIR=... -P vtpRunShots.cmake
# Renders a shot manifest (vtp_add_screenshot_suite). A run that fails (the X server
# refusing a connection under load, say) is retried once; its output is printed either way.
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
foreach(attempt 1 2)
  execute_process(COMMAND "${STUDIO}" --shots "${MANIFEST}" --out "${OUTPUT_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(rc EQUAL 0)
    return()
  endif()
  message(STATUS "render attempt ${attempt} failed (exit ${rc})")
endforeach()
message(FATAL_ERROR "vtp-studio --shots ${MANIFEST} failed (exit ${rc}):\n${err}")
