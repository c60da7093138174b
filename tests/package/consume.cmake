# cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -DCXX=... -P consume.cmake
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component Unspecified)
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G Ninja
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
message(STATUS "consumer: ${last_output}")
if(NOT last_output MATCHES "spheres, status 0")
  message(FATAL_ERROR "the consumer planned no path: ${last_output}")
endif()

# The widgets component: built and run against the installed vtp::widgets and VTK.
file(GLOB_RECURSE widgets_targets ${WORK_DIR}/prefix/vtpWidgetsTargets.cmake)
if(widgets_targets)
  if(NOT EXISTS ${WORK_DIR}/build/consumer_widgets)
    message(FATAL_ERROR "vtp::widgets is installed but the consumer did not build against it")
  endif()
  run(${WORK_DIR}/build/consumer_widgets)
  message(STATUS "consumer_widgets: ${last_output}")
  if(NOT last_output MATCHES "Visibility from sphere 0")
    message(FATAL_ERROR "the widgets consumer printed no explanation: ${last_output}")
  endif()
endif()

# The GUI's Examples and Scenes menus read an installed copy of datasets/ when the source
# tree is gone (examplesFolder): it is there.
if(EXISTS ${WORK_DIR}/prefix/bin/vtp-studio)
  foreach(f predicate/ccc-four-regions.json scenarios/maze-plan.json README.md)
    if(NOT EXISTS ${WORK_DIR}/prefix/share/vtp/datasets/${f})
      message(FATAL_ERROR "the install lacks share/vtp/datasets/${f}")
    endif()
  endforeach()
endif()

# The installed screenshot-suite function: the consumer's suite is defined (render, one
# shot, report) against the installed executables.
if(EXISTS ${WORK_DIR}/prefix/bin/vtp-studio)
  run(${CMAKE_CTEST_COMMAND} -N --test-dir ${WORK_DIR}/build)
  foreach(t consumer_shots.render consumer_shots.my_case consumer_shots.report)
    if(NOT last_output MATCHES "${t}")
      message(FATAL_ERROR "the consumer's screenshot suite lacks ${t}:\n${last_output}")
    endif()
  endforeach()
  message(STATUS "consumer screenshot suite: ${last_output}")
endif()
