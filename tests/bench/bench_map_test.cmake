# `vtp_bench_planning --scene MESH --map FILE` measures a roadmap as it is and never writes
# it: the file's bytes are the same after the run, a missing FILE is not created, and a
# roadmap of another scene or a missing scene is refused with exit 2 (run by ctest:
# cmake -DVTP=... -DBENCH=... -DSCENES=... -DWORK=... -P bench_map_test.cmake).
set(scene "${SCENES}/small_house_walls.dae")
set(other "${SCENES}/hospital_floor1_walls.dae")
if(NOT EXISTS "${scene}" OR NOT EXISTS "${other}")
  message("skipped: ${scene} or ${other} not found")
  return()  # SKIP_REGULAR_EXPRESSION below
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(map "${WORK}/house.vtpmap")

function(run expected what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected)
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${expected}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run(0 "vtp build" "${VTP}" build "${scene}" --out "${map}")
# The bytes, and the file itself (a rewrite, atomic or not, gives the same bytes but a new
# inode or modification time).
function(identity var)
  file(SHA256 "${map}" sum)
  execute_process(COMMAND stat -c "%i %.9Y" "${map}" OUTPUT_VARIABLE id
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(${var} "${sum} ${id}" PARENT_SCOPE)
endfunction()
identity(before)

run(0 "the bench on the house's roadmap" "${BENCH}" --scene "${scene}" --map "${map}"
    --queries 20 --only strategies --repeat 1)
if(NOT out MATCHES "of the cached roadmap" OR NOT out MATCHES "\nhull +[0-9]")
  message(FATAL_ERROR "the bench did not measure the roadmap as it is:\n${out}")
endif()

run(2 "the bench with another scene's roadmap" "${BENCH}" --scene "${other}" --map "${map}"
    --queries 20 --only strategies --repeat 1)
if(NOT err MATCHES "another scene")
  message(FATAL_ERROR "the message does not say why:\n${err}")
endif()

run(2 "the bench with a missing scene" "${BENCH}" --scene "${WORK}/absent.dae" --map "${map}"
    --queries 20)
if(NOT err MATCHES "absent.dae")
  message(FATAL_ERROR "the message does not name the scene:\n${err}")
endif()

identity(after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "the bench rewrote ${map}: ${before} before, ${after} after")
endif()

run(2 "the bench with a missing roadmap" "${BENCH}" --scene "${scene}" --map "${WORK}/absent.vtpmap"
    --queries 20 --only strategies --repeat 1)
if(EXISTS "${WORK}/absent.vtpmap")
  message(FATAL_ERROR "the bench created the missing roadmap it was told to read")
endif()
message("the named roadmap kept its bytes, inode and time (${after}); three bad runs refused")
