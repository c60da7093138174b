# libFuzzer harnesses (issue 12), built by the `asan` preset (clang-14, VTP_FUZZ=ON) with
# AddressSanitizer and UBSan. `tests/fuzz/smoke.sh BUILD_DIR` runs each for a bounded
# number of executions from its seed corpus (datasets/, tests/); CI runs it.
foreach(harness roadmap scenario predicate png mesh mesh_checks screenshot_text)
  add_executable(vtp_fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(vtp_fuzz_${harness} PRIVATE vtp::core vtp_warnings)
  target_compile_options(vtp_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(vtp_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
# The in-process mesh checks are internal to core: their harness reads core's sources.
target_include_directories(vtp_fuzz_mesh_checks PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
