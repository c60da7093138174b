# Tests of the `vtp` executable, run as a child process the way a user or a script runs it.
find_package(nlohmann_json 3 REQUIRED)

set(VTP_CLI_TEST_DEFINITIONS
  VTP_CLI_EXE="$<TARGET_FILE:vtp>"
  VTP_CLI_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  VTP_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
  VTP_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# Output schema, exit codes, messages, --random read back.
vtp_add_test(vtp_cli_test
  SOURCES predicate_cli_test.cpp run_vtp.cpp
  LABELS unit
  LIBS nlohmann_json::nlohmann_json)

# The hull verdicts of random cases against an independent dense-sampling oracle.
vtp_add_test(vtp_cli_oracle_test
  SOURCES hull_oracle_cli_test.cpp hull_oracle.cpp run_vtp.cpp
  LABELS unit
  LIBS nlohmann_json::nlohmann_json)

# `vtp build`, `vtp export`, `vtp bench-rays` (issue 3, section 5).
vtp_add_test(vtp_cli_roadmap_test
  SOURCES roadmap_cli_test.cpp run_vtp.cpp
  LABELS unit
  LIBS nlohmann_json::nlohmann_json)

# `vtp plan` (issue 4, section 5): schema, heuristics, trajectory, flight, exit codes.
vtp_add_test(vtp_cli_plan_test
  SOURCES plan_cli_test.cpp run_vtp.cpp
  LABELS unit
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(vtp_cli_plan_test PRIVATE
  VTP_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/datasets/scenarios")

# Hostile input (issue 12): the reproducers of the mutation campaign, never a crash or a
# hang, never a changed input.
vtp_add_test(vtp_cli_hostile_test
  SOURCES hostile_input_test.cpp hostile_json_test.cpp hostile_files_test.cpp run_vtp.cpp
  LABELS unit
  LIBS vtp_core nlohmann_json::nlohmann_json)
target_compile_definitions(vtp_cli_hostile_test PRIVATE
  VTP_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/datasets/scenarios"
  VTP_BASELINES_DIR="${PROJECT_SOURCE_DIR}/tests/baselines")
# vtp/support/sanitizers.h (header only): whether vtp runs with an address-space limit.
target_include_directories(vtp_cli_hostile_test PRIVATE "${PROJECT_SOURCE_DIR}/core/include")

vtp_add_test(vtp_cli_compare_test
  SOURCES compare_cli_test.cpp compare_dir_cli_test.cpp run_vtp.cpp
  LABELS unit
  LIBS vtp_core)

set(VTP_CLI_TESTS vtp_cli_test vtp_cli_hostile_test vtp_cli_oracle_test vtp_cli_roadmap_test
                  vtp_cli_plan_test vtp_cli_compare_test)

foreach(t IN LISTS VTP_CLI_TESTS)
  target_compile_definitions(${t} PRIVATE ${VTP_CLI_TEST_DEFINITIONS})
  add_dependencies(${t} vtp)
endforeach()

# The shipped scenarios state what they show ("expect"); `vtp plan --check` requires every
# claim (maze, pillars, rooms and city build for 3 to 25 s: label slow, out of the sanitizer runs).
foreach(name city maze-blocks maze-cone maze-dense maze-plan maze-small rooms maze pillars)
  add_test(NAME scenario_claims.${name}
    COMMAND vtp plan ${PROJECT_SOURCE_DIR}/datasets/scenarios/${name}.json --check)
  if(name MATCHES "^(maze|pillars|rooms|city)$")
    set_tests_properties(scenario_claims.${name} PROPERTIES LABELS slow TIMEOUT 600)
  else()
    set_tests_properties(scenario_claims.${name} PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endforeach()
