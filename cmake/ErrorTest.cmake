# add_error_test(NAME EXIT code MATCH regex [LABELS labels] COMMAND command args...)
#
# Runs the command and passes when it exits with exactly `code` and its standard error (or
# output) matches `regex`: an error path is tested by its message, not only by a non-zero
# exit (which a crash, or an unrelated refusal, would also give).

set(VTP_ERROR_TEST_RUNNER "${CMAKE_CURRENT_LIST_DIR}/RunErrorTest.cmake")

function(add_error_test NAME)
  cmake_parse_arguments(ARG "" "EXIT;MATCH" "LABELS;COMMAND" ${ARGN})
  if(NOT DEFINED ARG_EXIT OR NOT ARG_MATCH OR NOT ARG_COMMAND)
    message(FATAL_ERROR "add_error_test(${NAME}): EXIT, MATCH and COMMAND are required")
  endif()
  add_test(NAME ${NAME}
    COMMAND ${CMAKE_COMMAND} "-DEXPECT_EXIT=${ARG_EXIT}" "-DMATCH=${ARG_MATCH}"
            -P ${VTP_ERROR_TEST_RUNNER} -- ${ARG_COMMAND})
  if(ARG_LABELS)
    set_tests_properties(${NAME} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
